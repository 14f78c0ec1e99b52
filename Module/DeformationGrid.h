/**
 * @file DeformationGrid.h
 * @brief A vtkImageData's index-to-physical map as GLM, for the filters that
 * evaluate or differentiate per voxel (private to the module).
 *
 * vtkImageData stores the map x = origin + D diag(spacing) index as a
 * row-major 4x4 (vtkMatrix4x4, ComputeIndexToPhysicalMatrix); GLM matrices
 * are column-major, so the conversion lives here once.
 */
#ifndef DeformationGrid_h
#define DeformationGrid_h

#include <glm/glm.hpp>

namespace deformview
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
}

#endif
