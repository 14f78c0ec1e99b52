#include "vtkDeformationDigitalFolds.h"

#include "DeformationDigitalJacobians.h"
#include "DeformationHalfFloat.h"
#include "vtkDeformationSkipGrid.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkShaderProgram.h"

#include <algorithm>

vtkDeformationDigitalFolds::vtkDeformationDigitalFolds() = default;

vtkDeformationDigitalFolds::~vtkDeformationDigitalFolds() = default;

vtkIdType vtkDeformationDigitalFolds::TextureBytes(
  const vtkDeformationShaderVariant& variant, vtkImageData* field)
{
  return variant.DigitalFolds ? 2 * field->GetNumberOfPoints() : 0;
}

void vtkDeformationDigitalFolds::Compute(vtkImageData* field, vtkDataArray* displacement)
{
  int dimensions[3];
  field->GetDimensions(dimensions);
  const vtkIdType points = field->GetNumberOfPoints();
  std::vector<unsigned char> folded(points);
  deformcast::ComputeDigitalFolds(field, displacement, folded.data(), static_cast<float*>(nullptr));
  this->Mask.resize(points);
  const std::uint16_t one = deformcast::HalfFromFloat(1.0f);
  std::transform(folded.begin(), folded.end(), this->Mask.begin(),
    [one](unsigned char flag) { return flag ? one : std::uint16_t(0); });
  this->FoldedVoxels = std::count(folded.begin(), folded.end(), 1);

  // A position in block b reads the voxels of [b B - 1, (b + 1) B + 1] per
  // axis (interpolation, and round-off in the shader's block of a
  // position), as vtkDeformationSkipGrid bounds them: each folded voxel
  // marks every block whose reach, one voxel wider still, holds it.
  constexpr int size = vtkDeformationSkipGrid::BlockSize;
  int blocks[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    blocks[axis] = (std::max(dimensions[axis], 1) + size - 1) / size;
  }
  this->FoldedBlocks.assign(size_t(blocks[0]) * blocks[1] * blocks[2], 0);
  for (int k = 0; k < dimensions[2]; ++k)
  {
    for (int j = 0; j < dimensions[1]; ++j)
    {
      for (int i = 0; i < dimensions[0]; ++i)
      {
        if (!folded[(vtkIdType(k) * dimensions[1] + j) * dimensions[0] + i])
        {
          continue;
        }
        const int voxel[3] = { i, j, k };
        int low[3], high[3];
        for (int axis = 0; axis < 3; ++axis)
        {
          // Blocks b with b B - 2 <= voxel <= (b + 1) B + 2.
          low[axis] = std::max(0, (voxel[axis] - 2) / size - 1);
          high[axis] = std::min(blocks[axis] - 1, (voxel[axis] + 2) / size);
        }
        for (int bz = low[2]; bz <= high[2]; ++bz)
        {
          for (int by = low[1]; by <= high[1]; ++by)
          {
            for (int bx = low[0]; bx <= high[0]; ++bx)
            {
              this->FoldedBlocks[(size_t(bz) * blocks[1] + by) * blocks[0] + bx] = 1;
            }
          }
        }
      }
    }
  }
  ++this->Computations;
}

bool vtkDeformationDigitalFolds::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkImageData* field, vtkDataArray* displacement)
{
  if (!variant.DigitalFolds)
  {
    this->ReleaseGraphicsResources();
    return true;
  }
  if (field != this->BuiltField || field->GetMTime() > this->BuiltTime ||
    displacement->GetMTime() > this->BuiltTime)
  {
    this->Compute(field, displacement);
    this->BuiltField = field;
    this->BuiltTime.Modified();
    this->Uploaded = false;
  }
  if (!this->Uploaded || !this->Texture.IsCurrent(window))
  {
    int size[3];
    field->GetDimensions(size);
    this->Uploaded = this->Texture.CreateHalf(window, size, 1, this->Mask.data());
  }
  return this->Uploaded;
}

void vtkDeformationDigitalFolds::Bind(
  vtkShaderProgram* program, const vtkDeformationShaderVariant& variant)
{
  if (variant.DigitalFolds)
  {
    this->Texture.Bind(program, "dc_digitalFolds");
  }
}

void vtkDeformationDigitalFolds::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationDigitalFolds::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->Uploaded = false;
}
