#include "DeformationUnitScaleDifferences.h"

#include "DeformationCentralDifferences.h"
#include "DeformationLargeAllocation.h"
#include "DeformationProgress.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>

namespace deformcast
{
namespace
{
template <typename T>
DEFORMCAST_VECTORISED void Deinterleave(const T* __restrict tuples, vtkIdType count,
  double* __restrict x, double* __restrict y, double* __restrict z)
{
  for (vtkIdType tuple = 0; tuple < count; ++tuple)
  {
    x[tuple] = static_cast<double>(tuples[3 * tuple]);
    y[tuple] = static_cast<double>(tuples[3 * tuple + 1]);
    z[tuple] = static_cast<double>(tuples[3 * tuple + 2]);
  }
}

/// Three consecutive input slices, each de-interleaved into one plane per
/// component, so that the stencil at h = 1 reads contiguous values the
/// compiler can load as vectors; every slice of a thread's range is
/// de-interleaved once. The planes hold doubles whatever the input type, so
/// the per-voxel loop is compiled once rather than once per type.
class SliceRing
{
public:
  /// Component @a component of slice @a k, which must be loaded.
  const double* Plane(int k, int component) const
  {
    return this->Data.data() + (3 * (k % 3) + component) * this->PlaneSize;
  }

  template <typename T>
  void Load(const T* values, const Grid& grid, int k)
  {
    if (this->Data.empty())
    {
      this->PlaneSize = grid.SliceStride;
      this->Data.resize(9 * static_cast<size_t>(this->PlaneSize));
    }
    if (this->Loaded[k % 3] != k)
    {
      double* x = this->Data.data() + 3 * (k % 3) * this->PlaneSize;
      Deinterleave(values + 3 * k * this->PlaneSize, this->PlaneSize, x, x + this->PlaneSize,
        x + 2 * this->PlaneSize);
      this->Loaded[k % 3] = k;
    }
  }

private:
  LargeVector<double> Data;
  vtkIdType PlaneSize = 0;
  int Loaded[3] = { -1, -1, -1 };
};

/// The five rows, one plane per component, that the stencil at h = 1 reads
/// for row (j, k): the row and its neighbours along y and z, clamped into the
/// grid as MakeAxisStencil clamps them, so that a face row differences
/// itself against its one neighbour.
struct UnitScaleRows
{
  UnitScaleRows(const SliceRing& ring, const Grid& grid, int j, int k)
  {
    const int jPlus = std::min(j + 1, grid.Size[1] - 1);
    const int jMinus = std::max(j - 1, 0);
    const int kPlus = std::min(k + 1, grid.Size[2] - 1);
    const int kMinus = std::max(k - 1, 0);
    for (int component = 0; component < 3; ++component)
    {
      const double* slice = ring.Plane(k, component);
      this->Center[component] = slice + j * grid.RowStride;
      this->Plus[0][component] = slice + jPlus * grid.RowStride;
      this->Minus[0][component] = slice + jMinus * grid.RowStride;
      this->Plus[1][component] = ring.Plane(kPlus, component) + j * grid.RowStride;
      this->Minus[1][component] = ring.Plane(kMinus, component) + j * grid.RowStride;
    }
    this->Distances = glm::dvec3(2.0, jPlus - jMinus, kPlus - kMinus);
  }

  static glm::dvec3 At(const double* const (&planes)[3], int i)
  {
    return glm::dvec3(planes[0][i], planes[1][i], planes[2][i]);
  }

  /// Voxel i's differences, undivided: along x between voxels @a plus and
  /// @a minus, scaled to span Distances[0] (exactly: by 1 or 2).
  glm::dmat3 DifferencesAt(int i, int plus, int minus, double xScale) const
  {
    return glm::dmat3((At(this->Center, plus) - At(this->Center, minus)) * xScale,
      At(this->Plus[0], i) - At(this->Minus[0], i), At(this->Plus[1], i) - At(this->Minus[1], i));
  }

  const double* Center[3];
  const double* Plus[2][3];  // [y, z][component]
  const double* Minus[2][3]; // [y, z][component]
  glm::dvec3 Distances;      // index distance each column of DifferencesAt spans
};

// Every sample a plain offset and every derivative one subtraction: the
// division by the distance spanned is in @a targets
// (RowTargets::ForDifferencesSpanning). The determinant follows in the same
// loop, from registers. The two x faces difference against their one
// neighbour.
template <typename Targets>
DEFORMCAST_VECTORISED void WriteUnitScaleRow(
  const UnitScaleRows rows, int length, const Targets targets)
{
  DEFORMCAST_INDEPENDENT_ITERATIONS
  for (int i = 1; i + 1 < length; ++i)
  {
    targets.Write(i, rows.DifferencesAt(i, i + 1, i - 1, 1.0));
  }
  // The faces' differences span one voxel (length >= 2).
  const int last = length - 1;
  targets.Write(0, rows.DifferencesAt(0, 1, 0, 2.0));
  targets.Write(last, rows.DifferencesAt(last, last, last - 1, 2.0));
}

/// Slices in parallel, each from the ring, row by row.
template <typename T>
void ComputeUnitScale(
  const T* values, const Grid& grid, const MeasureWriter& writer, ProgressReporter& progress)
{
  vtkSMPThreadLocal<SliceRing> rings;
  vtkSMPTools::For(0, grid.Size[2],
    [&](vtkIdType first, vtkIdType last)
    {
      SliceRing& ring = rings.Local();
      RowGradients row;
      row.Resize(grid.Size[0]);
      for (int k = static_cast<int>(first); k < last; ++k)
      {
        ring.Load(values, grid, std::max(k - 1, 0));
        ring.Load(values, grid, k);
        ring.Load(values, grid, std::min(k + 1, grid.Size[2] - 1));
        for (int j = 0; j < grid.Size[1]; ++j)
        {
          const UnitScaleRows rows(ring, grid, j, k);
          writer.WriteRow(grid.Tuple(0, j, k), row, rows.Center,
            [&](const auto& targets) {
              WriteUnitScaleRow(rows, grid.Size[0], targets.ForDifferencesSpanning(rows.Distances));
            });
        }
      }
      progress.Advance((last - first) * grid.Size[1]);
    });
}
}

void ComputeUnitScaleDifferences(vtkDataArray* displacement, const Grid& grid,
  const MeasureWriter& writer, ProgressReporter& progress)
{
  // One voxel along an axis spans no distance: no derivative there, which
  // the general stencils give as zero.
  if (grid.Size[0] < 2 || grid.Size[1] < 2 || grid.Size[2] < 2)
  {
    ComputeCentralDifferences(displacement, grid, 1.0, writer, progress);
    return;
  }
  RunOnRawValues(
    displacement, [&](const auto* values) { ComputeUnitScale(values, grid, writer, progress); });
}
}
