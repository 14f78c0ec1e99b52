//! DeformCast: folding (det J <= 0) or non-finite input, a registration
//! failure, is flagged in its own colour and never hidden: folded steps
//! gather their opacity apart from the features and lay it over the ray's
//! result at its end, so no shell of growth in front can cover them.
//! requires: opacity_correction.glsl

// rgb and opacity per unit length.
uniform vec4 dc_foldColor;

float g_dvFoldOpacity;

void initializeFolds()
{
  g_dvFoldOpacity = 0.0;
}

vec4 foldAware(vec4 color, bool folded)
{
  if (!folded)
  {
    return color;
  }
  g_dvFoldOpacity += (1.0 - g_dvFoldOpacity) * opacityPerStep(dc_foldColor.a);
  return vec4(0.0);
}

void showFolds()
{
  g_fragColor = mix(g_fragColor, vec4(dc_foldColor.rgb, 1.0), g_dvFoldOpacity);
}
