#include "vtkDeformationBSplineTexture.h"

#include "DeformationGrid.h"
#include "DeformationOpenGL.h"

#include "vtkDataArray.h"
#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>

namespace
{
glm::dmat4 FromVtk(vtkMatrix4x4* matrix)
{
  glm::dmat4 result(1.0);
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      result[column][row] = matrix->GetElement(row, column);
    }
  }
  return result;
}

/// x = D diag(s) (i + extent minimum) + origin: voxel index to physical.
glm::dmat4 IndexToPhysical4(vtkImageData* image)
{
  const glm::dmat3 linear = deformcast::IndexToPhysical(image);
  const int* extent = image->GetExtent();
  const double* origin = image->GetOrigin();
  glm::dmat4 result(linear);
  result[3] = glm::dvec4(linear * glm::dvec3(extent[0], extent[2], extent[4]) +
      glm::dvec3(origin[0], origin[1], origin[2]),
    1.0);
  return result;
}

template <int N>
void Store(const glm::mat<N, N, double>& matrix, float* columnMajor)
{
  for (int column = 0; column < N; ++column)
  {
    for (int row = 0; row < N; ++row)
    {
      columnMajor[N * column + row] = static_cast<float>(matrix[column][row]);
    }
  }
}

void StoreRows(const glm::dmat3& matrix, double rows[3][3])
{
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      rows[row][column] = matrix[column][row];
    }
  }
}
}

vtkDeformationBSplineTexture::vtkDeformationBSplineTexture() = default;
vtkDeformationBSplineTexture::~vtkDeformationBSplineTexture() = default;

vtkIdType vtkDeformationBSplineTexture::TextureBytes(vtkDeformationBSplineChain* chain)
{
  vtkImageData* coefficients =
    chain->GetBSpline() ? chain->GetBSpline()->GetCoefficients() : nullptr;
  return coefficients ? coefficients->GetNumberOfPoints() * 4 * vtkIdType(sizeof(float)) : 0;
}

bool vtkDeformationBSplineTexture::Prepare(vtkOpenGLRenderWindow* window,
  vtkDeformationBSplineChain* chain, vtkImageData* field, std::string& error)
{
  vtkDeformationBSplineTransform* bspline = chain->GetBSpline();
  const bool current = this->Texture.IsCurrent(window) && bspline == this->UploadedBSpline &&
    bspline->GetMTime() <= this->UploadTime;
  if (!current && !this->Upload(window, chain, error))
  {
    return false;
  }
  const vtkMTimeType chainTime = std::max(chain->GetMTime(), bspline->GetMTime());
  if (!current || chainTime != this->ComposedChainTime || field != this->ComposedField ||
    field->GetMTime() != this->ComposedFieldTime)
  {
    ComposeUniforms(chain, field, this->Uniforms);
    field->GetDimensions(this->ComposedDimensions);
    this->ComposedChainTime = chainTime;
    this->ComposedField = field;
    this->ComposedFieldTime = field->GetMTime();
    ++this->Version;
  }
  return true;
}

bool vtkDeformationBSplineTexture::Upload(
  vtkOpenGLRenderWindow* window, vtkDeformationBSplineChain* chain, std::string& error)
{
  vtkDeformationBSplineTransform* bspline = chain->GetBSpline();
  vtkImageData* coefficients = bspline->GetCoefficients();
  vtkDataArray* array = deformcast::FindDisplacement(coefficients->GetPointData());
  coefficients->GetDimensions(this->Size);
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(window);
  if (*std::max_element(this->Size, this->Size + 3) > largest)
  {
    error = "the B-spline's coefficient grid exceeds the GPU's largest 3D texture (" +
      std::to_string(largest) + ")";
    return false;
  }
  this->Values.resize(3 * static_cast<size_t>(array->GetNumberOfTuples()));
  for (vtkIdType node = 0; node < array->GetNumberOfTuples(); ++node)
  {
    for (int component = 0; component < 3; ++component)
    {
      this->Values[3 * node + component] = static_cast<float>(array->GetComponent(node, component));
    }
  }
  this->Order = bspline->GetSplineOrder();
  this->Clamp = bspline->GetBorderMode() == vtkDeformationBSplineTransform::CLAMP;
  this->ReleaseGraphicsResources();
  // Four floats per texel, as the field's: the filtered reads of the cubic
  // form are faster so on llvmpipe, and GPUs store RGB32F as four anyway.
  if (!this->Texture.Create(window, GL_RGBA32F, this->Size, 3, this->Values.data()))
  {
    error = "the GPU refused the B-spline's coefficient texture (out of memory?)";
    return false;
  }
  this->UploadedBSpline = bspline;
  this->UploadTime.Modified();
  ++this->Uploads;
  return true;
}

