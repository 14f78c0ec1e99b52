#include "vtkDeformationBSplineBounds.h"

#include "DeformationInterval.h"
#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationSkipGrid.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace
{
constexpr int Piece = vtkDeformationSkipGrid::SubBlockSize;

void Apply(const double rows[3][4], const double in[3], double out[3])
{
  for (int r = 0; r < 3; ++r)
  {
    out[r] = rows[r][0] * in[0] + rows[r][1] * in[1] + rows[r][2] * in[2] + rows[r][3];
  }
}

void AddScaled(double low, double high, double factor, double& sumLow, double& sumHigh)
{
  sumLow += std::min(low * factor, high * factor);
  sumHigh += std::max(low * factor, high * factor);
}
}

void vtkDeformationBSplineBounds::Compute(vtkDeformationBSplineChain* chain,
  const int dimensions[3], const ChainRows& rows, const std::vector<float>& values,
  const int size[3], int order, bool clamp)
{
  this->Rows = rows;
  this->Values = values;
  std::copy(size, size + 3, this->Size);
  std::copy(dimensions, dimensions + 3, this->Dimensions);
  this->Order = order;
  this->Clamp = clamp;
  // An order-1 spline's du/dx jumps at the knots: no margin bounds it.
  this->SampledBounds = order >= 2;
  if (this->SampledBounds)
  {
    this->ComputeMargins();
    this->SampleVoxels(chain);
  }
}

bool vtkDeformationBSplineBounds::InsideSupport(const double fieldIndex[3]) const
{
  double c[3];
  Apply(this->Rows.FieldIndexToIndex, fieldIndex, c);
  const double lower = 0.5 * (this->Order - 1);
  for (int axis = 0; axis < 3 && !this->Clamp; ++axis)
  {
    if (!(c[axis] >= lower && c[axis] < this->Size[axis] - 1 - lower))
    {
      return false;
    }
  }
  return true;
}

void vtkDeformationBSplineBounds::SampleVoxels(vtkDeformationBSplineChain* chain)
{
  const size_t count = this->Margins.size();
  std::array<float, 18> empty;
  std::fill(empty.begin(), empty.begin() + 9, HUGE_VALF);
  std::fill(empty.begin() + 9, empty.end(), -HUGE_VALF);
  this->Ranges.assign(count, empty);
  this->Determinants.assign(count, { HUGE_VAL, -HUGE_VAL });
  this->Inside.assign(count, 1);
  // One slab of sub-blocks per task: no two tasks touch the same ranges.
  vtkSMPTools::For(0, this->SubBlocks[2],
    [&](int firstSlab, int endSlab)
    {
      for (int z = firstSlab * Piece; z < std::min(endSlab * Piece, this->Dimensions[2]); ++z)
        for (int y = 0; y < this->Dimensions[1]; ++y)
          for (int x = 0; x < this->Dimensions[0]; ++x)
          {
            const size_t block =
              (size_t(z / Piece) * this->SubBlocks[1] + y / Piece) * this->SubBlocks[0] + x / Piece;
            const double index[3] = { double(x), double(y), double(z) };
            double point[3], gradient[3][3];
            Apply(this->Rows.FieldIndexToPhysical, index, point);
            chain->ChainDisplacementGradient(point, gradient);
            this->Inside[block] = this->Inside[block] && this->InsideSupport(index);
            std::array<float, 18>& range = this->Ranges[block];
            for (int e = 0; e < 9; ++e)
            {
              const float value = static_cast<float>(gradient[e / 3][e % 3]);
              range[e] = std::min(range[e], value);
              range[9 + e] = std::max(range[9 + e], value);
            }
            this->IncludeDeterminant(block, gradient);
          }
    });
}

void vtkDeformationBSplineBounds::IncludeDeterminant(std::size_t block, const double gradient[3][3])
{
  // Within half a voxel of this voxel du/dx stays within its margin (and
  // the GPU's float round-off): det J - 1 over that box, far tighter than
  // over the sub-block's du/dx ranges, whose corners no position reaches.
  deformcast::Interval m[3][3];
  for (int e = 0; e < 9; ++e)
  {
    const double value = gradient[e / 3][e % 3];
    const double slack = this->Margins[block][e] + 1e-6 + 1e-5 * std::abs(value);
    m[e / 3][e % 3] = { value - slack, value + slack };
  }
  const deformcast::Interval d = deformcast::DeterminantMinusOne(m);
  std::array<double, 2>& range = this->Determinants[block];
  range[0] = std::min(range[0], d.Low);
  range[1] = std::max(range[1], d.High);
}

