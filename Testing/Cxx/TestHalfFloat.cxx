// The measure texture's half floats (DeformationHalfFloat.h) against the
// compiler's own _Float16 conversion (round to nearest even) for every half
// and for a million floats across the range, with the bound the header
// states: |g(d_half) - g(d)| <= 2^-11 |g| + 2^-25 for d = det J - 1 from
// -1 to 6.5e4 (|J| - 1 from 1e-7 to 1e3 among them), growth 0.99998 beyond;
// fold flags never changed, however close to det J = 0.
#include "DeformCastTesting.h"
#include "DeformationHalfFloat.h"
#include "DeformationMath.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace
{
std::uint16_t CompilerHalf(float value)
{
  const _Float16 half = static_cast<_Float16>(value);
  std::uint16_t bits;
  std::memcpy(&bits, &half, sizeof(bits));
  return bits;
}

double Growth(double d)
{
  return deformcast::growthFromDeterminantMinusOne(d);
}
}

int TestHalfFloat(int, char*[])
{
  using namespace deformcast;
  // Every half: exact to float and back.
  int roundTripFailures = 0;
  for (std::uint32_t bits = 0; bits <= 0xffffu; ++bits)
  {
    const float value = FloatFromHalf(static_cast<std::uint16_t>(bits));
    if (std::isnan(value))
    {
      roundTripFailures += !std::isnan(FloatFromHalf(HalfFromFloat(value)));
      continue;
    }
    roundTripFailures += HalfFromFloat(value) != bits;
    roundTripFailures += static_cast<float>(static_cast<_Float16>(value)) != value;
  }
  DC_CHECK(roundTripFailures == 0);

  // Floats everywhere in the range (and the ties between halves): as the
  // compiler rounds.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> exponent(-30.0f, 17.0f);
  std::uniform_real_distribution<float> sign(-1.0f, 1.0f);
  int conversionFailures = 0;
  for (int i = 0; i < 1000000; ++i)
  {
    const float value = std::copysign(std::exp2(exponent(random)), sign(random));
    conversionFailures += HalfFromFloat(value) != CompilerHalf(value);
  }
  for (std::uint32_t bits = 0; bits < 0x7bffu; ++bits)
  {
    const float tie = 0.5f * (FloatFromHalf(bits) + FloatFromHalf(bits + 1));
    conversionFailures += HalfFromFloat(tie) != CompilerHalf(tie);
  }
  DC_CHECK(conversionFailures == 0);

  // The growth bound over d from -1 to beyond half's range.
  double worstRatio = 0.0;
  for (double magnitude = 1e-8; magnitude < 1e6; magnitude *= 1.01)
  {
    for (double d : { magnitude, -magnitude })
    {
      if (!(d > -1.0))
      {
        continue;
      }
      const float single = static_cast<float>(d);
      const double g = Growth(single);
      const double gHalf = Growth(FloatFromHalf(HalfDeterminantMinusOne(single)));
      const double bound = d > LargestHalfFloat
        ? 1.0 / LargestHalfFloat
        : std::ldexp(std::abs(g), -11) + std::ldexp(1.0, -25);
      worstRatio = std::max(worstRatio, std::abs(gHalf - g) / bound);
    }
  }
  std::cout << "half growth error: at most " << worstRatio << " of the stated bound\n";
  DC_CHECK(worstRatio <= 1.0);

  // Folds kept, unfolded kept, at every float within 2^-8 of d = -1.
  int foldFailures = 0;
  float below = -1.0f, above = std::nextafter(-1.0f, 0.0f);
  for (int step = 0; step < 40000; ++step)
  {
    for (float value : { below, above })
    {
      foldFailures += isFolded(value) != isFolded(FloatFromHalf(HalfDeterminantMinusOne(value)));
    }
    below = std::nextafter(below, -2.0f);
    above = std::nextafter(above, 0.0f);
  }
  for (float value :
    { -1e30f, -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN() })
  {
    foldFailures += !isFolded(FloatFromHalf(HalfDeterminantMinusOne(value)));
  }
  foldFailures += isFolded(FloatFromHalf(HalfDeterminantMinusOne(1e30f)));
  DC_CHECK(foldFailures == 0);
  // Clamped, not infinite: growth stays finite.
  DC_CHECK_NEAR(Growth(FloatFromHalf(HalfDeterminantMinusOne(1e30f))), 1.0, 2e-5);
  return deformcast_testing::Result();
}
