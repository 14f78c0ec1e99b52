#include "vtkDeformationFieldTexture.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cmath>

vtkDeformationFieldTexture::vtkDeformationFieldTexture() = default;
vtkDeformationFieldTexture::~vtkDeformationFieldTexture() = default;

bool vtkDeformationFieldTexture::Prepare(vtkOpenGLRenderWindow* window, vtkImageData* field,
  vtkDataArray* displacement, std::string& error)
{
  if (!this->UpdateGeometry(field, error))
  {
    return false;
  }
  const bool current = this->Texture && this->Texture->GetContext() == window &&
    this->Texture->GetHandle() != 0 && field == this->UploadedField &&
    displacement == this->UploadedArray && field->GetMTime() <= this->UploadTime &&
    displacement->GetMTime() <= this->UploadTime;
  return current || this->Upload(window, field, displacement, error);
}

bool vtkDeformationFieldTexture::UpdateGeometry(vtkImageData* field, std::string& error)
{
  // index = inverse(D diag(s)) (x - origin) - extent minimum; the texture
  // coordinate of voxel i along an axis of N voxels is (i + 0.5) / N.
  vtkNew<vtkMatrix4x4> physicalToIndex;
  double indexToPhysical[16];
  vtkImageData::ComputeIndexToPhysicalMatrix(field->GetOrigin(), field->GetSpacing(),
    field->GetDirectionMatrix()->GetData(), indexToPhysical);
  physicalToIndex->DeepCopy(indexToPhysical);
  if (physicalToIndex->Determinant() == 0.0)
  {
    error = "the field's spacing or direction matrix is singular";
    return false;
  }
  physicalToIndex->Invert();
  int dimensions[3];
  field->GetDimensions(dimensions);
  const int* extent = field->GetExtent();
  for (int row = 0; row < 3; ++row)
  {
    this->Dimensions[row] = static_cast<float>(dimensions[row]);
    for (int column = 0; column < 4; ++column)
    {
      double value = physicalToIndex->GetElement(row, column);
      if (column == 3)
      {
        value += 0.5 - extent[2 * row];
      }
      this->PhysicalToFieldTexture[4 * column + row] = static_cast<float>(value / dimensions[row]);
      if (column < 3)
      {
        this->PhysicalToIndex[3 * column + row] =
          static_cast<float>(physicalToIndex->GetElement(row, column));
      }
    }
  }
  for (int column = 0; column < 4; ++column)
  {
    this->PhysicalToFieldTexture[4 * column + 3] = column == 3 ? 1.0f : 0.0f;
  }
  return true;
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

  vtkSmartPointer<vtkFloatArray> values = vtkFloatArray::FastDownCast(displacement);
  if (!values)
  {
    values = vtkSmartPointer<vtkFloatArray>::New();
    values->DeepCopy(displacement);
  }
  this->MaximumMagnitude = 0.0;
  const float* u = values->GetPointer(0);
  for (vtkIdType i = 0, n = values->GetNumberOfTuples(); i < n; ++i, u += 3)
  {
    const double magnitude = std::sqrt(double(u[0]) * u[0] + double(u[1]) * u[1] + double(u[2]) * u[2]);
    if (std::isfinite(magnitude) && magnitude > this->MaximumMagnitude)
    {
      this->MaximumMagnitude = magnitude;
    }
  }

  this->ReleaseGraphicsResources(this->Texture ? this->Texture->GetContext() : nullptr);
  this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  this->Texture->SetContext(window);
  // Full float precision: growth is a difference of neighbouring samples.
  this->Texture->SetInternalFormat(GL_RGB32F);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!this->Texture->Create3DFromRaw(dimensions[0], dimensions[1], dimensions[2], 3, VTK_FLOAT,
        values->GetVoidPointer(0)))
  {
    error = "the GPU refused the field texture (out of memory?)";
    this->Texture = nullptr;
    return false;
  }
  this->UploadedField = field;
  this->UploadedArray = displacement;
  this->UploadTime.Modified();
  ++this->Uploads;
  return true;
}

void vtkDeformationFieldTexture::Bind(vtkShaderProgram* program)
{
  this->Texture->Activate();
  program->SetUniformi("dv_field", this->Texture->GetTextureUnit());
  program->SetUniform3f("dv_fieldDimensions", this->Dimensions);
  program->SetUniformMatrix4x4("dv_physicalToFieldTexture", this->PhysicalToFieldTexture);
}

void vtkDeformationFieldTexture::Unbind()
{
  if (this->Texture)
  {
    this->Texture->Deactivate();
  }
}

void vtkDeformationFieldTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture && window)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
  this->UploadedField = nullptr;
  this->UploadedArray = nullptr;
}
