#include "DeformationGrid.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

#include <cmath>
#include <sstream>

namespace deformcast
{
namespace
{
bool IsFinite(const glm::dmat3& matrix)
{
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      if (!std::isfinite(matrix[column][row]))
      {
        return false;
      }
    }
  }
  return true;
}

// Relative to the column lengths, so that a tiny spacing is not mistaken for
// a singular direction matrix.
bool IsInvertible(const glm::dmat3& matrix)
{
  const double scale = glm::length(matrix[0]) * glm::length(matrix[1]) * glm::length(matrix[2]);
  return IsFinite(matrix) && std::abs(glm::determinant(matrix)) > 1e-12 * scale &&
    IsFinite(glm::inverse(matrix));
}
}

Grid MakeGrid(vtkImageData* image)
{
  Grid grid;
  image->GetDimensions(grid.Size);
  grid.RowStride = grid.Size[0];
  grid.SliceStride = static_cast<vtkIdType>(grid.Size[0]) * grid.Size[1];
  return grid;
}

glm::dmat3 IndexToPhysical(vtkImageData* image)
{
  const double* direction = image->GetDirectionMatrix()->GetData();
  const double* spacing = image->GetSpacing();
  glm::dmat3 indexToPhysical;
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      indexToPhysical[column][row] = direction[3 * row + column] * spacing[column];
    }
  }
  return indexToPhysical;
}

std::string DescribeGridProblem(vtkImageData* image)
{
  std::ostringstream problem;
  const int* extent = image->GetExtent();
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    problem << "the image is empty (extent " << extent[0] << " " << extent[1] << " " << extent[2]
            << " " << extent[3] << " " << extent[4] << " " << extent[5] << ")";
    return problem.str();
  }
  const double* spacing = image->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(spacing[axis] > 0.0 && std::isfinite(spacing[axis])))
    {
      problem << "the spacing along "
              << "xyz"[axis] << " is " << spacing[axis] << "; it must be positive and finite";
      return problem.str();
    }
  }
  if (!IsInvertible(IndexToPhysical(image)))
  {
    return "the direction matrix is singular or not finite";
  }
  return std::string();
}

vtkDataArray* FindDisplacement(vtkPointData* points)
{
  if (vtkDataArray* vectors = points->GetVectors())
  {
    return vectors;
  }
  for (int index = 0; index < points->GetNumberOfArrays(); ++index)
  {
    vtkDataArray* array = points->GetArray(index);
    if (array && array->GetNumberOfComponents() == 3)
    {
      return array;
    }
  }
  return nullptr;
}
}
