#include "vtkDeformationFieldTexture.h"

#include "DeformationGrid.h"
#include "DeformationOpenGL.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <cmath>

vtkDeformationFieldTexture::vtkDeformationFieldTexture() = default;
vtkDeformationFieldTexture::~vtkDeformationFieldTexture() = default;

bool vtkDeformationFieldTexture::Prepare(vtkOpenGLRenderWindow* window, vtkImageData* field,
  vtkDataArray* displacement, std::string& error)
{
  this->UpdateGeometry(field);
  const bool current = this->Texture.IsCurrent(window) && field == this->UploadedField &&
    displacement == this->UploadedArray && field->GetMTime() <= this->UploadTime &&
    displacement->GetMTime() <= this->UploadTime;
  return current || this->Upload(window, field, displacement, error);
}

void vtkDeformationFieldTexture::UpdateGeometry(vtkImageData* field)
{
  // index = inverse(D diag(s)) (x - origin) - extent minimum; the texture
  // coordinate of voxel i along an axis of N voxels is (i + 0.5) / N. The
  // mapper has checked that the grid is invertible (DescribeGridProblem).
  const glm::dmat3 physicalToIndex = glm::inverse(deformcast::IndexToPhysical(field));
  const double* origin = field->GetOrigin();
  const glm::dvec3 originIndex = physicalToIndex * glm::dvec3(origin[0], origin[1], origin[2]);
  int dimensions[3];
  field->GetDimensions(dimensions);
  const int* extent = field->GetExtent();
  for (int row = 0; row < 3; ++row)
  {
    this->Dimensions[row] = static_cast<float>(dimensions[row]);
    for (int column = 0; column < 3; ++column)
    {
      this->PhysicalToFieldTexture[4 * column + row] =
        static_cast<float>(physicalToIndex[column][row] / dimensions[row]);
      this->PhysicalToIndex[3 * column + row] = static_cast<float>(physicalToIndex[column][row]);
    }
    this->PhysicalToFieldTexture[12 + row] =
      static_cast<float>((-originIndex[row] + 0.5 - extent[2 * row]) / dimensions[row]);
    this->PhysicalToFieldTexture[4 * row + 3] = 0.0f;
  }
  this->PhysicalToFieldTexture[15] = 1.0f;
}

bool vtkDeformationFieldTexture::Upload(vtkOpenGLRenderWindow* window, vtkImageData* field,
  vtkDataArray* displacement, std::string& error)
{
  int dimensions[3];
  field->GetDimensions(dimensions);
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(window);
  if (dimensions[0] > largest || dimensions[1] > largest || dimensions[2] > largest)
  {
    error = "the field exceeds the GPU's largest 3D texture (" + std::to_string(largest) + ")";
    return false;
  }

  // Contiguous float xyz goes up as it is; anything else is converted once.
  using FloatArray = vtkAOSDataArrayTemplate<float>;
  vtkSmartPointer<FloatArray> values = FloatArray::FastDownCast(displacement);
  if (!values)
  {
    values = vtkSmartPointer<FloatArray>::New();
    values->DeepCopy(displacement);
  }
  this->MaximumMagnitude = 0.0;
  const float* u = values->GetPointer(0);
  for (vtkIdType i = 0, n = values->GetNumberOfTuples(); i < n; ++i, u += 3)
  {
    const double magnitude =
      std::sqrt(double(u[0]) * u[0] + double(u[1]) * u[1] + double(u[2]) * u[2]);
    if (std::isfinite(magnitude) && magnitude > this->MaximumMagnitude)
    {
      this->MaximumMagnitude = magnitude;
    }
  }

  this->ReleaseGraphicsResources();
  // Stored with a fourth channel (alpha 1, unread), as GPUs store RGB32F
  // anyway: llvmpipe filters four-float texels faster than three, which
  // cost live central differences a fifth of their frame (BenchmarkRendering).
  if (!this->Texture.Create(window, GL_RGBA32F, dimensions, 3, values->GetPointer(0)))
  {
    error = "the GPU refused the field texture (out of memory?)";
    return false;
  }
  this->UploadedField = field;
  this->UploadedArray = displacement;
  this->UploadTime.Modified();
  ++this->Uploads;
  return true;
}

vtkIdType vtkDeformationFieldTexture::TextureBytes(vtkImageData* field)
{
  return field->GetNumberOfPoints() * 4 * vtkIdType(sizeof(float));
}

void vtkDeformationFieldTexture::Bind(vtkShaderProgram* program)
{
  this->Texture.Bind(program, "dc_field");
  program->SetUniform3f("dc_fieldDimensions", this->Dimensions);
  const float texelSize[3] = { 1.0f / this->Dimensions[0], 1.0f / this->Dimensions[1],
    1.0f / this->Dimensions[2] };
  program->SetUniform3f("dc_fieldTexelSize", texelSize);
  program->SetUniformMatrix4x4("dc_physicalToFieldTexture", this->PhysicalToFieldTexture);
  program->SetUniformMatrix3x3("dc_physicalToIndex", this->PhysicalToIndex);
}

void vtkDeformationFieldTexture::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationFieldTexture::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->UploadedField = nullptr;
  this->UploadedArray = nullptr;
}
