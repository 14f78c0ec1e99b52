#include "vtkDeformationScalarVisibility.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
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
  bool boundable)
{
  vtkPiecewiseFunction* opacity = property ? property->GetScalarOpacity(0) : nullptr;
  vtkMTimeType time = std::max(field->GetMTime(), property ? property->GetMTime() : 0);
  time = std::max({ time, scalar ? scalar->GetMTime() : 0, scalars ? scalars->GetMTime() : 0 });
  if (field == this->ComputedField && scalar == this->ComputedScalar &&
    scalars == this->ComputedScalars && property == this->ComputedProperty &&
    time <= this->ComputedTime && blocks == this->Blocks && boundable == this->ComputedBoundable)
  {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  this->ComputedField = field;
  this->ComputedScalar = scalar;
  this->ComputedScalars = scalars;
  this->ComputedProperty = property;
  this->ComputedTime = time;
  this->ComputedBoundable = boundable;
  this->Blocks = blocks;
  ++this->Computations;
  const size_t count = size_t(blocks[0]) * blocks[1] * blocks[2];
  this->Visible.assign(count, 1);
  if (!boundable || !scalar || !scalars || cellScalars || scalars->GetNumberOfComponents() != 1 ||
    !opacity || property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    scalars->GetNumberOfTuples() != scalar->GetNumberOfPoints())
  {
    this->ComputeSeconds = 0.0;
    return;
  }

  // Array positions count from each grid's extent, indices from its origin.
  int dimensions[3], cells[3], fieldExtent[6], scalarExtent[6];
  scalar->GetDimensions(dimensions);
  field->GetExtent(fieldExtent);
  scalar->GetExtent(scalarExtent);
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
  Range whole;
  for (const Range& range : ranges)
  {
    whole.Include(range);
  }
  if (whole.NonFinite || !(whole.Low <= whole.High))
  {
    this->ComputeSeconds = 0.0;
    return;
  }
  const double* functionRange = opacity->GetRange();
  const double margin =
    2e-3 * std::max(whole.High - whole.Low, std::abs(functionRange[1] - functionRange[0]));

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
            int first[3], last[3];
            for (int axis = 0; axis < 3; ++axis)
            {
              const double top = dimensions[axis] - 1;
              first[axis] = int(std::clamp(std::floor(low[axis]), 0.0, top)) / CellSize;
              last[axis] = int(std::clamp(std::ceil(high[axis]), 0.0, top)) / CellSize;
            }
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
            const size_t id = (size_t(bz) * blocks[1] + by) * blocks[0] + bx;
            this->Visible[id] = reached.NonFinite || !(reached.Low <= reached.High) ||
              LargestOpacity(opacity, reached.Low - margin, reached.High + margin) > 0.0;
          }
        }
      }
    });
  this->ComputeSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