void vtkDeformationBSplineBounds::ComputeMargins()
{
  // Each node's |second difference| of each component along each pair of
  // grid axes, nodes beyond the grid clamped (as NiftyReg's border is).
  const int* n = this->Size;
  const size_t nodes = size_t(n[0]) * n[1] * n[2];
  std::vector<float> second(27 * nodes);
  auto at = [&](int i, int j, int k, int c)
  {
    i = std::clamp(i, 0, n[0] - 1);
    j = std::clamp(j, 0, n[1] - 1);
    k = std::clamp(k, 0, n[2] - 1);
    return double(this->Values[3 * ((size_t(k) * n[1] + j) * n[0] + i) + c]);
  };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (int q = 0; q < 27; ++q)
        {
          const int c = q / 9, a = q / 3 % 3, b = q % 3;
          const int da[3] = { a == 0, a == 1, a == 2 }, db[3] = { b == 0, b == 1, b == 2 };
          const double value = a == b
            ? at(i + da[0], j + da[1], k + da[2], c) - 2.0 * at(i, j, k, c) +
              at(i - da[0], j - da[1], k - da[2], c)
            : at(i + da[0] + db[0], j + da[1] + db[1], k + da[2] + db[2], c) -
              at(i + da[0], j + da[1], k + da[2], c) - at(i + db[0], j + db[1], k + db[2], c) +
              at(i, j, k, c);
          second[27 * ((size_t(k) * n[1] + j) * n[0] + i) + q] = float(std::abs(value));
        }
  for (int axis = 0; axis < 3; ++axis)
  {
    this->SubBlocks[axis] = (this->Dimensions[axis] + Piece - 1) / Piece;
  }
  this->Margins.assign(size_t(this->SubBlocks[0]) * this->SubBlocks[1] * this->SubBlocks[2], {});
  vtkSMPTools::For(0, vtkIdType(this->Margins.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType block = begin; block < end; ++block)
      {
        this->ComputeMargin(block, second);
      }
    });
}

void vtkDeformationBSplineBounds::ComputeMargin(long long block, const std::vector<float>& second)
{
  const int position[3] = { int(block % this->SubBlocks[0]),
    int(block / this->SubBlocks[0] % this->SubBlocks[1]),
    int(block / this->SubBlocks[0] / this->SubBlocks[1]) };
  int low[3], high[3], first[3], last[3];
  // Its voxels and a voxel beyond: the positions within half a voxel of them.
  for (int axis = 0; axis < 3; ++axis)
  {
    low[axis] = position[axis] * Piece - 1;
    high[axis] = std::min(position[axis] * Piece + Piece - 1, this->Dimensions[axis] - 1) + 1;
  }
  this->SupportNodes(low, high, first, last);
  // The largest second derivative there: within the range of the second
  // differences of its support's nodes.
  double largest[27] = {};
  for (int k = first[2]; k <= last[2]; ++k)
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i)
      {
        const float* node = &second[27 * ((size_t(k) * this->Size[1] + j) * this->Size[0] + i)];
        for (int q = 0; q < 27; ++q)
        {
          largest[q] = std::max(largest[q], double(node[q]));
        }
      }
  // d(du_i/dx_j)/df_e = sum_k P_ik sum_a,b (d2 b_k / dc_a dc_b) Q_aj W_be,
  // W = dc/df; half a voxel along each field axis reaches the nearest voxel.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
    {
      double sum = 0.0;
      for (int e = 0; e < 3; ++e)
        for (int q = 0; q < 27; ++q)
        {
          const int k = q / 9, a = q / 3 % 3, b = q % 3;
          sum += std::abs(this->Rows.Post[i][k]) * largest[q] *
            std::abs(this->Rows.IndexPerPhysical[a][j]) *
            std::abs(this->Rows.FieldIndexToIndex[b][e]);
        }
      this->Margins[block][3 * i + j] = float(0.5 * sum);
    }
}

void vtkDeformationBSplineBounds::SupportNodes(
  const int low[3], const int high[3], int first[3], int last[3]) const
{
  double cLow[3], cHigh[3];
  std::fill(cLow, cLow + 3, HUGE_VAL);
  std::fill(cHigh, cHigh + 3, -HUGE_VAL);
  for (int corner = 0; corner < 8; ++corner)
  {
    const double i[3] = { double(corner & 1 ? high[0] : low[0]),
      double(corner & 2 ? high[1] : low[1]), double(corner & 4 ? high[2] : low[2]) };
    double c[3];
    Apply(this->Rows.FieldIndexToIndex, i, c);
    for (int axis = 0; axis < 3; ++axis)
    {
      cLow[axis] = std::min(cLow[axis], c[axis]);
      cHigh[axis] = std::max(cHigh[axis], c[axis]);
    }
  }
  const double lower = 0.5 * (this->Order - 1);
  for (int axis = 0; axis < 3; ++axis)
  {
    const double from = std::floor(std::max(cLow[axis], -3.0) - lower);
    const double to =
      std::floor(std::min(cHigh[axis], this->Size[axis] + 2.0) - lower) + this->Order;
    first[axis] = static_cast<int>(std::max(0.0, std::min(from, this->Size[axis] - 1.0)));
    last[axis] = static_cast<int>(std::max(0.0, std::min(to, this->Size[axis] - 1.0)));
  }
}

