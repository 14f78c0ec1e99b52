//! DeformCast: limb darkening disabled (no uniform, no cost).

vec3 limbDarkened(vec3 color, float opacity)
{
  return color;
}