void vtkDeformationBSplineTexture::ComposeUniforms(
  vtkDeformationBSplineChain* chain, vtkImageData* field, ChainUniforms& uniforms)
{
  vtkImageData* coefficients = chain->GetBSpline()->GetCoefficients();
  const glm::dmat4 pre = FromVtk(chain->GetPreMatrix());
  const glm::dmat4 post = FromVtk(chain->GetPostMatrix());
  const glm::dmat4 physicalToIndex = glm::inverse(IndexToPhysical4(coefficients));
  const glm::dmat4 fieldIndexToPhysical = IndexToPhysical4(field);
  int dimensions[3];
  field->GetDimensions(dimensions);
  // Texture coordinate f of voxel i is (i + 0.5) / N.
  glm::dmat4 textureToFieldIndex(1.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    textureToFieldIndex[axis][axis] = dimensions[axis];
    textureToFieldIndex[3][axis] = -0.5;
  }
  const glm::dmat4 fieldIndexToIndex = physicalToIndex * pre * fieldIndexToPhysical;
  Store<4>(fieldIndexToIndex * textureToFieldIndex, uniforms.FieldTextureToIndex);
  const glm::dmat3 indexPerPhysical = glm::dmat3(physicalToIndex) * glm::dmat3(pre);
  const glm::dmat3 linearGradient = glm::dmat3(post) * glm::dmat3(pre) - glm::dmat3(1.0);
  glm::dmat4 linearDisplacement = post * pre;
  for (int axis = 0; axis < 3; ++axis)
  {
    linearDisplacement[axis][axis] -= 1.0;
  }
  Store<3>(indexPerPhysical, uniforms.IndexPerPhysical);
  Store<3>(glm::dmat3(post), uniforms.PostMatrix);
  Store<3>(linearGradient, uniforms.LinearGradient);
  Store<4>(
    linearDisplacement * fieldIndexToPhysical * textureToFieldIndex, uniforms.LinearDisplacement);
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      uniforms.Rows.FieldIndexToIndex[row][column] = fieldIndexToIndex[column][row];
      uniforms.Rows.FieldIndexToPhysical[row][column] = fieldIndexToPhysical[column][row];
    }
  }
  StoreRows(indexPerPhysical, uniforms.Rows.IndexPerPhysical);
  StoreRows(glm::dmat3(post), uniforms.Rows.Post);
  StoreRows(linearGradient, uniforms.Rows.LinearGradient);
}

void vtkDeformationBSplineTexture::Bind(vtkShaderProgram* program)
{
  this->Texture.Bind(program, "dc_bsplineCoefficients");
  const float size[3] = { float(this->Size[0]), float(this->Size[1]), float(this->Size[2]) };
  program->SetUniform3f("dc_bsplineSize", size);
  program->SetUniformi("dc_bsplineOrder", this->Order);
  program->SetUniformi("dc_bsplineClamp", this->Clamp ? 1 : 0);
  program->SetUniformMatrix4x4("dc_fieldTextureToBSplineIndex", this->Uniforms.FieldTextureToIndex);
  program->SetUniformMatrix3x3("dc_bsplineIndexPerPhysical", this->Uniforms.IndexPerPhysical);
  program->SetUniformMatrix3x3("dc_bsplinePostMatrix", this->Uniforms.PostMatrix);
  program->SetUniformMatrix3x3("dc_bsplineLinearGradient", this->Uniforms.LinearGradient);
  program->SetUniformMatrix4x4("dc_bsplineLinearDisplacement", this->Uniforms.LinearDisplacement);
}

void vtkDeformationBSplineTexture::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationBSplineTexture::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->UploadedBSpline = nullptr;
}

void vtkDeformationBSplineTexture::PrepareBounds(vtkDeformationBSplineChain* chain)
{
  if (this->BoundsVersion != this->Version)
  {
    this->Bounds.Compute(chain, this->ComposedDimensions, this->Uniforms.Rows, this->Values,
      this->Size, this->Order, this->Clamp);
    this->BoundsVersion = this->Version;
  }
}

void vtkDeformationBSplineTexture::BoundGradient(const int low[3], const int high[3],
  double lowest[9], double highest[9], double determinantMinusOne[2]) const
{
  this->Bounds.BoundGradient(low, high, lowest, highest, determinantMinusOne);
}