void vtkDeformationBSplineBounds::BoundGradient(const int low[3], const int high[3],
  double lowest[9], double highest[9], double determinantMinusOne[2]) const
{
  bool inside = this->SampledBounds;
  double margin[9] = {};
  determinantMinusOne[0] = HUGE_VAL;
  determinantMinusOne[1] = -HUGE_VAL;
  std::fill(lowest, lowest + 9, HUGE_VAL);
  std::fill(highest, highest + 9, -HUGE_VAL);
  for (int z = low[2] / Piece; inside && z <= high[2] / Piece; ++z)
    for (int y = low[1] / Piece; inside && y <= high[1] / Piece; ++y)
      for (int x = low[0] / Piece; inside && x <= high[0] / Piece; ++x)
      {
        const size_t block = (size_t(z) * this->SubBlocks[1] + y) * this->SubBlocks[0] + x;
        inside = this->Inside[block] != 0;
        for (int e = 0; e < 9; ++e)
        {
          margin[e] = std::max(margin[e], double(this->Margins[block][e]));
          lowest[e] = std::min(lowest[e], double(this->Ranges[block][e]));
          highest[e] = std::max(highest[e], double(this->Ranges[block][9 + e]));
        }
        determinantMinusOne[0] = std::min(determinantMinusOne[0], this->Determinants[block][0]);
        determinantMinusOne[1] = std::max(determinantMinusOne[1], this->Determinants[block][1]);
      }
  if (!inside)
  {
    determinantMinusOne[0] = -HUGE_VAL;
    determinantMinusOne[1] = HUGE_VAL;
  }
  double coefficientLow[9], coefficientHigh[9];
  this->CoefficientBound(low, high, coefficientLow, coefficientHigh);
  for (int e = 0; e < 9; ++e)
  {
    // Both bound du/dx there: the tighter of the two, each side. The
    // sampled one also takes the GPU's float round-off, beyond its size.
    const double slack =
      margin[e] + 1e-6 + 1e-5 * std::max(std::abs(lowest[e]), std::abs(highest[e]));
    lowest[e] = inside ? std::max(lowest[e] - slack, coefficientLow[e]) : coefficientLow[e];
    highest[e] = inside ? std::min(highest[e] + slack, coefficientHigh[e]) : coefficientHigh[e];
  }
}

void vtkDeformationBSplineBounds::DifferenceRange(int axis, int component, const int first[3],
  const int last[3], double& lowest, double& highest) const
{
  const vtkIdType strides[3] = { 1, this->Size[0], vtkIdType(this->Size[0]) * this->Size[1] };
  for (int z = first[2]; z <= last[2] - (axis == 2); ++z)
  {
    for (int y = first[1]; y <= last[1] - (axis == 1); ++y)
    {
      for (int x = first[0]; x <= last[0] - (axis == 0); ++x)
      {
        const vtkIdType node = x + y * strides[1] + z * strides[2];
        const double difference = double(this->Values[3 * (node + strides[axis]) + component]) -
          this->Values[3 * node + component];
        lowest = std::min(lowest, difference);
        highest = std::max(highest, difference);
      }
    }
  }
}

void vtkDeformationBSplineBounds::CoefficientBound(
  const int low[3], const int high[3], double lowest[9], double highest[9]) const
{
  int first[3], last[3];
  this->SupportNodes(low, high, first, last);
  // Where some voxel's support leaves the grid, b (ZERO) or the border's
  // differences (CLAMP) are 0 there.
  bool leaves = false;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double i[3] = { double(corner & 1 ? high[0] : low[0]),
      double(corner & 2 ? high[1] : low[1]), double(corner & 4 ? high[2] : low[2]) };
    double c[3];
    Apply(this->Rows.FieldIndexToIndex, i, c);
    const double lower = 0.5 * (this->Order - 1);
    for (int axis = 0; axis < 3; ++axis)
    {
      leaves = leaves || !(c[axis] >= lower && c[axis] < this->Size[axis] - 1 - lower);
    }
  }
  // db_i/dc_a as intervals, then through dc/dx and M_post.
  double dLow[3][3], dHigh[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      dLow[i][a] = leaves || first[a] == last[a] ? 0.0 : HUGE_VAL;
      dHigh[i][a] = leaves || first[a] == last[a] ? 0.0 : -HUGE_VAL;
      if (first[a] < last[a])
      {
        this->DifferenceRange(a, i, first, last, dLow[i][a], dHigh[i][a]);
      }
    }
  }
  double eLow[3][3] = {}, eHigh[3][3] = {};
  for (int i = 0; i < 9; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      AddScaled(dLow[i / 3][a], dHigh[i / 3][a], this->Rows.IndexPerPhysical[a][i % 3],
        eLow[i / 3][i % 3], eHigh[i / 3][i % 3]);
    }
  }
  for (int e = 0; e < 9; ++e)
  {
    lowest[e] = highest[e] = this->Rows.LinearGradient[e / 3][e % 3];
    for (int k = 0; k < 3; ++k)
    {
      AddScaled(eLow[k][e % 3], eHigh[k][e % 3], this->Rows.Post[e / 3][k], lowest[e], highest[e]);
    }
  }
}
