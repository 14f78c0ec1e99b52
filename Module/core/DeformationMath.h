/**
 * @file DeformationMath.h
 * @brief The deformation measures as plain functions: the CPU reference.
 *
 * Every function here has a GLSL twin of the same name in Shaders/ (the file
 * is named beside each function), written with GLM so the two read alike,
 * except those under "CPU only" (outputs the renderer never shows). The
 * filters call these per voxel; the GPU shader calls the twins per sample;
 * the tests hold the two to each other.
 *
 * Conventions (SPEC): u(x) is the displacement, T(x) = x + u(x), the
 * Jacobian is J = I + A with A = grad u in physical coordinates; matrices are
 * column-major as in GLSL, so A[k] is the column dU/dx_k.
 *
 * Accuracy of determinantMinusOne (documented bound, tested): in precision
 * eps it returns det(I + A) - 1 with absolute error below 6 eps S(A), where
 * S(A) sums the absolute values of every product in the expansion (the three
 * diagonal entries, the six 2x2-minor products, the six determinant
 * products). For a stretch or shrink along axes of one sign, S(A) equals
 * |det J - 1|, so the relative error stays below 6 eps for |J| - 1 from
 * round-off (1e-7 in float) up to 1e3 and beyond; growth adds one rounding.
 * Where the terms cancel (a rotation: det J - 1 = 0 from terms of size
 * |A|) only the absolute bound holds, which is the conditioning of the
 * problem, not of the formula.
 */
#ifndef DeformationMath_h
#define DeformationMath_h

#include <glm/glm.hpp>

#include <cmath>
#include <limits>

namespace deformcast
{
template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <typename T>
using Mat3 = glm::mat<3, 3, T, glm::defaultp>;

// ---------------------------------------------------------------- growth.glsl

/**
 * det(I + A) - 1 expanded as tr A + M2(A) + det A, so no 1 is ever added to a
 * small number and subtracted again. M2(A), the sum of the principal 2x2
 * minors, is the SPEC's 1/2 ((tr A)^2 - tr(A^2)), summed minor by minor so
 * the two squares cannot cancel.
 */
template <typename T>
inline T determinantMinusOne(const Mat3<T>& a)
{
  const T trace = a[0][0] + a[1][1] + a[2][2];
  const T minors = (a[0][0] * a[1][1] - a[1][0] * a[0][1]) +
    (a[0][0] * a[2][2] - a[2][0] * a[0][2]) + (a[1][1] * a[2][2] - a[2][1] * a[1][2]);
  return trace + minors + glm::determinant(a);
}

/**
 * Paper eq. 1 from d = det J - 1: g = |J| - 1 below |J| = 1, 1 - 1/|J| above,
 * so g(|J|) = -g(1/|J|) and g lies in [-1, 1]. |J| is the absolute value of
 * the determinant (a fold, det J <= 0, still yields a growth; isFolded flags
 * it). Where J does not fold, |J| - 1 is d itself, never 1 + d - 1; one
 * division serves both signs.
 */
template <typename T>
inline T growthFromDeterminantMinusOne(T d)
{
  const T determinant = T(1) + d;
  const T absoluteMinusOne = determinant >= T(0) ? d : -determinant - T(1);
  return absoluteMinusOne < T(0) ? absoluteMinusOne : absoluteMinusOne / glm::abs(determinant);
}

template <typename T>
inline T growth(const Mat3<T>& displacementGradient)
{
  return growthFromDeterminantMinusOne(determinantMinusOne(displacementGradient));
}

/** det J <= 0 (folding), or no determinant at all (NaN from bad input). */
template <typename T>
inline bool isFolded(T d)
{
  return !(d > T(-1));
}

// ------------------------------------------------------------------- CPU only

/**
 * ln det J from d = det J - 1 (tensor-based morphometry's statistic, as
 * ANTs' CreateJacobianDeterminantImage offers it): log1p keeps the relative
 * accuracy of d where det J is near 1, which ln(1 + d) would round away.
 * NaN where J folds or has no determinant (isFolded): no logarithm exists.
 */
template <typename T>
inline T logDeterminantFromDeterminantMinusOne(T d)
{
  return d > T(-1) ? std::log1p(d) : std::numeric_limits<T>::quiet_NaN();
}

// ------------------------------------------------- displacement_gradient.glsl

/**
 * Derivative from two samples @a distance index units apart. A distance of
 * zero (a volume one voxel thick along that axis) has no derivative: zero.
 */
template <typename T>
inline Vec3<T> centralDifference(const Vec3<T>& plus, const Vec3<T>& minus, T distance)
{
  return distance > T(0) ? (plus - minus) / distance : Vec3<T>(T(0));
}

/**
 * Index-space derivatives (column k = dU/di_k) to physical ones:
 * grad u = indexGradient * inverse(D diag(spacing)), the second factor being
 * @a physicalToIndex, which the caller computes once per grid.
 */
template <typename T>
inline Mat3<T> physicalGradient(const Mat3<T>& indexGradient, const Mat3<T>& physicalToIndex)
{
  return indexGradient * physicalToIndex;
}

// ------------------------------------------------------- scalar_gradient.glsl

/**
 * scalarGradient at grid point @a index (flat @a id, @a strides per axis) of
 * a scalar on a grid of @a dimensions whose normalised value at a point is
 * @a normalised(id): one voxel either way, clamped into the grid and divided
 * by the distance spanned (one-sided at the boundary, zero along an axis
 * one voxel thick), mapped to physical coordinates. The scalar in every
 * component lets the displacement's rule serve unchanged: row 0 of the
 * physical gradient is grad s.
 */
template <typename T, typename Normalised>
inline Vec3<T> scalarGradient(const Normalised& normalised, long long id, const int index[3],
  const int dimensions[3], const long long strides[3], const Mat3<T>& physicalToIndex)
{
  Mat3<T> indexGradient;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int plus = index[axis] + 1 < dimensions[axis] ? index[axis] + 1 : index[axis];
    const int minus = index[axis] > 0 ? index[axis] - 1 : index[axis];
    indexGradient[axis] =
      centralDifference(Vec3<T>(normalised(id + (plus - index[axis]) * strides[axis])),
        Vec3<T>(normalised(id + (minus - index[axis]) * strides[axis])), T(plus - minus));
  }
  const Mat3<T> rows = physicalGradient(indexGradient, physicalToIndex);
  return Vec3<T>(rows[0][0], rows[1][0], rows[2][0]);
}

