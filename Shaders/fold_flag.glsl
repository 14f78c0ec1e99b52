//! DeformView: folding (det J <= 0) or non-finite input, shown in its own
//! colour and opacity: a registration failure is flagged, never hidden.

uniform vec4 dv_foldColor;

vec4 foldAware(vec4 color, bool folded)
{
  return folded ? dv_foldColor : color;
}
