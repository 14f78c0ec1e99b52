//! DeformCast: limb darkening (paper 3.4, after [HA04]): where the transfer
//! function is still soft, at the rim of a feature, the colour darkens, which
//! reads as shading without surface normals.

// 0: none, 1: black at the rim.
uniform float dc_limbDarkening;
// One over the transfer function's largest opacity: the rim ends where it
// is reached.
uniform float dc_limbInverseFullOpacity;

vec3 limbDarkened(vec3 color, float opacity)
{
  float inside = smoothstep(0.0, 1.0, opacity * dc_limbInverseFullOpacity);
  return color * mix(1.0 - dc_limbDarkening, 1.0, inside);
}
