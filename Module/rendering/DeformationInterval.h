// Interval arithmetic on closed ranges, enough for det(I + A) - 1 over a
// box of A: what the skip grid and the exact B-spline's bounds need to
// bound growth and find where a fold cannot be.
#ifndef DeformationInterval_h
#define DeformationInterval_h

#include <algorithm>

namespace deformcast
{
struct Interval
{
  double Low;
  double High;
};

inline Interval operator+(Interval a, Interval b)
{
  return { a.Low + b.Low, a.High + b.High };
}

inline Interval operator-(Interval a, Interval b)
{
  return { a.Low - b.High, a.High - b.Low };
}

inline Interval operator*(Interval a, Interval b)
{
  const double products[4] = { a.Low * b.Low, a.Low * b.High, a.High * b.Low, a.High * b.High };
  return { *std::min_element(products, products + 4), *std::max_element(products, products + 4) };
}

inline Interval Scaled(Interval a, double factor)
{
  return factor >= 0.0 ? Interval{ a.Low * factor, a.High * factor }
                       : Interval{ a.High * factor, a.Low * factor };
}

/// det(I + A) - 1 = tr A + the sum of A's principal 2 x 2 minors + det A, over A in @a m.
inline Interval DeterminantMinusOne(const Interval m[3][3])
{
  const Interval trace = m[0][0] + m[1][1] + m[2][2];
  const Interval minors = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) +
    (m[0][0] * m[2][2] - m[0][2] * m[2][0]) + (m[1][1] * m[2][2] - m[1][2] * m[2][1]);
  const Interval determinant = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return trace + minors + determinant;
}
}

#endif
