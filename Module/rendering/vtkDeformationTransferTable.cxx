#include "vtkDeformationTransferTable.h"

#include "DeformationOpenGL.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkDeformationTransferTable::vtkDeformationTransferTable() = default;
vtkDeformationTransferTable::~vtkDeformationTransferTable() = default;

void vtkDeformationTransferTable::Prepare(
  vtkOpenGLRenderWindow* window, vtkPiecewiseFunction* function, const double domain[2])
{
  const bool current = this->Texture.IsCurrent(window) && function == this->UploadedFunction &&
    function->GetMTime() <= this->UploadTime && std::equal(domain, domain + 2, this->Domain);
  if (current)
  {
    return;
  }
  std::vector<float>& table = this->Values;
  table.resize(Width);
  function->GetTable(domain[0], domain[1], Width, table.data());
  this->Maximum = *std::max_element(table.begin(), table.end());

  const int size[3] = { Width, 1, 0 };
  this->Texture.Create(window, GL_R32F, size, 1, table.data());
  this->UploadedFunction = function;
  std::copy(domain, domain + 2, this->Domain);
  this->UploadTime.Modified();
  ++this->Uploads;
}

bool vtkDeformationTransferTable::CanBeNonZero(double low, double high) const
{
  if (this->Values.empty() || !(low <= high))
  {
    return true;
  }
  auto texel = [this](double value)
  {
    const double position =
      std::clamp((value - this->Domain[0]) / (this->Domain[1] - this->Domain[0]), 0.0, 1.0);
    return position * (Width - 1);
  };
  const int first = static_cast<int>(std::floor(texel(low)));
  const int last = std::min(static_cast<int>(std::ceil(texel(high))), Width - 1);
  return std::any_of(this->Values.begin() + first, this->Values.begin() + last + 1,
    [](float value) { return value != 0.0f; });
}

void vtkDeformationTransferTable::Bind(
  vtkShaderProgram* program, const char* tableName, const char* domainName)
{
  this->Texture.Bind(program, tableName);
  const float domain[2] = { static_cast<float>(this->Domain[0]),
    static_cast<float>(this->Domain[1]) };
  program->SetUniform2f(domainName, domain);
}

void vtkDeformationTransferTable::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationTransferTable::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->UploadedFunction = nullptr;
}
