#include "vtkDeformationTransferTable.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <vector>

vtkDeformationTransferTable::vtkDeformationTransferTable() = default;
vtkDeformationTransferTable::~vtkDeformationTransferTable() = default;

void vtkDeformationTransferTable::Prepare(
  vtkOpenGLRenderWindow* window, vtkPiecewiseFunction* function, const double domain[2])
{
  const bool current = this->Texture && this->Texture->GetContext() == window &&
    this->Texture->GetHandle() != 0 && function == this->UploadedFunction &&
    function->GetMTime() <= this->UploadTime && std::equal(domain, domain + 2, this->Domain);
  if (current)
  {
    return;
  }
  std::vector<float> table(Width);
  function->GetTable(domain[0], domain[1], Width, table.data());
  this->Maximum = *std::max_element(table.begin(), table.end());

  this->ReleaseGraphicsResources(this->Texture ? this->Texture->GetContext() : nullptr);
  this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  this->Texture->SetContext(window);
  this->Texture->SetInternalFormat(GL_R32F);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->Texture->Create2DFromRaw(Width, 1, 1, VTK_FLOAT, table.data());
  this->UploadedFunction = function;
  std::copy(domain, domain + 2, this->Domain);
  this->UploadTime.Modified();
  ++this->Uploads;
}

void vtkDeformationTransferTable::Bind(
  vtkShaderProgram* program, const char* tableName, const char* domainName)
{
  this->Texture->Activate();
  program->SetUniformi(tableName, this->Texture->GetTextureUnit());
  const float domain[2] = { static_cast<float>(this->Domain[0]),
    static_cast<float>(this->Domain[1]) };
  program->SetUniform2f(domainName, domain);
}

void vtkDeformationTransferTable::Unbind()
{
  if (this->Texture)
  {
    this->Texture->Deactivate();
  }
}

void vtkDeformationTransferTable::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture && window)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
  this->UploadedFunction = nullptr;
}
