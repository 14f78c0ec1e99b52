//! DeformCast: contourness (paper eq. 2 as SPEC reads it). CPU twin: DeformationMath.h.

// c = s |grad s| (1 - min(1, |n . e|))^kappa, n = grad s / |grad s|: highest
// where the surface is seen edge-on. No gradient, no surface: zero.
float contourness(float sNormalised, vec3 gradient, vec3 towardsCamera, float kappa)
{
  float gradientLength = length(gradient);
  if (!(gradientLength > 0.0))
  {
    return 0.0;
  }
  float alignment = abs(dot(gradient / gradientLength, towardsCamera));
  return sNormalised * gradientLength * pow(1.0 - min(1.0, alignment), kappa);
}
