//! DeformCast: the focus's surfaces with neither stripes nor lighting: no
//! normal, no extra sample, only the limb darkening (itself maybe off).

vec3 limbDarkened(vec3 color, float opacity);

vec4 focusSurfaceColor(vec4 color, vec3 fieldTexture, vec3 physical)
{
  return vec4(limbDarkened(color.rgb, color.a), color.a);
}
