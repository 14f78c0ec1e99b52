#include "vtkDeformationLighting.h"

#include "vtkDeformationVolumeProperty.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkVolume.h"

namespace
{
vtkLight* FirstSwitchedOnLight(vtkRenderer* renderer)
{
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator iterator;
  lights->InitTraversal(iterator);
  while (vtkLight* light = lights->GetNextLight(iterator))
  {
    if (light->GetSwitch() && light->GetIntensity() > 0.0)
    {
      return light;
    }
  }
  return nullptr;
}
}

void vtkDeformationLighting::Prepare(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkLight* light = FirstSwitchedOnLight(renderer);
  if (!light)
  {
    this->Color[0] = this->Color[1] = this->Color[2] = 0.0f;
    return;
  }
  vtkNew<vtkMatrix4x4> worldToDataset;
  vtkMatrix4x4::Invert(volume->GetMatrix(), worldToDataset);
  double position[4] = { 0.0, 0.0, 0.0, 1.0 };
  double focalPoint[4] = { 0.0, 0.0, 0.0, 1.0 };
  light->GetTransformedPosition(position);
  light->GetTransformedFocalPoint(focalPoint);
  worldToDataset->MultiplyPoint(position, position);
  worldToDataset->MultiplyPoint(focalPoint, focalPoint);
  this->Positional = light->GetPositional() ? 1 : 0;
  double light3[3];
  for (int k = 0; k < 3; ++k)
  {
    light3[k] = this->Positional ? position[k] / position[3]
                                 : position[k] / position[3] - focalPoint[k] / focalPoint[3];
  }
  if (!this->Positional)
  {
    vtkMath::Normalize(light3);
  }
  const double* color = light->GetDiffuseColor();
  for (int k = 0; k < 3; ++k)
  {
    this->Light[k] = static_cast<float>(light3[k]);
    this->Color[k] = static_cast<float>(color[k] * light->GetIntensity());
  }
}

void vtkDeformationLighting::Bind(vtkShaderProgram* program,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property) const
{
  if (!variant.Lighting)
  {
    return;
  }
  program->SetUniform3f("dc_light", this->Light);
  program->SetUniformi("dc_lightPositional", this->Positional);
  program->SetUniform3f("dc_lightColor", this->Color);
  const float coefficients[4] = { static_cast<float>(property->GetAmbient()),
    static_cast<float>(property->GetDiffuse()), static_cast<float>(property->GetSpecular()),
    static_cast<float>(property->GetSpecularPower()) };
  program->SetUniform4f("dc_lightingCoefficients", coefficients);
}
