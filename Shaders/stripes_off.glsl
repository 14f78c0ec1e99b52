//! DeformCast: stripes disabled (no uniform, no cost).

vec3 striped(vec3 color, vec3 gradient, vec3 displacement, vec3 physical)
{
  return color;
}
