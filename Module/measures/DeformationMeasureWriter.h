/**
 * @file DeformationMeasureWriter.h
 * @brief Where vtkDeformationMeasures' derivative stages hand over their
 * results: one grid row of displacements and index-space gradients at a
 * time, turned into the measures (DeformationMath.h per voxel) and written
 * into the output arrays in the output precision (private to the module).
 */
#ifndef DeformationMeasureWriter_h
#define DeformationMeasureWriter_h

#include "DeformationMath.h"
#include "DeformationVectorisation.h"

#include "vtkType.h"

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace deformcast
{
/// The output arrays of one precision as raw pointers, null where that
/// output is off.
template <typename Real>
struct MeasureArrays
{
  Real* Magnitude = nullptr;
  Real* Determinant = nullptr;
  Real* Growth = nullptr;
  Real* LogDeterminant = nullptr;
  Real* Jacobian = nullptr;
  unsigned char* FoldMask = nullptr;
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

  glm::dmat3 IndexGradientAt(int i) const
  {
    Value* const(&g)[3][3] = this->IndexGradient;
    return glm::dmat3(g[0][0][i], g[0][1][i], g[0][2][i], g[1][0][i], g[1][1][i], g[1][2][i],
      g[2][0][i], g[2][1][i], g[2][2][i]);
  }

  void SetDisplacement(int i, const glm::dvec3& displacement) const
  {
    for (int component = 0; component < 3; ++component)
    {
      this->Displacement[component][i] = displacement[component];
    }
  }

  void SetDerivative(int axis, int i, const glm::dvec3& derivative) const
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
inline double FiniteOrNaN(double value)
{
  return std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN();
}

/// Where the per-voxel loop of a row puts what every measure derives from:
/// det J - 1 into the row, and the Jacobian in the output precision. The
/// Jacobian is a compile-time choice so that the loops without it have no
/// branch and vectorise.
template <typename Real, bool WithJacobian>
struct RowTargets
{
  void Write(int i, const glm::dmat3& indexGradient) const
  {
    const glm::dmat3 gradient = deformcast::physicalGradient(indexGradient, this->PhysicalToIndex);
    this->DeterminantMinusOne[i] = FiniteOrNaN(deformcast::determinantMinusOne(gradient));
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

  /// These targets for differences not yet divided by the index distance
  /// each spans (column k of the gradient handed to Write spans
  /// @a distances[k] voxels): the division moves into PhysicalToIndex, where
  /// for a power of two it changes no result and costs nothing per voxel.
  RowTargets ForDifferencesSpanning(const glm::dvec3& distances) const
  {
    RowTargets scaled = *this;
    for (int column = 0; column < 3; ++column)
    {
      scaled.PhysicalToIndex[column] /= distances;
    }
    return scaled;
  }

  Real* Jacobian;              // J = I + grad u, row-major, when WithJacobian
  double* DeterminantMinusOne; // the row's, for the measures that follow
  glm::dmat3 PhysicalToIndex;
};

/// Voxels [begin, end) of a row whose gradients are in @a row, into @a targets.
template <typename Targets>
DEFORMCAST_VECTORISED void WriteRowTargets(
  const RowView<const double> row, int begin, int end, const Targets targets)
{
  DEFORMCAST_INDEPENDENT_ITERATIONS
  for (int i = begin; i < end; ++i)
  {
    targets.Write(i, row.IndexGradientAt(i));
  }
}

/// The measures of one row from its det J - 1 (null where only Magnitude
/// is on), each into its own array in its own loop
/// (DeformationMeasureWriter.cxx), so that an output that is off costs
/// nothing and the per-voxel loop above stays branch-free.
template <typename Real>
void WriteRowMeasures(const MeasureArrays<Real>& arrays, vtkIdType firstPoint,
  const double* const (&displacement)[3], const double* determinantMinusOne, int length,
  double growthSign);

/// The output arrays, in either precision, row by row.
class MeasureWriter
{
public:
  MeasureWriter(const glm::dmat3& physicalToIndex, bool reverseSemantics)
    : PhysicalToIndex(physicalToIndex)
    , GrowthSign(reverseSemantics ? -1.0 : 1.0)
  {
  }

  void SetArrays(const MeasureArrays<float>& arrays)
  {
    this->Single = arrays;
    this->OutputsDouble = false;
  }
  void SetArrays(const MeasureArrays<double>& arrays)
  {
    this->Double = arrays;
    this->OutputsDouble = true;
  }

  /// Calls @a write(targets) with the row's RowTargets in the output
  /// precision (it must write every voxel of the row), then the measures
  /// that are on, from det J - 1 and from @a displacement (the row's
  /// components, one plane each).
  template <typename Write>
  void WriteRow(vtkIdType firstPoint, RowGradients& row, const double* const (&displacement)[3],
    const Write& write) const
  {
    if (this->OutputsDouble)
    {
      this->WriteRowAs(this->Double, firstPoint, row, displacement, write);
    }
    else
    {
      this->WriteRowAs(this->Single, firstPoint, row, displacement, write);
    }
  }

  /// Whether an output that is on needs derivatives (all but Magnitude).
  bool NeedsDerivatives() const
  {
    return this->OutputsDouble ? NeedsDerivatives(this->Double) : NeedsDerivatives(this->Single);
  }

  /// A row of displacements alone (the components, one plane each), where
  /// no output that is on needs derivatives.
  void WriteDisplacementRow(
    vtkIdType firstPoint, const double* const (&displacement)[3], int length) const
  {
    if (this->OutputsDouble)
    {
      WriteRowMeasures(this->Double, firstPoint, displacement, nullptr, length, this->GrowthSign);
    }
    else
    {
      WriteRowMeasures(this->Single, firstPoint, displacement, nullptr, length, this->GrowthSign);
    }
  }

  /// A row whose displacements and gradients are all in @a row.
  void WriteRow(vtkIdType firstPoint, RowGradients& row) const
  {
    const double* const displacement[3] = { row.Displacement[0].data(), row.Displacement[1].data(),
      row.Displacement[2].data() };
    this->WriteRow(firstPoint, row, displacement,
      [&row](const auto& targets)
      { WriteRowTargets(RowView<const double>(row), 0, row.Length(), targets); });
  }

private:
  template <typename Real>
  static bool NeedsDerivatives(const MeasureArrays<Real>& arrays)
  {
    return arrays.Determinant || arrays.Growth || arrays.LogDeterminant || arrays.Jacobian ||
      arrays.FoldMask;
  }

  template <typename Real, typename Write>
  void WriteRowAs(const MeasureArrays<Real>& arrays, vtkIdType firstPoint, RowGradients& row,
    const double* const (&displacement)[3], const Write& write) const
  {
    Real* jacobian = arrays.Jacobian ? arrays.Jacobian + 9 * firstPoint : nullptr;
    const auto targets = [&](auto withJacobian)
    {
      return RowTargets<Real, decltype(withJacobian)::value>{ jacobian,
        row.DeterminantMinusOne.data(), this->PhysicalToIndex };
    };
    if (jacobian)
    {
      write(targets(std::true_type()));
    }
    else
    {
      write(targets(std::false_type()));
    }
    WriteRowMeasures(arrays, firstPoint, displacement, row.DeterminantMinusOne.data(), row.Length(),
      this->GrowthSign);
  }

  glm::dmat3 PhysicalToIndex;
  double GrowthSign;
  bool OutputsDouble = false;
  MeasureArrays<float> Single;
  MeasureArrays<double> Double;
};
}

#endif
