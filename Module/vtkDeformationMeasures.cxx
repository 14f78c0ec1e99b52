#include "vtkDeformationMeasures.h"

#include "DeformationGrid.h"
#include "DeformationMath.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeList.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h> // madvise
#endif

vtkStandardNewMacro(vtkDeformationMeasures);

// The per-voxel loops call DeformationMath.h's templates, which GCC would not
// inline on its own; inlined, the loops vectorise.
// The same loops are also compiled for AVX2 and picked at load time where
// the CPU has it (GNU ifunc): twice the vector width, the same IEEE
// operations, so the same results (AVX2 alone brings no FMA contraction).
#if defined(__GNUC__)
#if defined(__x86_64__) && defined(__linux__) && !defined(__clang__)
#define DEFORMVIEW_VECTORISED __attribute__((flatten, target_clones("avx2", "default")))
#else
#define DEFORMVIEW_VECTORISED __attribute__((flatten))
#endif
#else
#define DEFORMVIEW_VECTORISED
#endif

// For the per-voxel loops: their outputs (up to a dozen arrays) never
// overlap each other nor their inputs, more pairs than the compiler checks at
// run time before it vectorises.
#if defined(__clang__)
#define DEFORMVIEW_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define DEFORMVIEW_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define DEFORMVIEW_INDEPENDENT_ITERATIONS
#endif

namespace
{
using Vec3d = deformview::Vec3<double>;
using Mat3d = deformview::Mat3<double>;

// Kernel taps are computed up to the truncation radius before they are folded
// onto the grid; past this radius that alone would cost tens of megabytes.
constexpr double MaximumKernelRadius = 1 << 20;

// Raw pointer access for every numeric value type; other layouts are copied
// into a double array first (see RunOnRawValues).
using RawDisplacementArrays = vtkTypeList::Unique<vtkTypeList::Create<vtkAOSDataArrayTemplate<char>,
  vtkAOSDataArrayTemplate<signed char>, vtkAOSDataArrayTemplate<unsigned char>,
  vtkAOSDataArrayTemplate<short>, vtkAOSDataArrayTemplate<unsigned short>,
  vtkAOSDataArrayTemplate<int>, vtkAOSDataArrayTemplate<unsigned int>,
  vtkAOSDataArrayTemplate<long>, vtkAOSDataArrayTemplate<unsigned long>,
  vtkAOSDataArrayTemplate<long long>, vtkAOSDataArrayTemplate<unsigned long long>,
  vtkAOSDataArrayTemplate<float>, vtkAOSDataArrayTemplate<double>>>::Result;

const char* AxisName(int axis)
{
  static const char* const names[3] = { "x", "y", "z" };
  return names[axis];
}

int Clamp(int index, int size)
{
  return std::min(std::max(index, 0), size - 1);
}

/// Point (i, j, k) of the grid is tuple i + j * RowStride + k * SliceStride.
struct Grid
{
  int Size[3];
  vtkIdType RowStride;
  vtkIdType SliceStride;

  vtkIdType Tuple(int i, int j, int k) const
  {
    return i + j * this->RowStride + k * this->SliceStride;
  }
};

Grid MakeGrid(vtkImageData* image)
{
  Grid grid;
  image->GetDimensions(grid.Size);
  grid.RowStride = grid.Size[0];
  grid.SliceStride = static_cast<vtkIdType>(grid.Size[0]) * grid.Size[1];
  return grid;
}

std::string ListPointArrays(vtkPointData* pointData)
{
  std::ostringstream list;
  for (int index = 0; index < pointData->GetNumberOfArrays(); ++index)
  {
    vtkAbstractArray* array = pointData->GetAbstractArray(index);
    const char* name = array->GetName();
    list << (index ? ", " : "") << "'" << (name ? name : "") << "' ("
         << array->GetNumberOfComponents() << " components)";
  }
  return pointData->GetNumberOfArrays() ? list.str() : std::string("none");
}

/// Progress events only from the thread that called Update: observers such
/// as GUIs expect them there. The other threads only count.
class ProgressReporter
{
public:
  ProgressReporter(vtkAlgorithm* algorithm, vtkIdType total)
    : Algorithm(algorithm)
    , StartingThread(std::this_thread::get_id())
    , Total(std::max<vtkIdType>(total, 1))
  {
  }

