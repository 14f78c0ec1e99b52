#include "vtkDeformationFocusMode.h"

#include "vtkDeformationVolumeProperty.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"

#include <algorithm>

using FocusKind = vtkDeformationShaderVariant::FocusKind;

vtkDeformationFocusMode::vtkDeformationFocusMode() = default;
vtkDeformationFocusMode::~vtkDeformationFocusMode() = default;

vtkDeformationTransferTable& vtkDeformationFocusMode::ActiveTable(
  const vtkDeformationShaderVariant& variant)
{
  return variant.Focus == FocusKind::Magnitude ? this->MagnitudeTable : this->GrowthTable;
}

void vtkDeformationFocusMode::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property,
  double maximumMagnitude)
{
  if (variant.Focus != FocusKind::Magnitude)
  {
    const double domain[2] = { 0.0, 1.0 };
    this->GrowthTable.Prepare(window, property->GetGrowthOpacity(), domain);
    return;
  }
  vtkPiecewiseFunction* opacity = property->GetMagnitudeOpacity();
  const double largest = std::max(maximumMagnitude, 1e-12);
  if (!opacity)
  {
    opacity = this->AutomaticMagnitudeOpacity;
    double range[2];
    opacity->GetRange(range);
    if (opacity->GetSize() != 3 || range[1] != largest)
    {
      opacity->RemoveAllPoints();
      opacity->AddPoint(0.0, 0.0);
      opacity->AddPoint(0.3 * largest, 0.0);
      opacity->AddPoint(largest, 0.5);
    }
  }
  double domain[2];
  opacity->GetRange(domain);
  domain[0] = std::min(domain[0], 0.0);
  domain[1] = std::max(domain[1], domain[0] + 1e-12);
  this->MagnitudeTable.Prepare(window, opacity, domain);
}

void vtkDeformationFocusMode::Bind(vtkShaderProgram* program,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property)
{
  vtkDeformationTransferTable& table = this->ActiveTable(variant);
  if (variant.Focus == FocusKind::Magnitude)
  {
    table.Bind(program, "dc_magnitudeOpacityTable", "dc_magnitudeOpacityDomain");
    program->SetUniform3f("dc_magnitudeColor", property->GetMagnitudeColor());
  }
  else
  {
    table.Bind(program, "dc_growthOpacityTable", "dc_growthOpacityDomain");
    program->SetUniform3f("dc_shrinkageColor", property->GetShrinkageColor());
    program->SetUniform3f("dc_growthColor", property->GetGrowthColor());
    program->SetUniformf("dc_growthSign", property->GetReverseSemantics() ? -1.0f : 1.0f);
  }
  this->BoundTable = &table;

  if (variant.LimbDarkening)
  {
    program->SetUniformf("dc_limbDarkening", static_cast<float>(property->GetLimbDarkening()));
    program->SetUniformf(
      "dc_limbInverseFullOpacity", static_cast<float>(1.0 / std::max(table.GetMaximum(), 1e-6)));
  }
  if (variant.FoldFlag)
  {
    const double* rgb = property->GetFoldColor();
    const float fold[4] = { static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
      static_cast<float>(rgb[2]), static_cast<float>(property->GetFoldOpacity()) };
    program->SetUniform4f("dc_foldColor", fold);
  }
  program->SetUniformf(
    "dc_inverseOpacityUnitDistance", static_cast<float>(1.0 / property->GetOpacityUnitDistance()));
}

void vtkDeformationFocusMode::Unbind()
{
  if (this->BoundTable)
  {
    this->BoundTable->Unbind();
    this->BoundTable = nullptr;
  }
}

void vtkDeformationFocusMode::ReleaseGraphicsResources()
{
  this->GrowthTable.ReleaseGraphicsResources();
  this->MagnitudeTable.ReleaseGraphicsResources();
}

int vtkDeformationFocusMode::GetNumberOfTableUploads() const
{
  return this->GrowthTable.GetNumberOfUploads() + this->MagnitudeTable.GetNumberOfUploads();
}
