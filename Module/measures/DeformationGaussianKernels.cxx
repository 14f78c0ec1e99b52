#include "DeformationGaussianKernels.h"

#include <algorithm>
#include <cmath>

namespace deformcast
{
namespace
{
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
}
