#include "DeformationGaussianDerivatives.h"

#include "DeformationGaussianKernels.h"
#include "DeformationLargeAllocation.h"
#include "DeformationProgress.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>

namespace deformcast
{
namespace
{
int Clamp(int index, int size)
{
  return std::min(std::max(index, 0), size - 1);
}

/// out = sum over m of Smooth[m] (line(+m) + line(-m)); @a line(offset)
/// returns the line (a span of @a length values) at that tap offset.
template <typename TapLine>
DEFORMCAST_VECTORISED void SmoothLine(
  const TapLine& line, const AxisKernels& kernels, vtkIdType length, double* out)
{
  const auto* center = line(0);
  for (vtkIdType e = 0; e < length; ++e)
  {
    out[e] = kernels.Smooth[0] * static_cast<double>(center[e]);
  }
  for (int m = 1; m <= kernels.Radius(); ++m)
  {
    const auto* plus = line(m);
    const auto* minus = line(-m);
    const double weight = kernels.Smooth[m];
    for (vtkIdType e = 0; e < length; ++e)
    {
      out[e] += weight * (static_cast<double>(plus[e]) + static_cast<double>(minus[e]));
    }
  }
}

/// The derivative across lines; @a distance is what central differences at
/// h = 1 span at this line (sigma 0).
template <typename TapLine>
DEFORMCAST_VECTORISED void DeriveAcrossLines(
  const TapLine& line, const AxisKernels& kernels, double distance, vtkIdType length, double* out)
{
  if (kernels.UsesCentralDifference)
  {
    const auto* plus = line(1);
    const auto* minus = line(-1);
    for (vtkIdType tuple = 0; tuple < length / 3; ++tuple)
    {
      WriteTuple(
        deformcast::centralDifference(ReadTuple(plus, tuple), ReadTuple(minus, tuple), distance),
        out + 3 * tuple);
    }
    return;
  }
  std::fill(out, out + length, 0.0);
  for (int m = 1; m <= kernels.Radius(); ++m)
  {
    const auto* plus = line(m);
    const auto* minus = line(-m);
    const double weight = kernels.Derivative[m];
    for (vtkIdType e = 0; e < length; ++e)
    {
      out[e] += weight * (static_cast<double>(plus[e]) - static_cast<double>(minus[e]));
    }
  }
}

/// Buffers of the separable pipeline, 3 values per voxel; one set per thread.
struct GaussianScratch
{
  void Resize(const Grid& grid, int radiusX)
  {
    const vtkIdType slice = 3 * grid.SliceStride;
    const vtkIdType row = 3 * static_cast<vtkIdType>(grid.Size[0]);
    this->SmoothZ.resize(slice);
    this->DeriveZ.resize(slice);
    this->SmoothZY.resize(slice);
    this->SmoothZDeriveY.resize(slice);
    this->DeriveZSmoothY.resize(slice);
    this->PaddedRow.resize(row + 6 * static_cast<vtkIdType>(radiusX));
    this->DerivativeX.resize(row);
    this->DerivativeY.resize(row);
    this->DerivativeZ.resize(row);
    this->Row.Resize(grid.Size[0]);
  }

  LargeVector<double> SmoothZ, DeriveZ;                         // G_z u, G'_z u
  LargeVector<double> SmoothZY, SmoothZDeriveY, DeriveZSmoothY; // then along y
  std::vector<double> PaddedRow;                                // along x
  std::vector<double> DerivativeX, DerivativeY, DerivativeZ;    // dU/d index
  RowGradients Row;
};

/// Gaussian derivatives one output slice at a time: z passes from the input
/// (G, G'), y passes (three), x passes (three), each 1-D, so the cost per
/// voxel is linear in the kernel radii.
template <typename T>
class GaussianSlices
{
public:
  GaussianSlices(const T* values, const Grid& grid, const double sigma[3], double radiusFactor)
    : Values(values)
    , GridRef(grid)
    , Kernels{ MakeAxisKernels(sigma[0], radiusFactor, grid.Size[0]),
      MakeAxisKernels(sigma[1], radiusFactor, grid.Size[1]),
      MakeAxisKernels(sigma[2], radiusFactor, grid.Size[2]) }
  {
  }

  void Compute(int k, const MeasureWriter& writer)
  {
    GaussianScratch& scratch = this->Scratch.Local();
    scratch.Resize(this->GridRef, this->Kernels[0].Radius());
    this->AlongZ(k, scratch);
    this->AlongY(scratch);
    for (int j = 0; j < this->GridRef.Size[1]; ++j)
    {
      this->AlongX(j, k, scratch);
      writer.WriteRow(this->GridRef.Tuple(0, j, k), scratch.Row);
    }
  }

private:
  vtkIdType RowLength() const { return 3 * static_cast<vtkIdType>(this->GridRef.Size[0]); }

  double CentralDistance(int axis, int index) const
  {
    const AxisKernels& kernels = this->Kernels[axis];
    return kernels.UsesCentralDifference ? kernels.CentralDifference.Distance[index] : 0.0;
  }

