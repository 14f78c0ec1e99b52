//! DeformCast: no smeared noise in the dynamic context (no uniform, no cost).

vec4 smearColor(vec3 physical, vec3 displacement)
{
  return vec4(0.0);
}
