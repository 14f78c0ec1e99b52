#include "vtkDeformationScalarVisibility.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace
{
constexpr int BlockSize = 8;
constexpr int CellSize = 4;

/// A closed range; non-finite values make it unbounded.
struct Range
{
  double Low = std::numeric_limits<double>::infinity();
  double High = -std::numeric_limits<double>::infinity();
  bool NonFinite = false;

  void Include(const Range& other)
  {
    this->Low = std::min(this->Low, other.Low);
    this->High = std::max(this->High, other.High);
    this->NonFinite = this->NonFinite || other.NonFinite;
  }
};

/// The scalar's range per cell of CellSize^3 voxels, x fastest.
struct CellRangeWorker
{
  template <typename Array>
  void operator()(
    Array* scalars, const int dimensions[3], const int cells[3], std::vector<Range>& ranges) const
  {
    const auto values = vtk::DataArrayValueRange<1>(scalars);
    // One slab of cells per task: no two tasks touch the same ranges.
    vtkSMPTools::For(0, cells[2],
      [&](int firstSlab, int endSlab)
      {
        for (int z = firstSlab * CellSize; z < std::min(endSlab * CellSize, dimensions[2]); ++z)
        {
          for (int y = 0; y < dimensions[1]; ++y)
          {
            Range* row = &ranges[(size_t(z / CellSize) * cells[1] + y / CellSize) * cells[0]];
            vtkIdType id = (vtkIdType(z) * dimensions[1] + y) * dimensions[0];
            for (int x = 0; x < dimensions[0]; ++x, ++id)
            {
              const double value = static_cast<double>(values[id]);
              Range& range = row[x / CellSize];
              if (!std::isfinite(value))
              {
                range.NonFinite = true;
                continue;
              }
              range.Low = std::min(range.Low, value);
              range.High = std::max(range.High, value);
            }
          }
        }
      });
  }
};

/// The cells of the scalar's grid that the trilinear reads of block
/// @a block's sample positions (its field voxels grown by one) reach.
void ReachedCells(
  vtkImageData* field, vtkImageData* scalar, const int block[3], int first[3], int last[3])
{
  int dimensions[3], fieldExtent[6], scalarExtent[6];
  scalar->GetDimensions(dimensions);
  field->GetExtent(fieldExtent);
  scalar->GetExtent(scalarExtent);
  double low[3], high[3];
  std::fill(low, low + 3, std::numeric_limits<double>::infinity());
  std::fill(high, high + 3, -std::numeric_limits<double>::infinity());
  for (int corner = 0; corner < 8; ++corner)
  {
    double index[3], physical[3], scalarIndex[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const bool far = (corner >> axis) & 1;
      index[axis] = fieldExtent[2 * axis] +
        (far ? (block[axis] + 1) * BlockSize + 1 : block[axis] * BlockSize - 1);
    }
    field->TransformContinuousIndexToPhysicalPoint(index, physical);
    scalar->TransformPhysicalPointToContinuousIndex(physical, scalarIndex);
    for (int axis = 0; axis < 3; ++axis)
    {
      const double position = scalarIndex[axis] - scalarExtent[2 * axis];
      low[axis] = std::min(low[axis], position);
      high[axis] = std::max(high[axis], position);
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const double top = dimensions[axis] - 1;
    first[axis] = int(std::clamp(std::floor(low[axis]), 0.0, top)) / CellSize;
    last[axis] = int(std::clamp(std::ceil(high[axis]), 0.0, top)) / CellSize;
  }
}

/// The range of @a scalars (one component, on @a scalar's points) per cell.
std::vector<Range> CellRanges(vtkImageData* scalar, vtkDataArray* scalars, int cells[3])
{
  int dimensions[3];
  scalar->GetDimensions(dimensions);
  for (int axis = 0; axis < 3; ++axis)
  {
    cells[axis] = (std::max(dimensions[axis], 1) + CellSize - 1) / CellSize;
  }
  std::vector<Range> ranges(size_t(cells[0]) * cells[1] * cells[2]);
  CellRangeWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, dimensions, cells, ranges))
  {
    worker(scalars, dimensions, cells, ranges);
  }
  return ranges;
}

/// The range of @a ranges over cells @a first to @a last.
Range Reached(
  const std::vector<Range>& ranges, const int cells[3], const int first[3], const int last[3])
{
  Range reached;
  for (int z = first[2]; z <= last[2]; ++z)
  {
    for (int y = first[1]; y <= last[1]; ++y)
    {
      for (int x = first[0]; x <= last[0]; ++x)
      {
        reached.Include(ranges[(size_t(z) * cells[1] + y) * cells[0] + x]);
      }
    }
  }
  return reached;
}

/// Calls @a visit(block, id) for every block of @a blocks, in parallel slabs.
template <typename Visit>
void ForEachBlock(const std::array<int, 3>& blocks, Visit visit)
{
  vtkSMPTools::For(0, blocks[2],
    [&](int firstBz, int endBz)
    {
      for (int bz = firstBz; bz < endBz; ++bz)
      {
        for (int by = 0; by < blocks[1]; ++by)
        {
          for (int bx = 0; bx < blocks[0]; ++bx)
          {
            const int block[3] = { bx, by, bz };
            visit(block, (size_t(bz) * blocks[1] + by) * blocks[0] + bx);
          }
        }
      }
    });
}