  void Advance(vtkIdType amount)
  {
    const vtkIdType done = (this->Done += amount);
    if (std::this_thread::get_id() == this->StartingThread)
    {
      this->Algorithm->UpdateProgress(static_cast<double>(done) / static_cast<double>(this->Total));
    }
  }

private:
  vtkAlgorithm* Algorithm;
  std::thread::id StartingThread;
  vtkIdType Total;
  std::atomic<vtkIdType> Done{ 0 };
};

/// One grid row between the derivative stage and the measures, as a
/// structure of arrays so that the measures loop vectorises.
class RowGradients
{
public:
  void Resize(int length)
  {
    this->DeterminantMinusOne.resize(length);
    for (int component = 0; component < 3; ++component)
    {
      this->Displacement[component].resize(length);
      for (int axis = 0; axis < 3; ++axis)
      {
        this->IndexGradient[axis][component].resize(length);
      }
    }
  }

  int Length() const { return static_cast<int>(this->Displacement[0].size()); }

  std::vector<double> Displacement[3];     // [component]
  std::vector<double> IndexGradient[3][3]; // [axis][component]: dU_component / d index_axis
  std::vector<double> DeterminantMinusOne; // written by the measures, read by the fold mask
};

template <typename Real>
struct MeasureArrays
{
  Real* Magnitude = nullptr;
  Real* Determinant = nullptr;
  Real* Growth = nullptr;
  Real* Jacobian = nullptr; // null unless requested
};

/// Raw pointers into one RowGradients, taken once per row so that the loops
/// over it see plain arrays (const double to read, double to write).
template <typename Value>
struct RowView
{
  template <typename Row>
  explicit RowView(Row& row)
  {
    for (int component = 0; component < 3; ++component)
    {
      this->Displacement[component] = row.Displacement[component].data();
      for (int axis = 0; axis < 3; ++axis)
      {
        this->IndexGradient[axis][component] = row.IndexGradient[axis][component].data();
      }
    }
  }

  Vec3d DisplacementAt(int i) const
  {
    return Vec3d(this->Displacement[0][i], this->Displacement[1][i], this->Displacement[2][i]);
  }

  Mat3d IndexGradientAt(int i) const
  {
    Value* const(&g)[3][3] = this->IndexGradient;
    return Mat3d(g[0][0][i], g[0][1][i], g[0][2][i], g[1][0][i], g[1][1][i], g[1][2][i], g[2][0][i],
      g[2][1][i], g[2][2][i]);
  }

  void SetDisplacement(int i, const Vec3d& displacement) const
  {
    for (int component = 0; component < 3; ++component)
    {
      this->Displacement[component][i] = displacement[component];
    }
  }

  void SetDerivative(int axis, int i, const Vec3d& derivative) const
  {
    for (int component = 0; component < 3; ++component)
    {
      this->IndexGradient[axis][component][i] = derivative[component];
    }
  }

  Value* Displacement[3];
  Value* IndexGradient[3][3];
};

// An infinite gradient entry makes the expansion infinite or NaN; the class
// promises NaN (no determinant) for every non-finite input.
double FiniteOrNaN(double value)
{
  return std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN();
}

/// Where one row's measures go, in the output precision: Write is
/// DeformationMath.h applied to one voxel. The Jacobian is a compile-time
/// choice so that the loops without it have no branch and vectorise.
template <typename Real, bool WithJacobian>
struct RowTargets
{
  void Write(int i, const Vec3d& displacement, const Mat3d& indexGradient) const
  {
    const Mat3d gradient = deformview::physicalGradient(indexGradient, this->PhysicalToIndex);
    const double d = FiniteOrNaN(deformview::determinantMinusOne(gradient));
    this->Magnitude[i] = static_cast<Real>(glm::length(displacement));
    this->Determinant[i] = static_cast<Real>(1.0 + d);
    this->Growth[i] =
      static_cast<Real>(this->GrowthSign * deformview::growthFromDeterminantMinusOne(d));
    this->DeterminantMinusOne[i] = d;
    if constexpr (WithJacobian)
    {
      for (int row = 0; row < 3; ++row)
      {
        for (int column = 0; column < 3; ++column)
        {
          this->Jacobian[9 * i + 3 * row + column] =
            static_cast<Real>((row == column ? 1.0 : 0.0) + gradient[column][row]);
        }
      }
    }
  }

