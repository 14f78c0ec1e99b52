//! DeformCast: a sample's colour and opacity per unit length composited
//! front to back into VTK's g_fragColor.
//! requires: opacity_correction.glsl

void compositeFrontToBack(vec4 color)
{
  // Most steps miss every feature: skip the opacity correction's pow there.
  if (color.a > 0.0)
  {
    float opacity = opacityPerStep(color.a);
    g_fragColor += (1.0 - g_fragColor.a) * vec4(color.rgb * opacity, opacity);
  }
}