/// The largest value of @a function on [low, high]: VTK's segments are
/// monotone between nodes, so at an end or a node.
double LargestOpacity(vtkPiecewiseFunction* function, double low, double high)
{
  double largest = std::max(function->GetValue(low), function->GetValue(high));
  double node[4];
  for (int i = 0; i < function->GetSize(); ++i)
  {
    function->GetNodeValue(i, node);
    if (node[0] >= low && node[0] <= high)
    {
      largest = std::max(largest, node[1]);
    }
  }
  return largest;
}
}

void vtkDeformationScalarVisibility::Prepare(vtkImageData* field, const std::array<int, 3>& blocks,
  vtkImageData* scalar, vtkDataArray* scalars, bool cellScalars, vtkVolumeProperty* property,
  vtkImageData* binaryMask, bool boundable)
{
  vtkDataArray* maskValues = binaryMask ? binaryMask->GetPointData()->GetScalars() : nullptr;
  vtkMTimeType time = std::max(field->GetMTime(), property ? property->GetMTime() : 0);
  time = std::max({ time, scalar ? scalar->GetMTime() : 0, scalars ? scalars->GetMTime() : 0,
    binaryMask ? binaryMask->GetMTime() : 0, maskValues ? maskValues->GetMTime() : 0 });
  if (field == this->ComputedField && scalar == this->ComputedScalar &&
    scalars == this->ComputedScalars && property == this->ComputedProperty &&
    binaryMask == this->ComputedMask && time <= this->ComputedTime && blocks == this->Blocks &&
    boundable == this->ComputedBoundable)
  {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  this->ComputedField = field;
  this->ComputedScalar = scalar;
  this->ComputedScalars = scalars;
  this->ComputedProperty = property;
  this->ComputedMask = binaryMask;
  this->ComputedTime = time;
  this->ComputedBoundable = boundable;
  this->Blocks = blocks;
  ++this->Computations;
  const size_t count = size_t(blocks[0]) * blocks[1] * blocks[2];
  this->Visible.assign(count, 1);
  this->MaskOpen.assign(count, 1);
  if (scalar && maskValues && maskValues->GetNumberOfComponents() == 1 &&
    maskValues->GetNumberOfTuples() == scalar->GetNumberOfPoints())
  {
    this->ComputeMaskOpen(field, blocks, scalar, maskValues);
  }
  vtkPiecewiseFunction* opacity = property ? property->GetScalarOpacity(0) : nullptr;
  if (boundable && scalar && scalars && !cellScalars && scalars->GetNumberOfComponents() == 1 &&
    opacity && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D &&
    scalars->GetNumberOfTuples() == scalar->GetNumberOfPoints())
  {
    this->ComputeVisible(field, blocks, scalar, scalars, opacity);
  }
  this->ComputeSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void vtkDeformationScalarVisibility::ComputeMaskOpen(vtkImageData* field,
  const std::array<int, 3>& blocks, vtkImageData* scalar, vtkDataArray* maskValues)
{
  int cells[3];
  const std::vector<Range> ranges = CellRanges(scalar, maskValues, cells);
  ForEachBlock(blocks,
    [&](const int block[3], size_t id)
    {
      int first[3], last[3];
      ReachedCells(field, scalar, block, first, last);
      const Range reached = Reached(ranges, cells, first, last);
      // VTK skips a sample whose mask reads 0: a convex combination of zeros.
      this->MaskOpen[id] = reached.NonFinite || !(reached.Low <= reached.High) ||
          reached.Low != 0.0 || reached.High != 0.0
        ? 1
        : 0;
    });
}

void vtkDeformationScalarVisibility::ComputeVisible(vtkImageData* field,
  const std::array<int, 3>& blocks, vtkImageData* scalar, vtkDataArray* scalars,
  vtkPiecewiseFunction* opacity)
{
  int cells[3];
  const std::vector<Range> ranges = CellRanges(scalar, scalars, cells);
  Range whole;
  for (const Range& range : ranges)
  {
    whole.Include(range);
  }
  if (whole.NonFinite || !(whole.Low <= whole.High))
  {
    return;
  }
  const double* functionRange = opacity->GetRange();
  const double margin =
    2e-3 * std::max(whole.High - whole.Low, std::abs(functionRange[1] - functionRange[0]));
  ForEachBlock(blocks,
    [&](const int block[3], size_t id)
    {
      int first[3], last[3];
      ReachedCells(field, scalar, block, first, last);
      const Range reached = Reached(ranges, cells, first, last);
      this->Visible[id] = reached.NonFinite || !(reached.Low <= reached.High) ||
          LargestOpacity(opacity, reached.Low - margin, reached.High + margin) > 0.0
        ? 1
        : 0;
    });
}