  Real* Magnitude;
  Real* Determinant;
  Real* Growth;
  Real* Jacobian;              // J = I + grad u, row-major, when WithJacobian
  double* DeterminantMinusOne; // the row's, for the fold mask
  Mat3d PhysicalToIndex;
  double GrowthSign;
};

/// Voxels [begin, end) of a row whose gradients are in @a row.
template <typename Targets>
DEFORMVIEW_VECTORISED void WriteMeasures(
  const RowView<const double> row, int begin, int end, const Targets targets)
{
  DEFORMVIEW_INDEPENDENT_ITERATIONS
  for (int i = begin; i < end; ++i)
  {
    targets.Write(i, row.DisplacementAt(i), row.IndexGradientAt(i));
  }
}

// Apart from the measures: SSE2 cannot narrow a 64-bit comparison mask to a
// byte inside a vectorised loop (AVX2 can).
DEFORMVIEW_VECTORISED void WriteFoldMask(
  const double* determinantMinusOne, int length, unsigned char* foldMask)
{
  for (int i = 0; i < length; ++i)
  {
    foldMask[i] = deformview::isFolded(determinantMinusOne[i]) ? 1 : 0;
  }
}

/// The output arrays, in either precision, row by row.
class MeasureWriter
{
public:
  MeasureWriter(const Mat3d& physicalToIndex, bool reverseSemantics, unsigned char* foldMask)
    : PhysicalToIndex(physicalToIndex)
    , GrowthSign(reverseSemantics ? -1.0 : 1.0)
    , FoldMask(foldMask)
  {
  }

  void SetArrays(const MeasureArrays<float>& arrays) { this->Single = arrays; }
  void SetArrays(const MeasureArrays<double>& arrays) { this->Double = arrays; }

  /// Calls @a write(targets) with the row's RowTargets in the output
  /// precision (it must write every voxel of the row), then the fold mask.
  template <typename Write>
  void WriteRow(vtkIdType firstPoint, RowGradients& row, const Write& write) const
  {
    if (this->Double.Magnitude)
    {
      this->WriteRowAs(this->Double, firstPoint, row, write);
    }
    else
    {
      this->WriteRowAs(this->Single, firstPoint, row, write);
    }
    WriteFoldMask(row.DeterminantMinusOne.data(), row.Length(), this->FoldMask + firstPoint);
  }

  /// A row whose gradients are all in @a row.
  void WriteRow(vtkIdType firstPoint, RowGradients& row) const
  {
    this->WriteRow(firstPoint, row,
      [&row](const auto& targets)
      { WriteMeasures(RowView<const double>(row), 0, row.Length(), targets); });
  }

private:
  template <typename Real, typename Write>
  void WriteRowAs(const MeasureArrays<Real>& arrays, vtkIdType firstPoint, RowGradients& row,
    const Write& write) const
  {
    Real* jacobian = arrays.Jacobian ? arrays.Jacobian + 9 * firstPoint : nullptr;
    const auto targets = [&](auto withJacobian)
    {
      return RowTargets<Real, decltype(withJacobian)::value>{ arrays.Magnitude + firstPoint,
        arrays.Determinant + firstPoint, arrays.Growth + firstPoint, jacobian,
        row.DeterminantMinusOne.data(), this->PhysicalToIndex, this->GrowthSign };
    };
    if (jacobian)
    {
      write(targets(std::true_type()));
    }
    else
    {
      write(targets(std::false_type()));
    }
  }

