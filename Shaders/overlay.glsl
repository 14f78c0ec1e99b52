//! DeformCast: the deformed-contour overlay, a dynamic context style (paper
//! 3.2, the static alternative to morphing): the contours of the context
//! moved by t1 u, in their own colour.
//! requires: static_context.glsl

uniform float dc_overlayMorph;
uniform vec3 dc_overlayColor;

vec4 lit(vec4 color, vec3 gradient, vec3 physical);

// The deformed contours' colour and opacity per unit length.
vec4 overlayColor(vec3 physical, vec3 displacement)
{
  vec3 gradient;
  float deformed = contournessAt(physical + dc_overlayMorph * displacement, physical, gradient);
  return lit(contourColor(deformed, dc_overlayColor), gradient, physical);
}
