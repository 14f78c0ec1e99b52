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
/// The output arrays of one precision as raw pointers.
template <typename Real>
struct MeasureArrays
{
  Real* Magnitude = nullptr;
  Real* Determinant = nullptr;
  Real* Growth = nullptr;
  Real* Jacobian = nullptr; // null unless requested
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

  glm::dvec3 DisplacementAt(int i) const
  {
    return glm::dvec3(this->Displacement[0][i], this->Displacement[1][i], this->Displacement[2][i]);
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

/// Where one row's measures go, in the output precision: Write is
/// DeformationMath.h applied to one voxel. The Jacobian is a compile-time
/// choice so that the loops without it have no branch and vectorise.
template <typename Real, bool WithJacobian>
struct RowTargets
{
  void Write(int i, const glm::dvec3& displacement, const glm::dmat3& indexGradient) const
  {
    const glm::dmat3 gradient = deformcast::physicalGradient(indexGradient, this->PhysicalToIndex);
    const double d = FiniteOrNaN(deformcast::determinantMinusOne(gradient));
    this->Magnitude[i] = static_cast<Real>(glm::length(displacement));
    this->Determinant[i] = static_cast<Real>(1.0 + d);
    this->Growth[i] =
      static_cast<Real>(this->GrowthSign * deformcast::growthFromDeterminantMinusOne(d));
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

  Real* Magnitude;
  Real* Determinant;
  Real* Growth;
  Real* Jacobian;              // J = I + grad u, row-major, when WithJacobian
  double* DeterminantMinusOne; // the row's, for the fold mask
  glm::dmat3 PhysicalToIndex;
  double GrowthSign;
};

/// Voxels [begin, end) of a row whose gradients are in @a row.
template <typename Targets>
DEFORMCAST_VECTORISED void WriteMeasures(
  const RowView<const double> row, int begin, int end, const Targets targets)
{
  DEFORMCAST_INDEPENDENT_ITERATIONS
  for (int i = begin; i < end; ++i)
  {
    targets.Write(i, row.DisplacementAt(i), row.IndexGradientAt(i));
  }
}

void WriteFoldMask(const double* determinantMinusOne, int length, unsigned char* foldMask);

/// The output arrays, in either precision, row by row.
class MeasureWriter
{
public:
  MeasureWriter(const glm::dmat3& physicalToIndex, bool reverseSemantics, unsigned char* foldMask)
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

  glm::dmat3 PhysicalToIndex;
  double GrowthSign;
  unsigned char* FoldMask;
  MeasureArrays<float> Single;
  MeasureArrays<double> Double;
};
}

#endif