  Mat3d PhysicalToIndex;
  double GrowthSign;
  unsigned char* FoldMask;
  MeasureArrays<float> Single;
  MeasureArrays<double> Double;
};

// Outputs and buffers that are written whole once pay for their first-touch
// page faults, and with 4 KiB pages they cost more than the measures themselves
// (0.25 s for the 92 MB output of a 181 x 217 x 181 grid in a virtual
// machine, against 6 ms with 2 MiB pages). Large arrays are therefore placed
// on 2 MiB boundaries and advised as transparent huge pages where Linux has
// them. The memory is released with free(), as VTK_DATA_ARRAY_FREE expects.
void* AllocateLarge(size_t bytes)
{
#if defined(__linux__)
  constexpr size_t hugePage = size_t(2) << 20;
  if (bytes >= hugePage)
  {
    const size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
    if (void* memory = std::aligned_alloc(hugePage, rounded))
    {
      madvise(memory, rounded, MADV_HUGEPAGE);
      return memory;
    }
  }
#endif
  return std::malloc(std::max<size_t>(bytes, 1));
}

/// Scratch buffers of slice size get AllocateLarge's huge pages too.
template <typename T>
struct LargeAllocator
{
  using value_type = T;

  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t count)
  {
    if (void* memory = AllocateLarge(count * sizeof(T)))
    {
      return static_cast<T*>(memory);
    }
    throw std::bad_alloc();
  }

  void deallocate(T* memory, std::size_t) noexcept { std::free(memory); }

  friend bool operator==(const LargeAllocator&, const LargeAllocator&) { return true; }
  friend bool operator!=(const LargeAllocator&, const LargeAllocator&) { return false; }
};

template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

template <typename T>
Vec3d ReadVector(const T* components)
{
  return Vec3d(static_cast<double>(components[0]), static_cast<double>(components[1]),
    static_cast<double>(components[2]));
}

template <typename T>
Vec3d ReadTuple(const T* values, vtkIdType tuple)
{
  return ReadVector(values + 3 * tuple);
}

void WriteTuple(const Vec3d& vector, double* tuple)
{
  tuple[0] = vector.x;
  tuple[1] = vector.y;
  tuple[2] = vector.z;
}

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

