/**
 * @file DeformationGrid.h
 * @brief A vtkImageData's index-to-physical map as GLM, for the filters and
 * the mapper that evaluate or differentiate per voxel, where its points lie
 * in a point array, and what makes a grid or a displacement field unusable
 * (private to the module).
 *
 * vtkImageData stores the map x = origin + D diag(spacing) index as a
 * row-major 4x4 (vtkMatrix4x4, ComputeIndexToPhysicalMatrix); GLM matrices
 * are column-major, so the conversion lives here once.
 */
#ifndef DeformationGrid_h
#define DeformationGrid_h

#include "vtkType.h"

#include <glm/glm.hpp>

#include <array>
#include <string>

class vtkDataArray;
class vtkImageData;
class vtkPointData;

namespace deformcast
{
/// x = Linear * index + Translation.
struct AffineMap
{
  glm::dmat3 Linear;
  glm::dvec3 Translation;

  glm::dvec3 operator()(const glm::dvec3& index) const
  {
    return this->Linear * index + this->Translation;
  }
};

/// From a row-major 4x4 affine matrix.
inline AffineMap AffineMapFromRowMajor(const double matrix[16])
{
  AffineMap map;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      map.Linear[column][row] = matrix[4 * row + column];
    }
    map.Translation[row] = matrix[4 * row + 3];
  }
  return map;
}

/// Point (i, j, k) of the grid is tuple i + j * RowStride + k * SliceStride.
struct Grid
{
  int Size[3];
  vtkIdType RowStride;
  vtkIdType SliceStride;

  vtkIdType Tuple(int i, int j, int k) const
  {
    return i + j * this->RowStride + k * this->SliceStride;
  }
};

Grid MakeGrid(vtkImageData* image);

/// The (i, j, k) of point @a id of a grid of @a dimensions (x fastest).
inline std::array<int, 3> PointIndex(long long id, const int dimensions[3])
{
  return { static_cast<int>(id % dimensions[0]),
    static_cast<int>((id / dimensions[0]) % dimensions[1]),
    static_cast<int>(id / (static_cast<long long>(dimensions[0]) * dimensions[1])) };
}

/// d x / d index of @a image: column k is the physical step along index axis k.
glm::dmat3 IndexToPhysical(vtkImageData* image);

/**
 * Why @a image cannot carry derivatives: an empty extent, a spacing that is
 * not positive and finite, a direction that is singular or not finite; empty
 * when it can.
 */
std::string DescribeGridProblem(vtkImageData* image);

/// The active vectors, else the first 3-component array; nullptr if neither.
vtkDataArray* FindDisplacement(vtkPointData* points);
}

#endif
