//! DeformCast: focus mode, displacement magnitude (paper fig. 2a).
//! requires: transfer_table.glsl field_texture.glsl

uniform sampler2D dc_magnitudeOpacityTable;
uniform vec2 dc_magnitudeOpacityDomain;
uniform vec3 dc_magnitudeColor;

vec4 foldAware(vec4 color, bool folded);
bool foldedByCriterion(vec3 fieldTexture, bool centralFolded, bool nonFinite);

vec4 focusColor(vec3 fieldTexture, out float measure)
{
  float magnitude = length(sampleDisplacement(fieldTexture));
  measure = magnitude;
  float opacity = lookUpOpacity(dc_magnitudeOpacityTable, dc_magnitudeOpacityDomain, magnitude);
  // NaN magnitude (bad input) is flagged like a fold; |u| alone sees no
  // fold, the digital criterion's mask does.
  bool nonFinite = !(magnitude >= 0.0);
  return foldAware(vec4(dc_magnitudeColor, opacity),
    foldedByCriterion(fieldTexture, nonFinite, nonFinite));
}

// The domain value alone, whose gradient is the features' normal.
float focusMeasure(vec3 fieldTexture)
{
  return length(sampleDisplacement(fieldTexture));
}