AxisStencil::Sample SampleAt(double position)
{
  const double lower = std::floor(position);
  return { static_cast<int>(lower), position - lower };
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
  Vec3d Derivative(int axis, int index, vtkIdType lineStart, vtkIdType stride) const
  {
    const AxisStencil& stencil = this->Stencils[axis];
    return deformview::centralDifference(this->Sample(lineStart, stride, stencil.Plus[index]),
      this->Sample(lineStart, stride, stencil.Minus[index]), stencil.Distance[index]);
  }

  Vec3d Sample(vtkIdType lineStart, vtkIdType stride, const AxisStencil::Sample& sample) const
  {
    const Vec3d lower = ReadTuple(this->Values, lineStart + sample.Lower * stride);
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

template <typename T, bool Interpolate>
void ComputeCentralDifferences(const T* values, const Grid& grid, double h,
  const MeasureWriter& writer, ProgressReporter& progress)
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

  static Vec3d At(const T* const (&planes)[3], int i)
  {
    return Vec3d(static_cast<double>(planes[0][i]), static_cast<double>(planes[1][i]),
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
    const Mat3d indexGradient(deformview::centralDifference(
                                Rows::At(rows.Center, i + 1), Rows::At(rows.Center, i - 1), 2.0),
      deformview::centralDifference(Rows::At(rows.Plus[0], i), Rows::At(rows.Minus[0], i), 2.0),
      deformview::centralDifference(Rows::At(rows.Plus[1], i), Rows::At(rows.Minus[1], i), 2.0));
    targets.Write(i, Rows::At(rows.Center, i), indexGradient);
  }
}

/// Central differences at h = 1, the default and the case that has to keep
/// up with memory bandwidth: slices in parallel, the interior of each slice
/// from the ring, its faces voxel by voxel.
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

/// The Gaussian and its derivative along one axis as half kernels: tap m
/// weighs the samples at +m and -m, Smooth[m] both, Derivative[m] the one at
/// +m and -Derivative[m] the one at -m (correlation form). Sigma 0 keeps the
/// smoothing the identity and takes the derivative by central differences.
struct AxisKernels
{
  int Radius() const { return static_cast<int>(this->Smooth.size()) - 1; }

  std::vector<double> Smooth;
  std::vector<double> Derivative;
  bool UsesCentralDifference = false;
  AxisStencil CentralDifference; // h = 1, used when UsesCentralDifference
};

// Taps at or beyond size - 1 read the edge voxel from every index (edge
// replication), so they fold exactly onto tap size - 1: the kernels never
// need to be longer than the grid, whatever sigma is.
void FoldOntoGrid(AxisKernels& kernels, int size)
{
  const int radius = std::min(kernels.Radius(), size - 1);
  if (radius == 0)
  {
    // One voxel: +m and -m are the same sample, so the derivative cancels.
    kernels.Smooth.assign(1, 1.0);
    kernels.Derivative.assign(1, 0.0);
    return;
  }
  for (int m = radius + 1; m <= kernels.Radius(); ++m)
  {
    kernels.Smooth[radius] += kernels.Smooth[m];
    kernels.Derivative[radius] += kernels.Derivative[m];
  }
  kernels.Smooth.resize(radius + 1);
  kernels.Derivative.resize(radius + 1);
}

AxisKernels MakeAxisKernels(double sigma, double radiusFactor, int size)
{
  AxisKernels kernels;
  if (sigma == 0.0)
  {
    kernels.Smooth.assign(1, 1.0);
    kernels.UsesCentralDifference = true;
    kernels.CentralDifference = MakeAxisStencil(size, 1.0);
    return kernels;
  }
  const int radius = static_cast<int>(std::ceil(radiusFactor * sigma));
  const double scale = 0.5 / (sigma * sigma);
  kernels.Smooth.assign(radius + 1, 0.0);
  kernels.Derivative.assign(radius + 1, 0.0);
  double sum = 0.0;
  double firstMoment = 0.0;
  for (int m = 0; m <= radius; ++m)
  {
    kernels.Smooth[m] = std::exp(-m * static_cast<double>(m) * scale);
    // Scaled by exp(1 / (2 sigma^2)) so the m = 1 tap is exactly 1: a tiny
    // sigma then normalises to central differences instead of 0 / 0.
    kernels.Derivative[m] = m < 2 ? m : m * std::exp(-(m * static_cast<double>(m) - 1.0) * scale);
    sum += (m == 0 ? 1.0 : 2.0) * kernels.Smooth[m];
    firstMoment += 2.0 * m * kernels.Derivative[m];
  }
  for (int m = 0; m <= radius; ++m)
  {
    kernels.Smooth[m] /= sum;
    kernels.Derivative[m] /= firstMoment;
  }
  FoldOntoGrid(kernels, size);
  return kernels;
}

/// out = sum over m of Smooth[m] (line(+m) + line(-m)); @a line(offset)
/// returns the line (a span of @a length values) at that tap offset.
template <typename TapLine>
DEFORMVIEW_VECTORISED void SmoothLine(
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
DEFORMVIEW_VECTORISED void DeriveAcrossLines(
  const TapLine& line, const AxisKernels& kernels, double distance, vtkIdType length, double* out)
{
  if (kernels.UsesCentralDifference)
  {
    const auto* plus = line(1);
    const auto* minus = line(-1);
    for (vtkIdType tuple = 0; tuple < length / 3; ++tuple)
    {
      WriteTuple(
        deformview::centralDifference(ReadTuple(plus, tuple), ReadTuple(minus, tuple), distance),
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
        WriteTuple(deformview::centralDifference(ReadTuple(row, stencil.Plus[i].Lower),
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
void ComputeGaussianDerivatives(const T* values, const Grid& grid, const double sigma[3],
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

struct DerivativeSettings
{
  int Method;
  double Scale;
  double Sigma[3];
  double KernelRadiusFactor;
};

/// vtkArrayDispatch worker: runs the chosen derivative method on the raw
/// displacement values.
struct MeasuresWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array) const
  {
    this->Run(array->GetPointer(0));
  }

  template <typename T>
  void Run(const T* values) const
  {
    const double h = this->Settings.Scale;
    if (this->Settings.Method == vtkDeformationMeasures::GAUSSIAN)
    {
      ComputeGaussianDerivatives(values, this->GridRef, this->Settings.Sigma,
        this->Settings.KernelRadiusFactor, this->Writer, this->Progress);
    }
    else if (h == 1.0)
    {
      ComputeUnitScale(values, this->GridRef, this->Writer, this->Progress);
    }
    else if (h == std::floor(h))
    {
      ComputeCentralDifferences<T, false>(values, this->GridRef, h, this->Writer, this->Progress);
    }
    else
    {
      ComputeCentralDifferences<T, true>(values, this->GridRef, h, this->Writer, this->Progress);
    }
  }

  const Grid& GridRef;
  const DerivativeSettings& Settings;
  const MeasureWriter& Writer;
  ProgressReporter& Progress;
};

void RunOnRawValues(vtkDataArray* displacement, const MeasuresWorker& worker)
{
  if (!vtkArrayDispatch::DispatchByArray<RawDisplacementArrays>::Execute(displacement, worker))
  {
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(displacement);
    worker(copy.Get());
  }
}

/// Null when the memory cannot be had.
vtkSmartPointer<vtkDataArray> NewOutputArray(
  int dataType, const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(dataType));
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = components * tuples;
  void* memory = AllocateLarge(static_cast<size_t>(values) * array->GetDataTypeSize());
  if (!memory)
  {
    return nullptr;
  }
  array->SetVoidArray(memory, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return array;
}

/// This execution's output arrays.
struct MeasureOutputs
{
  /// False when memory ran out.
  bool Allocate(int precision, bool jacobian, vtkIdType points)
  {
    const int real = precision == vtkAlgorithm::DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT;
    this->Magnitude = NewOutputArray(real, vtkDeformationMeasures::MagnitudeArrayName(), 1, points);
    this->Determinant =
      NewOutputArray(real, vtkDeformationMeasures::DeterminantArrayName(), 1, points);
    this->Growth = NewOutputArray(real, vtkDeformationMeasures::GrowthArrayName(), 1, points);
    this->FoldMask =
      NewOutputArray(VTK_UNSIGNED_CHAR, vtkDeformationMeasures::FoldMaskArrayName(), 1, points);
    if (jacobian)
    {
      this->Jacobian = NewOutputArray(real, vtkDeformationMeasures::JacobianArrayName(), 9, points);
    }
    return this->Magnitude && this->Determinant && this->Growth && this->FoldMask &&
      (this->Jacobian || !jacobian);
  }

  template <typename Real>
  MeasureArrays<Real> Pointers() const
  {
    const auto pointer = [](vtkDataArray* array)
    { return array ? static_cast<Real*>(array->GetVoidPointer(0)) : nullptr; };
    return { pointer(this->Magnitude), pointer(this->Determinant), pointer(this->Growth),
      pointer(this->Jacobian) };
  }

  void AddTo(vtkPointData* pointData) const
  {
    for (vtkDataArray* array :
      { this->Magnitude, this->Determinant, this->Growth, this->FoldMask, this->Jacobian })
    {
      if (array)
      {
        pointData->AddArray(array);
      }
    }
  }

  vtkSmartPointer<vtkDataArray> Magnitude;
  vtkSmartPointer<vtkDataArray> Determinant;
  vtkSmartPointer<vtkDataArray> Growth;
  vtkSmartPointer<vtkDataArray> FoldMask;
  vtkSmartPointer<vtkDataArray> Jacobian; // null unless requested
};

/// Writes the measures into @a outputs; false when scratch memory ran out.
bool ComputeMeasures(vtkDeformationMeasures* filter, vtkImageData* input,
  vtkDataArray* displacement, const MeasureOutputs& outputs)
{
  MeasureWriter writer(glm::inverse(deformview::IndexToPhysical(input)), filter->GetReverseSemantics(),
    static_cast<unsigned char*>(outputs.FoldMask->GetVoidPointer(0)));
  if (filter->GetOutputPrecision() == vtkAlgorithm::DOUBLE_PRECISION)
  {
    writer.SetArrays(outputs.Pointers<double>());
  }
  else
  {
    writer.SetArrays(outputs.Pointers<float>());
  }

  const Grid grid = MakeGrid(input);
  const double* sigma = filter->GetSigma();
  const DerivativeSettings settings{ filter->GetDerivativeMethod(), filter->GetScale(),
    { sigma[0], sigma[1], sigma[2] }, filter->GetKernelRadiusFactor() };
  ProgressReporter progress(filter, static_cast<vtkIdType>(grid.Size[1]) * grid.Size[2]);
  filter->UpdateProgress(0.0);
  try
  {
    RunOnRawValues(displacement, MeasuresWorker{ grid, settings, writer, progress });
  }
  catch (const std::bad_alloc&)
  {
    // Scratch buffers. The TBB and sequential backends of vtkSMPTools hand
    // a worker's exception to this thread; STDThread's pool cannot.
    return false;
  }
  return true;
}

}

//------------------------------------------------------------------------------
vtkDeformationMeasures::vtkDeformationMeasures()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkDeformationMeasures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DerivativeMethod: "
     << (this->DerivativeMethod == GAUSSIAN ? "Gaussian" : "CentralDifferences") << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Sigma: " << this->Sigma[0] << " " << this->Sigma[1] << " " << this->Sigma[2]
     << "\n";
  os << indent << "KernelRadiusFactor: " << this->KernelRadiusFactor << "\n";
  os << indent << "ReverseSemantics: " << (this->ReverseSemantics ? "On" : "Off") << "\n";
  os << indent << "ComputeJacobian: " << (this->ComputeJacobian ? "On" : "Off") << "\n";
  os << indent
     << "OutputPrecision: " << (this->OutputPrecision == DOUBLE_PRECISION ? "Double" : "Single")
     << "\n";
}

//------------------------------------------------------------------------------
int vtkDeformationMeasures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inputInfo = inputVector[0]->GetInformationObject(0);
  inputInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inputInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkDeformationMeasures::DescribeParameterProblem() const
{
  if (this->DerivativeMethod != GAUSSIAN)
  {
    return std::string();
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const double sigma = this->Sigma[axis];
    if (!(sigma >= 0.0 && this->KernelRadiusFactor * sigma <= MaximumKernelRadius))
    {
      std::ostringstream problem;
      problem << "Sigma along " << AxisName(axis) << " is " << sigma
              << "; it must be at least 0 and KernelRadiusFactor * Sigma at most "
              << static_cast<long long>(MaximumKernelRadius) << " voxels";
      return problem.str();
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkDataArray* vtkDeformationMeasures::SelectDisplacement(
  vtkInformationVector** inputVector, vtkImageData* input, std::string& problem)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
  const bool named = this->GetInputArrayInformation(0)->Has(vtkDataObject::FIELD_NAME());
  if (!array && !named)
  {
    array = deformview::FindDisplacement(input->GetPointData());
  }

  std::ostringstream message;
  const auto describe = [&message](vtkDataArray* displacement) -> std::ostringstream&
  {
    const char* name = displacement->GetName();
    message << "the displacement array '" << (name ? name : "") << "'";
    return message;
  };
  if (!array)
  {
    message << "no displacement: ";
    if (named)
    {
      message << "no point array named '"
              << this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME()) << "'";
    }
    else
    {
      message << "the input has no 3-component point array (point arrays: "
              << ListPointArrays(input->GetPointData()) << ")";
    }
  }
  else if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    describe(array) << " is not a point array";
  }
  else if (array->GetNumberOfComponents() != 3)
  {
    describe(array) << " has " << array->GetNumberOfComponents() << " components; it needs 3";
  }
  else if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    describe(array) << " has " << array->GetNumberOfTuples() << " tuples for "
                    << input->GetNumberOfPoints() << " points";
  }
  problem = message.str();
  return problem.empty() ? array : nullptr;
}

//------------------------------------------------------------------------------
int vtkDeformationMeasures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro(<< "the input must be a vtkImageData");
    return 0;
  }
  std::string problem = this->DescribeParameterProblem();
  if (problem.empty())
  {
    problem = deformview::DescribeGridProblem(input);
  }
  vtkDataArray* displacement =
    problem.empty() ? this->SelectDisplacement(inputVector, input, problem) : nullptr;
  if (!displacement)
  {
    vtkErrorMacro(<< problem);
    return 0;
  }

  const vtkIdType points = input->GetNumberOfPoints();
  MeasureOutputs outputs;
  if (!outputs.Allocate(this->OutputPrecision, this->ComputeJacobian, points) ||
    !ComputeMeasures(this, input, displacement, outputs))
  {
    vtkErrorMacro(<< "cannot allocate the memory for the measures of " << points << " points");
    return 0;
  }

  output->ShallowCopy(input);
  outputs.AddTo(output->GetPointData());
  return 1;
}
