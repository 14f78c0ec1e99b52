//! DeformCast: contourness (paper eq. 2 as SPEC reads it). CPU twin: DeformationMath.h.

// Unit vector from the sample towards a perspective camera; zero at the
// camera itself, where no direction exists.
vec3 directionTowardsCamera(vec3 samplePosition, vec3 cameraPosition)
{
  vec3 offset = cameraPosition - samplePosition;
  float distance = length(offset);
  return distance > 0.0 ? offset / distance : vec3(0.0);
}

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
