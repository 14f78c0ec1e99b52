//! DeformCast: growth (paper eq. 1). CPU twin: DeformationMath.h.

// det(I + A) - 1 as tr A + M2(A) + det A: no 1 is added to a small number
// and subtracted again, so float keeps |J| - 1 down to round-off.
float determinantMinusOne(mat3 a)
{
  float trace = a[0][0] + a[1][1] + a[2][2];
  float minors = (a[0][0] * a[1][1] - a[1][0] * a[0][1]) +
    (a[0][0] * a[2][2] - a[2][0] * a[0][2]) + (a[1][1] * a[2][2] - a[2][1] * a[1][2]);
  return trace + minors + determinant(a);
}

// g = |J| - 1 below |J| = 1, 1 - 1/|J| above; |J| = |det J|, and where J
// does not fold |J| - 1 is d itself.
float growthFromDeterminantMinusOne(float d)
{
  float determinantJ = 1.0 + d;
  float absoluteMinusOne = determinantJ >= 0.0 ? d : -determinantJ - 1.0;
  return absoluteMinusOne < 0.0 ? absoluteMinusOne : absoluteMinusOne / abs(determinantJ);
}

float growth(mat3 displacementGradient)
{
  return growthFromDeterminantMinusOne(determinantMinusOne(displacementGradient));
}

// det J <= 0, or NaN from bad input. NaN is asked for by name: GLSL
// promises no NaN semantics, and Mesa 25 and later rewrite !(d > -1.0) as
// d <= -1.0, which NaN fails (the CPU twin's !(d > -1) is exact in C++).
bool isFolded(float d)
{
  return d <= -1.0 || isnan(d);
}
