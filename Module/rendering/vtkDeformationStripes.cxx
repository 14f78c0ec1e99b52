#include "vtkDeformationStripes.h"

#include "vtkDeformationVolumeProperty.h"
#include "vtkShaderProgram.h"

#include <algorithm>

void vtkDeformationStripes::Bind(vtkShaderProgram* program,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property,
  double maximumMagnitude)
{
  if (!variant.Stripes)
  {
    return;
  }
  program->SetUniformf("dc_stripeWidth", static_cast<float>(property->GetStripeWidth()));
  program->SetUniformi("dc_stripeColoring", property->GetStripeColoring());
  program->SetUniform3f("dc_stripeColor", property->GetStripeColor());
  const double top = property->GetStripeMagnitudeMaximum() > 0.0
    ? property->GetStripeMagnitudeMaximum()
    : maximumMagnitude;
  program->SetUniformf("dc_stripeMagnitudeMaximum", static_cast<float>(std::max(top, 1e-12)));
}