  void AlongZ(int k, GaussianScratch& scratch) const
  {
    const Grid& grid = this->GridRef;
    for (int j = 0; j < grid.Size[1]; ++j)
    {
      const auto line = [&](int offset)
      { return this->Values + 3 * grid.Tuple(0, j, Clamp(k + offset, grid.Size[2])); };
      const vtkIdType rowStart = j * this->RowLength();
      SmoothLine(line, this->Kernels[2], this->RowLength(), scratch.SmoothZ.data() + rowStart);
      DeriveAcrossLines(line, this->Kernels[2], this->CentralDistance(2, k), this->RowLength(),
        scratch.DeriveZ.data() + rowStart);
    }
  }

  void AlongY(GaussianScratch& scratch) const
  {
    const int rows = this->GridRef.Size[1];
    const vtkIdType length = this->RowLength();
    for (int j = 0; j < rows; ++j)
    {
      const auto lineOf = [&](const LargeVector<double>& slice)
      {
        return [&slice, j, rows, length](int offset)
        { return slice.data() + Clamp(j + offset, rows) * length; };
      };
      const vtkIdType rowStart = j * length;
      SmoothLine(
        lineOf(scratch.SmoothZ), this->Kernels[1], length, scratch.SmoothZY.data() + rowStart);
      DeriveAcrossLines(lineOf(scratch.SmoothZ), this->Kernels[1], this->CentralDistance(1, j),
        length, scratch.SmoothZDeriveY.data() + rowStart);
      SmoothLine(lineOf(scratch.DeriveZ), this->Kernels[1], length,
        scratch.DeriveZSmoothY.data() + rowStart);
    }
  }

  void AlongX(int j, int k, GaussianScratch& scratch) const
  {
    const vtkIdType rowStart = j * this->RowLength();
    this->DeriveAlongRow(scratch.SmoothZY.data() + rowStart, scratch, scratch.DerivativeX.data());
    this->SmoothAlongRow(
      scratch.SmoothZDeriveY.data() + rowStart, scratch, scratch.DerivativeY.data());
    this->SmoothAlongRow(
      scratch.DeriveZSmoothY.data() + rowStart, scratch, scratch.DerivativeZ.data());

    const vtkIdType firstPoint = this->GridRef.Tuple(0, j, k);
    const RowView<double> out(scratch.Row);
    for (int i = 0; i < this->GridRef.Size[0]; ++i)
    {
      out.SetDisplacement(i, ReadTuple(this->Values, firstPoint + i));
      out.SetDerivative(0, i, ReadTuple(scratch.DerivativeX.data(), i));
      out.SetDerivative(1, i, ReadTuple(scratch.DerivativeY.data(), i));
      out.SetDerivative(2, i, ReadTuple(scratch.DerivativeZ.data(), i));
    }
  }

  // Along x the taps of one voxel lie in its own row: with the edge tuples
  // replicated into a margin, every tap is a plain offset.
  const double* PadRow(const double* row, GaussianScratch& scratch) const
  {
    const int radius = this->Kernels[0].Radius();
    const vtkIdType length = this->RowLength();
    double* padded = scratch.PaddedRow.data();
    for (int m = 0; m < radius; ++m)
    {
      std::copy(row, row + 3, padded + 3 * m);
      std::copy(row + length - 3, row + length, padded + 3 * (radius + m) + length);
    }
    std::copy(row, row + length, padded + 3 * radius);
    return padded + 3 * radius;
  }

  void SmoothAlongRow(const double* row, GaussianScratch& scratch, double* out) const
  {
    const double* center = this->PadRow(row, scratch);
    SmoothLine([center](int offset) { return center + 3 * offset; }, this->Kernels[0],
      this->RowLength(), out);
  }

  void DeriveAlongRow(const double* row, GaussianScratch& scratch, double* out) const
  {
    const AxisKernels& kernels = this->Kernels[0];
    if (kernels.UsesCentralDifference)
    {
      // The distance spanned changes along the row (one-sided at the ends).
      const AxisStencil& stencil = kernels.CentralDifference;
      for (int i = 0; i < this->GridRef.Size[0]; ++i)
      {
        WriteTuple(deformcast::centralDifference(ReadTuple(row, stencil.Plus[i].Lower),
                     ReadTuple(row, stencil.Minus[i].Lower), stencil.Distance[i]),
          out + 3 * i);
      }
      return;
    }
    const double* center = this->PadRow(row, scratch);
    DeriveAcrossLines(
      [center](int offset) { return center + 3 * offset; }, kernels, 0.0, this->RowLength(), out);
  }

  const T* Values;
  const Grid& GridRef;
  AxisKernels Kernels[3];
  vtkSMPThreadLocal<GaussianScratch> Scratch;
};

template <typename T>
void ComputeSliceBySlice(const T* values, const Grid& grid, const double sigma[3],
  double radiusFactor, const MeasureWriter& writer, ProgressReporter& progress)
{
  GaussianSlices<T> slices(values, grid, sigma, radiusFactor);
  vtkSMPTools::For(0, grid.Size[2], 1,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        slices.Compute(static_cast<int>(k), writer);
      }
      progress.Advance((last - first) * grid.Size[1]);
    });
}
}

void ComputeGaussianDerivatives(vtkDataArray* displacement, const Grid& grid, const double sigma[3],
  double radiusFactor, const MeasureWriter& writer, ProgressReporter& progress)
{
  RunOnRawValues(displacement,
    [&](const auto* values)
    { ComputeSliceBySlice(values, grid, sigma, radiusFactor, writer, progress); });
}
}
