#include "DeformationCentralDifferences.h"

#include "DeformationProgress.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace deformcast
{
namespace
{
AxisStencil::Sample SampleAt(double position)
{
  const double lower = std::floor(position);
  return { static_cast<int>(lower), position - lower };
}

template <bool Interpolate, typename T>
void ComputeVoxelByVoxel(const T* values, const Grid& grid, double h, const MeasureWriter& writer,
  ProgressReporter& progress)
{
  const CentralDifferenceVoxels<T, Interpolate> voxels(values, grid, h);
  const int rowsPerSlice = grid.Size[1];
  vtkSMPTools::For(0, static_cast<vtkIdType>(rowsPerSlice) * grid.Size[2], rowsPerSlice,
    [&](vtkIdType first, vtkIdType last)
    {
      RowGradients row;
      row.Resize(grid.Size[0]);
      const RowView<double> out(row);
      for (vtkIdType rowIndex = first; rowIndex < last; ++rowIndex)
      {
        const int j = static_cast<int>(rowIndex % rowsPerSlice);
        const int k = static_cast<int>(rowIndex / rowsPerSlice);
        for (int i = 0; i < grid.Size[0]; ++i)
        {
          voxels.Compute(i, j, k, out);
        }
        writer.WriteRow(grid.Tuple(0, j, k), row);
      }
      progress.Advance(last - first);
    });
}
}

AxisStencil MakeAxisStencil(int size, double h)
{
  AxisStencil stencil;
  const double last = size - 1.0;
  for (int i = 0; i < size; ++i)
  {
    const double plus = std::min(i + h, last);
    const double minus = std::max(i - h, 0.0);
    stencil.Plus.push_back(SampleAt(plus));
    stencil.Minus.push_back(SampleAt(minus));
    stencil.Distance.push_back(plus - minus);
  }
  return stencil;
}

void ComputeCentralDifferences(vtkDataArray* displacement, const Grid& grid, double h,
  const MeasureWriter& writer, ProgressReporter& progress)
{
  RunOnRawValues(displacement,
    [&](const auto* values)
    {
      if (h == std::floor(h))
      {
        ComputeVoxelByVoxel<false>(values, grid, h, writer, progress);
      }
      else
      {
        ComputeVoxelByVoxel<true>(values, grid, h, writer, progress);
      }
    });
}
}
