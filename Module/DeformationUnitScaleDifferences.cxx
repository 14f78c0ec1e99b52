#include "DeformationUnitScaleDifferences.h"

#include "DeformationCentralDifferences.h"
#include "DeformationLargeAllocation.h"
#include "DeformationProgress.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

namespace deformview
{
namespace
{
template <typename T>
DEFORMVIEW_VECTORISED void Deinterleave(
  const T* __restrict tuples, vtkIdType count, T* __restrict x, T* __restrict y, T* __restrict z)
{
  for (vtkIdType tuple = 0; tuple < count; ++tuple)
  {
    x[tuple] = tuples[3 * tuple];
    y[tuple] = tuples[3 * tuple + 1];
    z[tuple] = tuples[3 * tuple + 2];
  }
}

/// Three consecutive input slices, each de-interleaved into one plane per
/// component (in the input's own type), so that the stencil at h = 1 reads
/// contiguous values the compiler can load as vectors; every slice of a
/// thread's range is de-interleaved once.
template <typename T>
class SliceRing
{
public:
  /// Component @a component of slice @a k, which must be loaded.
  const T* Plane(int k, int component) const
  {
    return this->Data.data() + (3 * (k % 3) + component) * this->PlaneSize;
  }

  void Load(const T* values, const Grid& grid, int k)
  {
    if (this->Data.empty())
    {
      this->PlaneSize = grid.SliceStride;
      this->Data.resize(9 * static_cast<size_t>(this->PlaneSize));
    }
    if (this->Loaded[k % 3] != k)
    {
      T* x = this->Data.data() + 3 * (k % 3) * this->PlaneSize;
      Deinterleave(values + 3 * k * this->PlaneSize, this->PlaneSize, x, x + this->PlaneSize,
        x + 2 * this->PlaneSize);
      this->Loaded[k % 3] = k;
    }
  }

private:
  LargeVector<T> Data;
  vtkIdType PlaneSize = 0;
  int Loaded[3] = { -1, -1, -1 };
};

/// The five rows, one plane per component, that the stencil at h = 1 reads
/// for the interior of row (j, k).
template <typename T>
struct UnitScaleRows
{
  UnitScaleRows(const SliceRing<T>& ring, const Grid& grid, int j, int k)
  {
    const vtkIdType row = j * grid.RowStride;
    for (int component = 0; component < 3; ++component)
    {
      this->Center[component] = ring.Plane(k, component) + row;
      this->Plus[0][component] = this->Center[component] + grid.RowStride;
      this->Minus[0][component] = this->Center[component] - grid.RowStride;
      this->Plus[1][component] = ring.Plane(k + 1, component) + row;
      this->Minus[1][component] = ring.Plane(k - 1, component) + row;
    }
  }

  static glm::dvec3 At(const T* const (&planes)[3], int i)
  {
    return glm::dvec3(static_cast<double>(planes[0][i]), static_cast<double>(planes[1][i]),
      static_cast<double>(planes[2][i]));
  }

  const T* Center[3];
  const T* Plus[2][3];  // [y, z][component]
  const T* Minus[2][3]; // [y, z][component]
};

// Every sample a plain offset and every distance the constant 2, so the
// division in centralDifference compiles to an exact multiplication by 1/2;
// the measures follow in the same loop, from registers.
template <typename T, typename Targets>
DEFORMVIEW_VECTORISED void WriteUnitScaleInterior(
  const UnitScaleRows<T> rows, int length, const Targets targets)
{
  using Rows = UnitScaleRows<T>;
  DEFORMVIEW_INDEPENDENT_ITERATIONS
  for (int i = 1; i + 1 < length; ++i)
  {
    const glm::dmat3 indexGradient(deformview::centralDifference(Rows::At(rows.Center, i + 1),
                                     Rows::At(rows.Center, i - 1), 2.0),
      deformview::centralDifference(Rows::At(rows.Plus[0], i), Rows::At(rows.Minus[0], i), 2.0),
      deformview::centralDifference(Rows::At(rows.Plus[1], i), Rows::At(rows.Minus[1], i), 2.0));
    targets.Write(i, Rows::At(rows.Center, i), indexGradient);
  }
}

/// Slices in parallel, the interior of each slice from the ring, its faces
/// voxel by voxel.
template <typename T>
void ComputeUnitScale(
  const T* values, const Grid& grid, const MeasureWriter& writer, ProgressReporter& progress)
{
  const CentralDifferenceVoxels<T, false> voxels(values, grid, 1.0);
  const bool hasInterior = grid.Size[0] > 2 && grid.Size[1] > 2 && grid.Size[2] > 2;
  vtkSMPThreadLocal<SliceRing<T>> rings;
  vtkSMPTools::For(0, grid.Size[2],
    [&](vtkIdType first, vtkIdType last)
    {
      SliceRing<T>& ring = rings.Local();
      RowGradients row;
      row.Resize(grid.Size[0]);
      const RowView<double> out(row);
      for (int k = static_cast<int>(first); k < last; ++k)
      {
        const bool interiorSlice = hasInterior && k > 0 && k + 1 < grid.Size[2];
        for (int neighbour = -1; interiorSlice && neighbour <= 1; ++neighbour)
        {
          ring.Load(values, grid, k + neighbour);
        }
        for (int j = 0; j < grid.Size[1]; ++j)
        {
          if (interiorSlice && j > 0 && j + 1 < grid.Size[1])
          {
            const int lastVoxel = grid.Size[0] - 1;
            voxels.Compute(0, j, k, out);
            voxels.Compute(lastVoxel, j, k, out);
            writer.WriteRow(grid.Tuple(0, j, k), row,
              [&](const auto& targets)
              {
                WriteUnitScaleInterior(UnitScaleRows<T>(ring, grid, j, k), grid.Size[0], targets);
                WriteMeasures(RowView<const double>(row), 0, 1, targets);
                WriteMeasures(RowView<const double>(row), lastVoxel, lastVoxel + 1, targets);
              });
          }
          else
          {
            for (int i = 0; i < grid.Size[0]; ++i)
            {
              voxels.Compute(i, j, k, out);
            }
            writer.WriteRow(grid.Tuple(0, j, k), row);
          }
        }
      }
      progress.Advance((last - first) * grid.Size[1]);
    });
}
}

void ComputeUnitScaleDifferences(vtkDataArray* displacement, const Grid& grid,
  const MeasureWriter& writer, ProgressReporter& progress)
{
  RunOnRawValues(
    displacement, [&](const auto* values) { ComputeUnitScale(values, grid, writer, progress); });
}
}
