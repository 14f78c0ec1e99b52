//! DeformCast: lighting disabled (no uniform, no cost).

vec4 lit(vec4 color, vec3 gradient, vec3 physical)
{
  return color;
}
