//! DeformView: focus mode, growth features (paper 3.1, fig. 2b): opacity from
//! |g| through the user's transfer function, colour by sign.
//! requires: transfer_table.glsl

uniform sampler2D dv_growthOpacityTable;
uniform vec2 dv_growthOpacityDomain;
uniform vec3 dv_shrinkageColor;
uniform vec3 dv_growthColor;
// -1 reads the field moving -> fixed (paper 3.1).
uniform float dv_growthSign;

float sampleGrowth(vec3 fieldTexture, out bool folded);
vec3 limbDarkened(vec3 color, float opacity);
vec4 foldAware(vec4 color, bool folded);

// Colour and opacity per unit length, not premultiplied.
vec4 focusColor(vec3 fieldTexture)
{
  bool folded;
  float g = dv_growthSign * sampleGrowth(fieldTexture, folded);
  float opacity = lookUpOpacity(dv_growthOpacityTable, dv_growthOpacityDomain, abs(g));
  vec3 color = g < 0.0 ? dv_shrinkageColor : dv_growthColor;
  return foldAware(vec4(limbDarkened(color, opacity), opacity), folded);
}
