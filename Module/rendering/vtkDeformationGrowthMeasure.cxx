#include "vtkDeformationGrowthMeasure.h"

#include "DeformationHalfFloat.h"
#include "DeformationOpenGL.h"

#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDeformationFieldTexture.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTimerLog.h"

#include <algorithm>

using FocusKind = vtkDeformationShaderVariant::FocusKind;

namespace
{
// The float texture's bound: 1 + d stays d there, so growth reads +-1
// instead of the NaN that infinity over infinity would give.
constexpr float LargestFloatDeterminant = 1e30f;

/**
 * det J - 1 back from growth g and the fold flag, exactly as the filter's
 * growth (the float accuracy of g) keeps it: |J| - 1 = g below |J| = 1 and
 * g / (1 - g) above, and det J = -|J| where J folds. NaN stays NaN.
 */
float DeterminantMinusOne(float g, bool folded)
{
  if (!folded)
  {
    return g < 0.0f ? g : g / (1.0f - g);
  }
  const float absolute = g < 0.0f ? 1.0f + g : 1.0f / (1.0f - g);
  return -absolute - 1.0f;
}
}

vtkDeformationGrowthMeasure::vtkDeformationGrowthMeasure() = default;
vtkDeformationGrowthMeasure::~vtkDeformationGrowthMeasure() = default;

vtkDeformationGrowthMeasure::Parameters vtkDeformationGrowthMeasure::Describe(
  vtkDeformationVolumeProperty* property)
{
  const bool gaussian = property->GetDerivativeMethod() == vtkDeformationMeasures::GAUSSIAN;
  const double* sigma = property->GetSigma();
  return { gaussian ? 1.0 : 0.0, gaussian ? 0.0 : property->GetScale(), gaussian ? sigma[0] : 0.0,
    gaussian ? sigma[1] : 0.0, gaussian ? sigma[2] : 0.0,
    property->GetGrowthStorageInUse() == vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE ? 1.0
                                                                                           : 0.0 };
}

bool vtkDeformationGrowthMeasure::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkImageData* field,
  vtkDeformationVolumeProperty* property, std::string& error)
{
  if (variant.Focus != FocusKind::GrowthMeasureTexture)
  {
    return true;
  }
  const Parameters parameters = Describe(property);
  const bool computed = field == this->ComputedField && field->GetMTime() <= this->ComputeTime &&
    parameters == this->ComputedParameters;
  if (computed && this->Uploaded && this->Texture.IsCurrent(window))
  {
    return true;
  }
  if (!computed)
  {
    if (!this->Compute(field, property, parameters[5] != 0.0))
    {
      error = "the measure texture could not be computed";
      return false;
    }
    this->ComputedField = field;
    this->ComputedParameters = parameters;
    this->ComputeTime.Modified();
    this->Uploaded = false;
  }
  return this->Upload(window, error);
}

vtkIdType vtkDeformationGrowthMeasure::TextureBytes(const vtkDeformationShaderVariant& variant,
  vtkImageData* field, vtkDeformationVolumeProperty* property)
{
  if (variant.Focus != FocusKind::GrowthMeasureTexture)
  {
    return 0;
  }
  const bool half =
    property->GetGrowthStorageInUse() == vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE;
  return field->GetNumberOfPoints() * (half ? 2 : 4);
}

bool vtkDeformationGrowthMeasure::Compute(
  vtkImageData* field, vtkDeformationVolumeProperty* property, bool half)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  // Reverse semantics is a sign in the shader, so the texture holds the
  // fixed -> moving measure whatever that switch says.
  vtkDeformationMeasures* filter = this->Filter;
  filter->SetInputData(field);
  filter->SetDerivativeMethod(property->GetDerivativeMethod());
  filter->SetScale(property->GetScale());
  filter->SetSigma(property->GetSigma());
  filter->ReverseSemanticsOff();
  filter->ComputeMagnitudeOff();
  filter->ComputeDeterminantOff();
  filter->ComputeLogDeterminantOff();
  filter->ComputeJacobianOff();
  filter->ComputeGrowthOn();
  filter->ComputeFoldMaskOn();
  filter->Update();
  vtkPointData* measures = filter->GetOutput()->GetPointData();
  vtkDataArray* growth = measures->GetArray(vtkDeformationMeasures::GrowthArrayName());
  vtkDataArray* folds = measures->GetArray(vtkDeformationMeasures::FoldMaskArrayName());
  if (!growth || !folds)
  {
    return false;
  }
  filter->GetOutput()->GetDimensions(this->Dimensions);
  const auto g = vtk::DataArrayValueRange<1>(growth);
  const auto folded = vtk::DataArrayValueRange<1>(folds);
  const vtkIdType count = growth->GetNumberOfTuples();
  this->Values.assign(half ? 0 : count, 0.0f);
  this->HalfValues.assign(half ? count : 0, 0);
  vtkSMPTools::For(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const float d =
          DeterminantMinusOne(static_cast<float>(g[i]), static_cast<double>(folded[i]) != 0.0);
        if (half)
        {
          this->HalfValues[i] = deformcast::HalfDeterminantMinusOne(d);
        }
        else
        {
          this->Values[i] =
            std::max(-LargestFloatDeterminant, std::min(LargestFloatDeterminant, d));
        }
      }
    });
  // The filter's output is copied: free it instead of holding it twice.
  filter->GetOutput()->Initialize();
  ++this->Computations;
  timer->StopTimer();
  this->ComputeSeconds = timer->GetElapsedTime();
  return true;
}

bool vtkDeformationGrowthMeasure::Upload(vtkOpenGLRenderWindow* window, std::string& error)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const bool half = !this->HalfValues.empty();
  const bool created = half
    ? this->Texture.CreateHalf(window, this->Dimensions, this->HalfValues.data())
    : this->Texture.Create(window, GL_R32F, this->Dimensions, 1, this->Values.data());
  if (!created)
  {
    error = "the GPU refused the measure texture (out of memory?)";
    return false;
  }
  // Finished, not queued: the upload's time is what a parameter change costs.
  glFinish();
  timer->StopTimer();
  this->UploadSeconds = timer->GetElapsedTime();
  this->Uploaded = true;
  return true;
}

void vtkDeformationGrowthMeasure::Bind(vtkShaderProgram* program,
  const vtkDeformationShaderVariant& variant, vtkDeformationVolumeProperty* property)
{
  if (variant.Focus == FocusKind::GrowthCentralDifferences)
  {
    program->SetUniformf("dc_scale", static_cast<float>(property->GetScale()));
  }
  else if (variant.Focus == FocusKind::GrowthMeasureTexture)
  {
    this->Texture.Bind(program, "dc_measures");
  }
}

float vtkDeformationGrowthMeasure::GetDeterminantMinusOne(vtkIdType i) const
{
  return this->HalfValues.empty() ? this->Values[i] : deformcast::FloatFromHalf(this->HalfValues[i]);
}

void vtkDeformationGrowthMeasure::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationGrowthMeasure::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->Uploaded = false;
}
