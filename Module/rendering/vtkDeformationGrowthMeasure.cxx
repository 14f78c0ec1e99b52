#include "vtkDeformationGrowthMeasure.h"

#include "vtkDataArray.h"
#include "vtkDeformationFieldTexture.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <vector>

using FocusKind = vtkDeformationShaderVariant::FocusKind;

vtkDeformationGrowthMeasure::vtkDeformationGrowthMeasure() = default;
vtkDeformationGrowthMeasure::~vtkDeformationGrowthMeasure() = default;

bool vtkDeformationGrowthMeasure::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkImageData* field,
  vtkDeformationVolumeProperty* property, std::string& error)
{
  if (variant.Focus != FocusKind::GrowthMeasureTexture)
  {
    return true;
  }
  const bool computed = field == this->ComputedField && field->GetMTime() <= this->ComputeTime &&
    property->GetSigmaMTime() <= this->ComputeTime;
  if (computed && this->Texture.IsCurrent(window))
  {
    return true;
  }
  if (!computed)
  {
    // Reverse semantics is a sign in the shader, so the texture holds the
    // fixed -> moving growth whatever that switch says.
    this->Filter->SetInputData(field);
    this->Filter->SetDerivativeMethodToGaussian();
    this->Filter->SetSigma(property->GetSigma());
    this->Filter->ReverseSemanticsOff();
    this->Filter->Update();
    this->ComputedField = field;
    this->ComputeTime.Modified();
    ++this->Computations;
  }
  return this->Upload(window, this->Filter->GetOutput(), error);
}

bool vtkDeformationGrowthMeasure::Upload(
  vtkOpenGLRenderWindow* window, vtkImageData* measures, std::string& error)
{
  vtkDataArray* growth =
    measures->GetPointData()->GetArray(vtkDeformationMeasures::GrowthArrayName());
  vtkDataArray* folds =
    measures->GetPointData()->GetArray(vtkDeformationMeasures::FoldMaskArrayName());
  if (!growth || !folds)
  {
    error = "the Gaussian measures could not be computed";
    return false;
  }
  const vtkIdType count = growth->GetNumberOfTuples();
  std::vector<float> interleaved(2 * count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    interleaved[2 * i] = static_cast<float>(growth->GetComponent(i, 0));
    interleaved[2 * i + 1] = static_cast<float>(folds->GetComponent(i, 0));
  }
  int dimensions[3];
  measures->GetDimensions(dimensions);

  if (!this->Texture.Create(window, GL_RG32F, dimensions, 2, interleaved.data()))
  {
    error = "the GPU refused the measure texture (out of memory?)";
    return false;
  }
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

vtkImageData* vtkDeformationGrowthMeasure::GetMeasures() const
{
  return this->Filter->GetOutput();
}

void vtkDeformationGrowthMeasure::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationGrowthMeasure::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
}
