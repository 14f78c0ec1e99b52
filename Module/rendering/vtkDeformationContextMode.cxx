#include "vtkDeformationContextMode.h"

#include "vtkDeformationVolumeProperty.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"

#include <algorithm>

vtkDeformationContextMode::vtkDeformationContextMode() = default;
vtkDeformationContextMode::~vtkDeformationContextMode() = default;

void vtkDeformationContextMode::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property,
  const double renormalisation[2])
{
  if (!variant.StaticContext)
  {
    return;
  }
  this->Renormalisation[0] = static_cast<float>(renormalisation[0]);
  this->Renormalisation[1] = static_cast<float>(renormalisation[1]);
  vtkPiecewiseFunction* opacity = property->GetContourOpacity();
  double domain[2];
  opacity->GetRange(domain);
  domain[0] = std::min(domain[0], 0.0);
  domain[1] = std::max(domain[1], domain[0] + 1e-12);
  this->ContourTable.Prepare(window, opacity, domain);
}

void vtkDeformationContextMode::Bind(vtkShaderProgram* program,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property)
{
  if (!variant.StaticContext)
  {
    return;
  }
  this->ContourTable.Bind(program, "dc_contourOpacityTable", "dc_contourOpacityDomain");
  this->Bound = true;
  program->SetUniform2f("dc_scalarRenormalisation", this->Renormalisation);
  program->SetUniformf("dc_contourSharpness", static_cast<float>(property->GetContourSharpness()));
  program->SetUniform3f("dc_contourColor", property->GetContourColor());
  program->SetUniformf("dc_morph", static_cast<float>(property->GetMorph()));
  if (variant.Overlay)
  {
    program->SetUniformf("dc_overlayMorph", static_cast<float>(property->GetOverlayMorph()));
    program->SetUniform3f("dc_overlayColor", property->GetOverlayColor());
  }
  auto setPair = [program](const char* name, const double* pair)
  {
    const float values[2] = { static_cast<float>(pair[0]), static_cast<float>(pair[1]) };
    program->SetUniform2f(name, values);
  };
  setPair("dc_focusInterest", property->GetFocusInterest());
  setPair("dc_staticContextInterest", property->GetStaticContextInterest());
  if (variant.Overlay || variant.Smear)
  {
    setPair("dc_dynamicContextInterest", property->GetDynamicContextInterest());
    program->SetUniformf(
      "dc_dynamicContextWeight", static_cast<float>(property->GetDynamicContextWeight()));
  }
  program->SetUniformf("dc_focusWeight", static_cast<float>(property->GetFocusWeight()));
  program->SetUniformf(
    "dc_staticContextWeight", static_cast<float>(property->GetStaticContextWeight()));
}

void vtkDeformationContextMode::Unbind()
{
  if (this->Bound)
  {
    this->ContourTable.Unbind();
    this->Bound = false;
  }
}

void vtkDeformationContextMode::ReleaseGraphicsResources()
{
  this->ContourTable.ReleaseGraphicsResources();
}
