#include "vtkDeformationSmearMode.h"

#include "DeformationOpenGL.h"

#include "vtkDeformationVolumeProperty.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <random>

std::vector<float> vtkDeformationSmearMode::MakeNoise(int seed, double density)
{
  std::vector<float> noise(static_cast<size_t>(NoiseSize) * NoiseSize * NoiseSize, 0.0f);
  // The twister's raw output is the same on every platform, unlike the
  // standard distributions: compare it with the density directly.
  std::mt19937 generator(static_cast<std::mt19937::result_type>(seed));
  const double threshold = density * 4294967296.0;
  for (float& value : noise)
  {
    value = static_cast<double>(generator()) < threshold ? 1.0f : 0.0f;
  }
  return noise;
}

bool vtkDeformationSmearMode::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property,
  vtkImageData* field)
{
  if (!variant.Smear)
  {
    return true;
  }
  const double* spacing = field->GetSpacing();
  const double texel = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  this->NoiseScale = 1.0 / (texel * NoiseSize);
  if (this->Noise.IsCurrent(window) && this->Seed == property->GetSmearSeed() &&
    this->Density == property->GetSmearDensity())
  {
    return true;
  }
  this->Seed = property->GetSmearSeed();
  this->Density = property->GetSmearDensity();
  const std::vector<float> noise = MakeNoise(this->Seed, this->Density);
  const int size[3] = { NoiseSize, NoiseSize, NoiseSize };
  ++this->Uploads;
  return this->Noise.Create(window, GL_R32F, size, 1, noise.data(), true);
}

void vtkDeformationSmearMode::Bind(vtkShaderProgram* program,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property)
{
  if (!variant.Smear)
  {
    return;
  }
  this->Noise.Bind(program, "dc_smearNoise");
  program->SetUniformf("dc_smearLength", static_cast<float>(property->GetSmearLength()));
  program->SetUniformi("dc_smearSamples", property->GetSmearSamples());
  program->SetUniform3f("dc_smearColor", property->GetSmearColor());
  program->SetUniformf("dc_smearOpacity", static_cast<float>(property->GetSmearOpacity()));
  program->SetUniformf("dc_smearNoiseScale", static_cast<float>(this->NoiseScale));
}

void vtkDeformationSmearMode::Unbind()
{
  this->Noise.Unbind();
}

void vtkDeformationSmearMode::ReleaseGraphicsResources()
{
  this->Noise.ReleaseGraphicsResources();
}
