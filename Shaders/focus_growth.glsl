//! DeformCast: focus mode, growth features (paper 3.1, fig. 2b): opacity from
//! |g| through the user's transfer function, colour by sign.
//! requires: transfer_table.glsl

uniform sampler2D dc_growthOpacityTable;
uniform vec2 dc_growthOpacityDomain;
uniform vec3 dc_shrinkageColor;
uniform vec3 dc_growthColor;
// -1 reads the field moving -> fixed (paper 3.1).
uniform float dc_growthSign;

float sampleGrowth(vec3 fieldTexture, out bool folded);
vec4 foldAware(vec4 color, bool folded);
bool foldedByCriterion(vec3 fieldTexture, bool centralFolded, bool nonFinite);

// Colour and opacity per unit length, not premultiplied, before the
// surface's texture and shading; |g| is the interest functions' domain value.
vec4 focusColor(vec3 fieldTexture, out float measure)
{
  bool folded;
  float g = dc_growthSign * sampleGrowth(fieldTexture, folded);
  measure = abs(g);
  float opacity = lookUpOpacity(dc_growthOpacityTable, dc_growthOpacityDomain, abs(g));
  vec3 color = g < 0.0 ? dc_shrinkageColor : dc_growthColor;
  return foldAware(vec4(color, opacity), foldedByCriterion(fieldTexture, folded, isnan(g)));
}

// The domain value alone, whose gradient is the features' normal.
float focusMeasure(vec3 fieldTexture)
{
  bool folded;
  return abs(sampleGrowth(fieldTexture, folded));
}