// -------------------------------------------------------- view_direction.glsl

/**
 * The unit vector from @a samplePosition towards @a cameraPosition (a
 * perspective camera sees each sample along its own ray); zero at the camera
 * itself, where no direction exists (contourness then keeps its full value).
 */
template <typename T>
inline Vec3<T> directionTowardsCamera(const Vec3<T>& samplePosition, const Vec3<T>& cameraPosition)
{
  const Vec3<T> offset = cameraPosition - samplePosition;
  const T distance = glm::length(offset);
  return distance > T(0) ? offset / distance : Vec3<T>(T(0));
}

// ----------------------------------------------------------- contourness.glsl

/**
 * Paper eq. 2 as SPEC reads it: c = s |grad s| (1 - min(1, |n . e|))^kappa,
 * n = grad s / |grad s|, for the scalar @a sNormalised in [0, 1], its
 * gradient, the unit vector @a towardsCamera and the sharpness kappa >= 1.
 * Surfaces seen edge-on (n perpendicular to e) score highest: silhouettes.
 * No gradient (or a NaN one) has no surface: zero.
 */
template <typename T>
inline T contourness(T sNormalised, const Vec3<T>& gradient, const Vec3<T>& towardsCamera, T kappa)
{
  const T gradientLength = glm::length(gradient);
  if (!(gradientLength > T(0)))
  {
    return T(0);
  }
  const T alignment = glm::abs(glm::dot(gradient / gradientLength, towardsCamera));
  return sNormalised * gradientLength * glm::pow(T(1) - glm::min(T(1), alignment), kappa);
}

// -------------------------------------------------------------- interest.glsl

/** The modes of paper 3.3, as interest.glsl numbers them. */
enum InterestMode
{
  NoMode = -1,
  StaticContextMode = 0,
  FocusMode = 1,
  DynamicContextMode = 2
};

/**
 * The double-threshold ramp I = clamp((d - a) / (b - a), 0, 1) of the domain
 * value @a value over @a thresholds (a, b); a = b (or b < a) is a step at a.
 */
template <typename T>
inline T interest(T value, const glm::vec<2, T, glm::defaultp>& thresholds)
{
  const T width = thresholds.y - thresholds.x;
  return width > T(0) ? glm::clamp((value - thresholds.x) / width, T(0), T(1))
                      : (value >= thresholds.x ? T(1) : T(0));
}

/**
 * The mode with the highest weighted interest; ties go to static context,
 * then focus; nothing of interest anywhere selects NoMode (the sample adds
 * nothing).
 */
