/**
 * @file DeformationCentralDifferences.h
 * @brief vtkDeformationMeasures' central differences at sample spacing h
 * (voxels, fractional h by linear interpolation), voxel by voxel (private to
 * the module).
 *
 * The stencils hold at every voxel, faces included; the h = 1 fast path
 * (DeformationUnitScaleDifferences.h) uses them for the faces, the Gaussian
 * derivatives for sigma 0.
 */
#ifndef DeformationCentralDifferences_h
#define DeformationCentralDifferences_h

#include "DeformationFieldValues.h"
#include "DeformationGrid.h"
#include "DeformationMath.h"
#include "DeformationMeasureWriter.h"

#include <vector>

class vtkDataArray;

namespace deformcast
{
class ProgressReporter;

/// Where the derivative at each index of one axis samples the field: the
/// positions i +- h clamped into the grid, each as the voxel below it and the
/// linear-interpolation weight of the voxel above, and the distance spanned.
struct AxisStencil
{
  struct Sample
  {
    int Lower;
    double Weight; // of voxel Lower + 1; that voxel is only read when Weight > 0
  };

  std::vector<Sample> Plus;
  std::vector<Sample> Minus;
  std::vector<double> Distance;
};

AxisStencil MakeAxisStencil(int size, double h);

/// Central differences at scale h, voxel by voxel through the stencils:
/// valid everywhere (faces, fractional h); without interpolation (integer h)
/// every sample is a voxel.
template <typename T, bool Interpolate>
class CentralDifferenceVoxels
{
public:
  CentralDifferenceVoxels(const T* values, const Grid& grid, double h)
    : Values(values)
    , GridRef(grid)
    , Stencils{ MakeAxisStencil(grid.Size[0], h), MakeAxisStencil(grid.Size[1], h),
      MakeAxisStencil(grid.Size[2], h) }
  {
  }

  /// Voxel i of row (j, k) into element i of @a out.
  void Compute(int i, int j, int k, const RowView<double>& out) const
  {
    const Grid& grid = this->GridRef;
    const vtkIdType point = grid.Tuple(i, j, k);
    out.SetDisplacement(i, ReadTuple(this->Values, point));
    out.SetDerivative(0, i, this->Derivative(0, i, point - i, 1));
    out.SetDerivative(1, i, this->Derivative(1, j, point - j * grid.RowStride, grid.RowStride));
    out.SetDerivative(2, i, this->Derivative(2, k, point - k * grid.SliceStride, grid.SliceStride));
  }

private:
  /// @a lineStart is the tuple at index 0 of the line through the voxel.
  glm::dvec3 Derivative(int axis, int index, vtkIdType lineStart, vtkIdType stride) const
  {
    const AxisStencil& stencil = this->Stencils[axis];
    return deformcast::centralDifference(this->Sample(lineStart, stride, stencil.Plus[index]),
      this->Sample(lineStart, stride, stencil.Minus[index]), stencil.Distance[index]);
  }

  glm::dvec3 Sample(vtkIdType lineStart, vtkIdType stride, const AxisStencil::Sample& sample) const
  {
    const glm::dvec3 lower = ReadTuple(this->Values, lineStart + sample.Lower * stride);
    if constexpr (Interpolate)
    {
      if (sample.Weight > 0.0)
      {
        return glm::mix(
          lower, ReadTuple(this->Values, lineStart + (sample.Lower + 1) * stride), sample.Weight);
      }
    }
    return lower;
  }

  const T* Values;
  const Grid& GridRef;
  AxisStencil Stencils[3];
};

/// The measures of every voxel from central differences at scale @a h.
void ComputeCentralDifferences(vtkDataArray* displacement, const Grid& grid, double h,
  const MeasureWriter& writer, ProgressReporter& progress);
}

#endif
