/**
 * @file DeformationBSpline.h
 * @brief B-spline transforms as ITK and elastix evaluate them, as plain
 * functions: the weights of one axis, the support of a point and the
 * displacement and its derivatives from a coefficient grid.
 *
 * A B-spline transform of order n (1 to 3) holds one coefficient vector per
 * node of a grid; at continuous grid index c its displacement is
 * u(c) = sum over the (n + 1)^3 nodes k of the support of
 * w(c_x - k_x) w(c_y - k_y) w(c_z - k_z) coefficient(k), with w the centred
 * B-spline kernel of order n. The support starts at
 * floor(c - (n - 1) / 2) along each axis (ITK's
 * BSplineInterpolationWeightFunction::ComputeStartIndex), so node k of the
 * support has weight w(x - k) with x = c - start in [(n - 1) / 2, (n + 1) / 2).
 * The derivative along an axis takes the kernel's derivative there.
 *
 * Written with GLM and free of allocation, so that the GPU's evaluation can
 * mirror it function by function.
 */
#ifndef DeformationBSpline_h
#define DeformationBSpline_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace deformcast
{
/// The spline orders ITK and elastix write.
constexpr int MaximumSplineOrder = 3;

/// The weights of one axis: value and derivative for the n + 1 nodes of the
/// support, and the node each reads (Start + k, or clamped to the grid).
struct AxisWeights
{
  int Start = 0;
  double Value[MaximumSplineOrder + 1] = {};
  double Derivative[MaximumSplineOrder + 1] = {};
  int Node[MaximumSplineOrder + 1] = {};
};

/**
 * The support's first node and its weights along one axis at continuous
 * index @a c, for spline order @a order. The fraction t is c's distance past
 * the kernel's centre nearest below it, so the formulas are the kernels'
 * pieces, node by node.
 */
inline AxisWeights bsplineAxisWeights(double c, int order)
{
  AxisWeights weights;
  const double shifted = c - 0.5 * (order - 1);
  weights.Start = static_cast<int>(std::floor(shifted));
  const double t = shifted - weights.Start;
  if (order == 3)
  {
    const double s = 1.0 - t;
    weights.Value[0] = s * s * s / 6.0;
    weights.Value[1] = (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0;
    weights.Value[2] = (1.0 + 3.0 * t + 3.0 * t * t - 3.0 * t * t * t) / 6.0;
    weights.Value[3] = t * t * t / 6.0;
    weights.Derivative[0] = -0.5 * s * s;
    weights.Derivative[1] = 1.5 * t * t - 2.0 * t;
    weights.Derivative[2] = -1.5 * t * t + t + 0.5;
    weights.Derivative[3] = 0.5 * t * t;
  }
  else if (order == 2)
  {
    const double s = 1.0 - t;
    weights.Value[0] = 0.5 * s * s;
    weights.Value[1] = 0.75 - (t - 0.5) * (t - 0.5);
    weights.Value[2] = 0.5 * t * t;
    weights.Derivative[0] = -s;
    weights.Derivative[1] = 1.0 - 2.0 * t;
    weights.Derivative[2] = t;
  }
  else
  {
    weights.Value[0] = 1.0 - t;
    weights.Value[1] = t;
    weights.Derivative[0] = -1.0;
    weights.Derivative[1] = 1.0;
  }
  for (int k = 0; k <= order; ++k)
  {
    weights.Node[k] = weights.Start + k;
  }
  return weights;
}

/**
 * The weights at @a c where nodes beyond a grid of @a size nodes take the
 * border node's coefficient (NiftyReg's sliding: a displacement carried
 * outward), defined everywhere. Beyond a node's width outside, every node
 * of the support is the border's, so c is brought within [-2, size + 1]
 * first, which changes no result.
 */
inline AxisWeights bsplineClampedAxisWeights(double c, int size, int order)
{
  AxisWeights weights =
    bsplineAxisWeights(std::min(std::max(c, -2.0), static_cast<double>(size) + 1.0), order);
  for (int k = 0; k <= order; ++k)
  {
    weights.Node[k] = std::min(std::max(weights.Node[k], 0), size - 1);
  }
  return weights;
}

/// @a x moved @a steps units in its last place (negative: towards minus
/// infinity for positive x), as ITK's Math::FloatAddULP does.
inline double addUnitsInLastPlace(double x, long long steps)
{
  long long bits;
  std::memcpy(&bits, &x, sizeof(bits));
  bits += x >= 0.0 ? steps : -steps;
  std::memcpy(&x, &bits, sizeof(bits));
  return x;
}

/// Whether @a a and @a b are within 4 units in the last place, or closer
/// than a tenth of the machine epsilon (ITK's Math::FloatAlmostEqual).
inline bool almostEqual(double a, double b)
{
  if (std::abs(a - b) <= 0.1 * std::numeric_limits<double>::epsilon())
  {
    return true;
  }
  if (std::signbit(a) != std::signbit(b))
  {
    return false;
  }
  long long bitsA, bitsB;
  std::memcpy(&bitsA, &a, sizeof(bitsA));
  std::memcpy(&bitsB, &b, sizeof(bitsB));
  return std::llabs(bitsA - bitsB) <= 4;
}

/**
 * Whether continuous index @a c lies where the whole support is on a grid of
 * @a size nodes: [(n - 1) / 2, size - 1 - (n - 1) / 2), as elastix's
 * AdvancedBSplineDeformableTransform and ITK's BSplineDeformableTransform
 * test it. @a inclusiveUpper also takes a point on the upper face, within 4
 * units in the last place, and moves it 6 units inside, as ITK's
 * BSplineTransform does.
 */
inline bool bsplineInside(double& c, int size, int order, bool inclusiveUpper)
{
  const double lower = 0.5 * (order - 1);
  const double upper = size - 1 - lower;
  if (inclusiveUpper && almostEqual(c, upper))
  {
    c = addUnitsInLastPlace(upper, -6);
    return true;
  }
  return c >= lower && c < upper;
}

/// u and du / dc (column a: the derivative along grid axis a) at one point.
struct BSplineSample
{
  glm::dvec3 Displacement = glm::dvec3(0.0);
  glm::dmat3 IndexGradient = glm::dmat3(0.0);
};

/**
 * u and its derivatives from the interleaved coefficients of a grid of
 * @a size nodes (x fastest), given the three axes' weights and the nodes
 * they read: the sum over the support, contracted one axis at a time.
 */
inline BSplineSample bsplineSample(
  const double* coefficients, const int size[3], int order, const AxisWeights weights[3])
{
  BSplineSample sample;
  for (int k = 0; k <= order; ++k)
  {
    glm::dvec3 value(0.0), alongX(0.0), alongY(0.0);
    for (int j = 0; j <= order; ++j)
    {
      const long long row =
        (static_cast<long long>(weights[2].Node[k]) * size[1] + weights[1].Node[j]) * size[0];
      glm::dvec3 rowValue(0.0), rowAlongX(0.0);
      for (int i = 0; i <= order; ++i)
      {
        const double* c = coefficients + 3 * (row + weights[0].Node[i]);
        const glm::dvec3 coefficient(c[0], c[1], c[2]);
        rowValue += weights[0].Value[i] * coefficient;
        rowAlongX += weights[0].Derivative[i] * coefficient;
      }
      value += weights[1].Value[j] * rowValue;
      alongX += weights[1].Value[j] * rowAlongX;
      alongY += weights[1].Derivative[j] * rowValue;
    }
    sample.Displacement += weights[2].Value[k] * value;
    sample.IndexGradient[0] += weights[2].Value[k] * alongX;
    sample.IndexGradient[1] += weights[2].Value[k] * alongY;
    sample.IndexGradient[2] += weights[2].Derivative[k] * value;
  }
  return sample;
}
}

#endif