template <typename T>
inline int strongestMode(T staticContext, T focus, T dynamicContext)
{
  const T strongest = glm::max(staticContext, glm::max(focus, dynamicContext));
  if (!(strongest > T(0)))
  {
    return NoMode;
  }
  return staticContext == strongest ? StaticContextMode
                                    : (focus == strongest ? FocusMode : DynamicContextMode);
}

/**
 * Diffuse lighting of a line with unit tangent @a tangent under a light
 * from unit direction @a towardsLight (Banks 1994, paper 3.4): a line has a
 * normal in every direction perpendicular to it, the one closest to the
 * light gives |n . l| = sqrt(1 - (t . l)^2). GLSL twin: smear.glsl.
 */
template <typename T>
inline T streamlineDiffuse(const Vec3<T>& tangent, const Vec3<T>& towardsLight)
{
  const T along = glm::dot(tangent, towardsLight);
  return glm::sqrt(glm::max(T(1) - along * along, T(0)));
}

// --------------------------------------------------------------- stripes.glsl

/**
 * The axis (0, 1, 2) of the axis-aligned plane closest to the plane normal to
 * @a normal: the axis along which the normal is largest (ties to the lower).
 */
template <typename T>
inline int closestAxisPlane(const Vec3<T>& normal)
{
  const Vec3<T> size = glm::abs(normal);
  return size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
}

/**
 * In the plane normal to @a axis, the unit vector across the projection of
 * @a displacement (stripes run along the projection, so they vary across
 * it); zero where the projection vanishes.
 */
template <typename T>
inline Vec3<T> stripeAcross(const Vec3<T>& displacement, int axis)
{
  Vec3<T> axisVector(T(0));
  axisVector[axis] = T(1);
  const Vec3<T> across = glm::cross(axisVector, displacement);
  const T size = glm::length(across);
  return size > T(0) ? across / size : Vec3<T>(T(0));
}

/**
 * Stripe coverage at @a physical, 0 in a gap to 1 on a stripe: stripes and
 * gaps @a width wide alternate along @a across, with soft edges a tenth of a
 * stripe wide.
 */
template <typename T>
inline T stripeCoverage(const Vec3<T>& across, const Vec3<T>& physical, T width)
{
  if (across == Vec3<T>(T(0)))
  {
    return T(0);
  }
  const T phase = glm::fract(glm::dot(physical, across) / (T(2) * width));
  const T fromCentre = T(4) * glm::abs(phase - T(0.5));
  return T(1) - glm::smoothstep(T(0.9), T(1.1), fromCentre);
}

/** The angle between @a displacement and the surface over a right angle. */
template <typename T>
inline T angleToSurface(const Vec3<T>& displacement, const Vec3<T>& normal)
{
  const T sizes = glm::length(displacement) * glm::length(normal);
  if (!(sizes > T(0)))
  {
    return T(0);
  }
  const T alongNormal = glm::clamp(glm::abs(glm::dot(displacement, normal)) / sizes, T(0), T(1));
  return std::asin(alongNormal) / T(1.5707963267948966);
}

/** Paper fig. 6's colour ramp, blue (0) to orange (1). */
template <typename T>
inline Vec3<T> blueToOrange(T t)
{
  return glm::mix(Vec3<T>(0.15, 0.35, 1.0), Vec3<T>(1.0, 0.55, 0.05), glm::clamp(t, T(0), T(1)));
}

// -------------------------------------------------------------- lighting.glsl

/**
 * Two-sided Phong: the normal turned towards the viewer, then ambient +
 * diffuse times the colour, plus specular in the light's colour;
 * @a coefficients are ambient, diffuse, specular and specular power.
 */
template <typename T>
inline Vec3<T> phong(const Vec3<T>& color, const Vec3<T>& normal, const Vec3<T>& towardsLight,
  const Vec3<T>& towardsViewer, const glm::vec<4, T, glm::defaultp>& coefficients,
  const Vec3<T>& lightColor)
{
  const Vec3<T> facing = glm::dot(normal, towardsViewer) < T(0) ? -normal : normal;
  const T diffuse = glm::max(glm::dot(facing, towardsLight), T(0));
  const Vec3<T> halfway = glm::normalize(towardsLight + towardsViewer);
  const T specular =
    diffuse > T(0) ? std::pow(glm::max(glm::dot(facing, halfway), T(0)), coefficients.w) : T(0);
  return color * (coefficients.x + coefficients.y * diffuse * lightColor) +
    coefficients.z * specular * lightColor;
}

} // namespace deformcast

#endif
