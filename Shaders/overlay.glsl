//! DeformCast: dynamic context by deformed-contour overlay (paper 3.2, the
//! static alternative to morphing): the contours of the context moved by
//! t1 u, in their own colour, as a mode of its own whose interest grows with
//! |u| (paper 3.3), so they show where the anatomy moves.
//! requires: static_context.glsl interest.glsl

uniform float dc_overlayMorph;
uniform vec3 dc_overlayColor;
uniform vec2 dc_dynamicContextInterest;
uniform float dc_dynamicContextWeight;

// The weighted interest of the deformed contours, and their colour and
// opacity per unit length.
float dynamicContext(vec3 physical, vec3 displacement, out vec4 color)
{
  float deformed = contournessAt(physical + dc_overlayMorph * displacement, physical);
  color = contourColor(deformed, dc_overlayColor);
  return dc_dynamicContextWeight * interest(length(displacement), dc_dynamicContextInterest);
}
