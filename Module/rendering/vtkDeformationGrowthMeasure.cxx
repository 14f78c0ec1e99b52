#include "vtkDeformationGrowthMeasure.h"

#include "DeformationGrid.h"
#include "DeformationHalfFloat.h"
#include "DeformationOpenGL.h"

#include "vtkAbstractTransform.h"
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

/**
 * focus_gradient.glsl's focusMeasureGradient at voxel @a i: |g| one voxel
 * either way along each index axis, clamped to the grid as the texture's
 * edge clamps, as a row vector times @a physicalToIndex (column major:
 * di_k/dx_j at 3 j + k). focus_gradient_texture.glsl reads it back.
 */
template <typename Growth>
std::array<float, 3> FocusMeasureGradient(
  const Growth& g, const int dimensions[3], const float physicalToIndex[9], int x, int y, int z)
{
  const int position[3] = { x, y, z };
  const vtkIdType strides[3] = { 1, dimensions[0], vtkIdType(dimensions[0]) * dimensions[1] };
  const vtkIdType here = x * strides[0] + y * strides[1] + z * strides[2];
  float indexGradient[3];
  for (int k = 0; k < 3; ++k)
  {
    const vtkIdType plus = here + (position[k] + 1 < dimensions[k] ? strides[k] : 0);
    const vtkIdType minus = here - (position[k] > 0 ? strides[k] : 0);
    indexGradient[k] =
      0.5f * (std::abs(static_cast<float>(g[plus])) - std::abs(static_cast<float>(g[minus])));
  }
  std::array<float, 3> gradient;
  for (int j = 0; j < 3; ++j)
  {
    gradient[j] = indexGradient[0] * physicalToIndex[3 * j] +
      indexGradient[1] * physicalToIndex[3 * j + 1] + indexGradient[2] * physicalToIndex[3 * j + 2];
  }
  return gradient;
}

// A float texture's values as the float texture keeps them.
float FloatTexel(float value)
{
  return std::max(-LargestFloatDeterminant, std::min(LargestFloatDeterminant, value));
}
}

vtkDeformationGrowthMeasure::vtkDeformationGrowthMeasure() = default;
vtkDeformationGrowthMeasure::~vtkDeformationGrowthMeasure() = default;

int vtkDeformationGrowthMeasure::MethodInUse(vtkDeformationVolumeProperty* property) const
{
  const int method = property->GetDerivativeMethod();
  return method == vtkDeformationMeasures::ANALYTIC && !this->Transform
    ? vtkDeformationMeasures::CENTRAL_DIFFERENCES
    : method;
}

vtkDeformationGrowthMeasure::Parameters vtkDeformationGrowthMeasure::Describe(
  vtkDeformationVolumeProperty* property, bool withGradient) const
{
  const int method = this->MethodInUse(property);
  const bool gaussian = method == vtkDeformationMeasures::GAUSSIAN;
  const bool central = method == vtkDeformationMeasures::CENTRAL_DIFFERENCES;
  const double* sigma = property->GetSigma();
  const bool half =
    property->GetGrowthStorageInUse() == vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE;
  const double transformTime =
    method == vtkDeformationMeasures::ANALYTIC ? double(this->Transform->GetMTime()) : 0.0;
  return { double(method), central ? property->GetScale() : 0.0, gaussian ? sigma[0] : 0.0,
    gaussian ? sigma[1] : 0.0, gaussian ? sigma[2] : 0.0, half ? 1.0 : 0.0,
    withGradient ? 1.0 : 0.0, transformTime };
}

bool vtkDeformationGrowthMeasure::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkImageData* field,
  vtkDeformationVolumeProperty* property, std::string& error)
{
  if (variant.Focus != FocusKind::GrowthMeasureTexture)
  {
    return true;
  }
  const Parameters parameters = Describe(property, variant.MeasureTextureHoldsGradient());
  const bool computed = field == this->ComputedField && field->GetMTime() <= this->ComputeTime &&
    parameters == this->ComputedParameters;
  if (computed && this->Uploaded && this->Texture.IsCurrent(window))
  {
    return true;
  }
  if (!computed)
  {
    if (!this->Compute(field, property, parameters[5] != 0.0, parameters[6] != 0.0))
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
  return field->GetNumberOfPoints() * (half ? 2 : 4) *
    (variant.MeasureTextureHoldsGradient() ? 4 : 1);
}

bool vtkDeformationGrowthMeasure::Compute(
  vtkImageData* field, vtkDeformationVolumeProperty* property, bool half, bool withGradient)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkPointData* measures = this->RunFilter(field, property);
  vtkDataArray* growth =
    measures ? measures->GetArray(vtkDeformationMeasures::GrowthArrayName()) : nullptr;
  vtkDataArray* folds =
    measures ? measures->GetArray(vtkDeformationMeasures::FoldMaskArrayName()) : nullptr;
  if (!growth || !folds)
  {
    return false;
  }
  this->Filter->GetOutput()->GetDimensions(this->Dimensions);
  this->FillTexels(growth, folds, field, half, withGradient);
  // The filter's output is copied: free it instead of holding it twice.
  this->Filter->GetOutput()->Initialize();
  ++this->Computations;
  timer->StopTimer();
  this->ComputeSeconds = timer->GetElapsedTime();
  return true;
}

