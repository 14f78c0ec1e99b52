/**
 * @file DeformationGaussianKernels.h
 * @brief The 1-D Gaussian and Gaussian-derivative kernels of
 * vtkDeformationMeasures, truncated and folded onto the grid (private to
 * the module).
 */
#ifndef DeformationGaussianKernels_h
#define DeformationGaussianKernels_h

#include "DeformationCentralDifferences.h"

#include <vector>

namespace deformcast
{
// Kernel taps are computed up to the truncation radius before they are folded
// onto the grid; past this radius that alone would cost tens of megabytes.
constexpr double MaximumKernelRadius = 1 << 20;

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

/// For an axis of @a size voxels, truncated at radiusFactor * sigma.
AxisKernels MakeAxisKernels(double sigma, double radiusFactor, int size);
}

#endif
