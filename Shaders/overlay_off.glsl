//! DeformCast: no deformed-contour overlay in the dynamic context (no uniform, no cost).

vec4 overlayColor(vec3 physical, vec3 displacement)
{
  return vec4(0.0);
}