vtkPointData* vtkDeformationGrowthMeasure::RunFilter(
  vtkImageData* field, vtkDeformationVolumeProperty* property)
{
  // Reverse semantics is a sign in the shader, so the texture holds the
  // fixed -> moving measure whatever that switch says.
  vtkDeformationMeasures* filter = this->Filter;
  filter->SetInputData(field);
  const int method = this->MethodInUse(property);
  filter->SetTransform(method == vtkDeformationMeasures::ANALYTIC ? this->Transform : nullptr);
  filter->SetDerivativeMethod(method);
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
  return filter->GetOutput() ? filter->GetOutput()->GetPointData() : nullptr;
}

void vtkDeformationGrowthMeasure::FillTexels(
  vtkDataArray* growth, vtkDataArray* folds, vtkImageData* field, bool half, bool withGradient)
{
  const auto g = vtk::DataArrayValueRange<1>(growth);
  const auto folded = vtk::DataArrayValueRange<1>(folds);
  const vtkIdType count = growth->GetNumberOfTuples();
  this->Components = withGradient ? 4 : 1;
  this->Values.assign(half ? 0 : count * this->Components, 0.0f);
  this->HalfValues.assign(half ? count * this->Components : 0, 0);
  float physicalToIndex[9];
  const glm::dmat3 inverse = glm::inverse(deformcast::IndexToPhysical(field));
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      physicalToIndex[3 * column + row] = static_cast<float>(inverse[column][row]);
    }
  }
  const int* dimensions = this->Dimensions;
  const vtkIdType slice = vtkIdType(dimensions[0]) * dimensions[1];
  auto store = [&](vtkIdType texel, float value)
  {
    if (half)
    {
      this->HalfValues[texel] = deformcast::HalfFromFloat(value);
    }
    else
    {
      this->Values[texel] = FloatTexel(value);
    }
  };
  vtkSMPTools::For(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const float d =
          DeterminantMinusOne(static_cast<float>(g[i]), static_cast<double>(folded[i]) != 0.0);
        const vtkIdType texel = i * this->Components;
        if (half)
        {
          this->HalfValues[texel] = deformcast::HalfDeterminantMinusOne(d);
        }
        else
        {
          this->Values[texel] = FloatTexel(d);
        }
        if (withGradient)
        {
          const int z = static_cast<int>(i / slice);
          const int y = static_cast<int>((i - z * slice) / dimensions[0]);
          const int x = static_cast<int>(i - z * slice - vtkIdType(y) * dimensions[0]);
          const std::array<float, 3> gradient =
            FocusMeasureGradient(g, dimensions, physicalToIndex, x, y, z);
          for (int c = 0; c < 3; ++c)
          {
            store(texel + 1 + c, gradient[c]);
          }
        }
      }
    });
}

bool vtkDeformationGrowthMeasure::Upload(vtkOpenGLRenderWindow* window, std::string& error)
{
  const bool half = !this->HalfValues.empty();
  const bool gradient = this->Components == 4;
  auto create = [&]
  {
    return half ? this->Texture.CreateHalf(
                    window, this->Dimensions, this->Components, this->HalfValues.data())
                : this->Texture.Create(window, gradient ? GL_RGBA32F : GL_R32F, this->Dimensions,
                    this->Components, this->Values.data());
  };
  // The upload's time is what a parameter change costs.
  if (!vtkDeformationTexture::CreateFinished(create, this->UploadSeconds))
  {
    error = "the GPU refused the measure texture (out of memory?)";
    return false;
  }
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
  const vtkIdType texel = i * this->Components;
  return this->HalfValues.empty() ? this->Values[texel]
                                  : deformcast::FloatFromHalf(this->HalfValues[texel]);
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
