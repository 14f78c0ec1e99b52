/**
 * @file DeformationHalfFloat.h
 * @brief The measure texture's half floats (IEEE 754 binary16, GL_R16F),
 * made on the CPU so that rounding is known and folds stay exact.
 *
 * The texture holds d = det J - 1 (growth.glsl derives growth and the fold
 * flag from it). Rounding to nearest keeps 11 significant bits, so
 * |d_half - d| <= 2^-11 |d| for |d| >= 2^-14 and <= 2^-25 below (half's
 * subnormals). Growth follows with the same relative bound:
 * g = d for d < 0, and dg/dd = (1 - g)^2 for d > 0, so
 *   |g(d_half) - g(d)| <= 2^-11 |g| + 2^-25  (4.9e-4 |g| + 3e-8),
 * under the growth opacity table's step (1/1024). |d| beyond 65504 (half's
 * largest finite value, |J| - 1 > 6.5e4) is clamped there: growth then
 * reads 0.99998 instead of up to 1. The fold flag (d <= -1, or NaN) at a
 * voxel is never changed by rounding: a folded d that would round above -1
 * is stored as -1, an unfolded one that would round to -1 as the half
 * above it.
 */
#ifndef DeformationHalfFloat_h
#define DeformationHalfFloat_h

#include <cmath>
#include <cstdint>
#include <cstring>

namespace deformcast
{
/// Half's largest finite value.
constexpr float LargestHalfFloat = 65504.0f;

/// IEEE binary16 bits of @a value, rounded to nearest even; NaN stays NaN,
/// values beyond the largest finite half become infinite.
inline std::uint16_t HalfFromFloat(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  const std::uint16_t sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
  const std::uint32_t magnitude = bits & 0x7fffffffu;
  if (magnitude > 0x7f800000u)
  {
    return static_cast<std::uint16_t>(sign | 0x7e00u);
  }
  if (magnitude >= 0x477ff000u) // rounds to 65536 or beyond, or infinite
  {
    return static_cast<std::uint16_t>(sign | 0x7c00u);
  }
  if (magnitude < 0x38800000u) // below 2^-14: a subnormal half (or zero)
  {
    // The subnormal's unit is 2^-24: scale and round to nearest even.
    const float scaled = std::fabs(value) * 16777216.0f;
    return static_cast<std::uint16_t>(sign | static_cast<std::uint16_t>(std::nearbyint(scaled)));
  }
  // Rebias the exponent (127 -> 15) and round the 23-bit mantissa to 10.
  const std::uint32_t rebiased = magnitude - 0x38000000u;
  const std::uint32_t halfBits = rebiased >> 13;
  const std::uint32_t rest = rebiased & 0x1fffu;
  const std::uint32_t roundUp = rest > 0x1000u || (rest == 0x1000u && (halfBits & 1u));
  return static_cast<std::uint16_t>(sign | (halfBits + roundUp));
}

/// The float a half's bits stand for (exact).
inline float FloatFromHalf(std::uint16_t half)
{
  const float sign = (half & 0x8000u) ? -1.0f : 1.0f;
  const int exponent = (half >> 10) & 0x1f;
  const int mantissa = half & 0x3ff;
  if (exponent == 0x1f)
  {
    return mantissa ? std::nanf("") : sign * INFINITY;
  }
  if (exponent == 0)
  {
    return sign * std::ldexp(static_cast<float>(mantissa), -24);
  }
  return sign * std::ldexp(static_cast<float>(mantissa | 0x400), exponent - 25);
}

/**
 * d = det J - 1 as the measure texture stores it in half: clamped to
 * +-65504, its fold flag (d <= -1 or NaN) kept exactly (file comment).
 */
inline std::uint16_t HalfDeterminantMinusOne(float d)
{
  constexpr std::uint16_t MinusOne = 0xbc00u;
  constexpr std::uint16_t AboveMinusOne = 0xbbffu; // -(1 - 2^-11)
  const bool folded = !(d > -1.0f);
  if (std::isnan(d))
  {
    return HalfFromFloat(d);
  }
  const float clamped = std::fmax(-LargestHalfFloat, std::fmin(LargestHalfFloat, d));
  const std::uint16_t half = HalfFromFloat(clamped);
  // Rounding moves d by at most 2^-11 near -1: farther away it cannot
  // cross -1, and the check below is not needed.
  if (std::fabs(clamped + 1.0f) > 0x1p-9f)
  {
    return half;
  }
  const bool halfFolded = !(FloatFromHalf(half) > -1.0f);
  if (folded != halfFolded)
  {
    return folded ? MinusOne : AboveMinusOne;
  }
  return half;
}
} // namespace deformcast

#endif
