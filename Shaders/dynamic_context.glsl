//! DeformCast: dynamic context (paper 3.2, 3.3): a mode whose interest grows
//! with |u|, so it shows where the anatomy moves, drawn in either or both of
//! its styles, the deformed-contour overlay and the smeared noise; where
//! both are compiled in, the more opaque of the two shows.
//! requires: interest.glsl

uniform vec2 dc_dynamicContextInterest;
uniform float dc_dynamicContextWeight;

vec4 overlayColor(vec3 physical, vec3 displacement);
vec4 smearColor(vec3 physical, vec3 displacement);

// The weighted interest of dynamic context, and its colour and opacity per
// unit length.
float dynamicContext(vec3 physical, vec3 displacement, out vec4 color)
{
  float weighted =
    dc_dynamicContextWeight * interest(length(displacement), dc_dynamicContextInterest);
  color = vec4(0.0);
  // Without interest the mode cannot win: spare the styles' texture reads.
  if (weighted > 0.0)
  {
    vec4 overlay = overlayColor(physical, displacement);
    vec4 smear = smearColor(physical, displacement);
    color = overlay.a >= smear.a ? overlay : smear;
  }
  return weighted;
}
