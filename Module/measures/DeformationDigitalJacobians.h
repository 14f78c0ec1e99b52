/**
 * @file DeformationDigitalJacobians.h
 * @brief The ten finite-difference Jacobian determinants by which a
 * transformation is a digital diffeomorphism (Liu, Chen, Wei, Carass &
 * Prince, "On Finite Difference Jacobian Computation in Deformable Image
 * Registration", IJCV 2024), voxel by voxel (private to the module).
 *
 * They are taken in index units, of phi(p) = p + A u(p) with A the linear
 * part of the physical-to-index map, so that a field in physical units on a
 * rotated, anisotropic grid gives what its voxel-unit twin gives. Outside the
 * grid phi takes the nearest edge voxel's displacement (Liu et al. pad the
 * displacement by replicating its edge). With f_a = phi(p + e_a) - phi(p)
 * and b_a = phi(p) - phi(p - e_a), the stencils at voxel p are, as columns:
 *   the eight one-sided Jacobians [d_i d_j d_k], each d_a f_a or b_a, in the
 *   order + + +, + + -, + - +, + - -, - + +, - + -, - - +, - - -;
 *   J1* = [phi(p - e_i - e_j), phi(p - e_i - e_k), phi(p - e_j - e_k)] - phi(p)
 *   J2* = [phi(p + e_i + e_j), phi(p + e_j + e_k), phi(p + e_i + e_k)] - phi(p)
 * (all ten are 1, or 2 for J1* and J2*, for the identity). A voxel is
 * folded digitally where any of the ten is <= 0 or not finite; its
 * non-diffeomorphic volume (NDV, in voxels) is the sum over the ten of
 * -min(det, 0) / 12, over those that are finite.
 */
#ifndef DeformationDigitalJacobians_h
#define DeformationDigitalJacobians_h

#include "DeformationFieldValues.h"
#include "DeformationGrid.h"

#include <algorithm>
#include <array>

class vtkDataArray;
class vtkImageData;

namespace deformcast
{
constexpr int DigitalStencilCount = 10;

/// "+++", "++-", ..., "---", "J1*", "J2*": the order of DigitalDeterminants.
extern const char* const DigitalStencilNames[DigitalStencilCount];

using DigitalDeterminants = std::array<double, DigitalStencilCount>;

/// The ten determinants at any voxel of a field whose raw values are @a values.
template <typename T>
class DigitalStencils
{
public:
  DigitalStencils(const T* values, const Grid& grid, const glm::dmat3& physicalToIndex)
    : Values(values)
    , FieldGrid(grid)
    , PhysicalToIndex(physicalToIndex)
  {
  }

  DigitalDeterminants At(int i, int j, int k) const
  {
    const glm::dvec3 centre = this->Phi(i, j, k);
    const glm::dvec3 forward[3] = { this->Phi(i + 1, j, k) - centre,
      this->Phi(i, j + 1, k) - centre, this->Phi(i, j, k + 1) - centre };
    const glm::dvec3 backward[3] = { centre - this->Phi(i - 1, j, k),
      centre - this->Phi(i, j - 1, k), centre - this->Phi(i, j, k - 1) };
    DigitalDeterminants determinants;
    // Bit 2 of s takes b_i, bit 1 b_j, bit 0 b_k: + + + first, - - - last.
    for (int s = 0; s < 8; ++s)
    {
      determinants[s] = glm::determinant(glm::dmat3(s & 4 ? backward[0] : forward[0],
        s & 2 ? backward[1] : forward[1], s & 1 ? backward[2] : forward[2]));
    }
    determinants[8] = glm::determinant(glm::dmat3(this->Phi(i - 1, j - 1, k) - centre,
      this->Phi(i - 1, j, k - 1) - centre, this->Phi(i, j - 1, k - 1) - centre));
    determinants[9] = glm::determinant(glm::dmat3(this->Phi(i + 1, j + 1, k) - centre,
      this->Phi(i, j + 1, k + 1) - centre, this->Phi(i + 1, j, k + 1) - centre));
    return determinants;
  }

private:
  /// phi at index (i, j, k), the displacement taken at the nearest voxel.
  glm::dvec3 Phi(int i, int j, int k) const
  {
    const Grid& grid = this->FieldGrid;
    const vtkIdType tuple = grid.Tuple(std::clamp(i, 0, grid.Size[0] - 1),
      std::clamp(j, 0, grid.Size[1] - 1), std::clamp(k, 0, grid.Size[2] - 1));
    return glm::dvec3(i, j, k) + this->PhysicalToIndex * ReadTuple(this->Values, tuple);
  }

  const T* Values;
  Grid FieldGrid;
  glm::dmat3 PhysicalToIndex;
};

/// What the ten determinants say of a voxel.
struct DigitalVoxel
{
  bool Folded;
  double NonDiffeomorphicVolume;
};

DigitalVoxel ClassifyDigital(const DigitalDeterminants& determinants);

/// The ten determinants at voxel (i, j, k) of @a field's @a displacement.
DigitalDeterminants ComputeDigitalDeterminants(
  vtkImageData* field, vtkDataArray* displacement, int i, int j, int k);

/**
 * The digital fold flag (1 or 0) and the NDV of every voxel, threaded, into
 * @a folded and @a volume (either may be null; each holds one value per
 * point of @a field). Real is float or double.
 */
template <typename Real>
void ComputeDigitalFolds(
  vtkImageData* field, vtkDataArray* displacement, unsigned char* folded, Real* volume);
}

#endif
