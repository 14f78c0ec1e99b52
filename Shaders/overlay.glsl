//! DeformCast: deformed-contour overlay (paper 3.2, the static alternative
//! to morphing): the contours of the context moved by t1 u drawn in the same
//! frame as the undeformed ones, each set in its own colour.
//! requires: static_context.glsl

uniform float dc_overlayMorph;
uniform vec3 dc_overlayColor;

// The stronger contourness of the two sets, in their colours mixed by
// strength: apart, each set keeps its own colour; where they coincide (a
// field too small to move them) neither flickers in and out of the other.
void overlayContours(vec3 physical, vec3 displacement, inout float c, inout vec3 color)
{
  float deformed = contournessAt(physical + dc_overlayMorph * displacement, physical);
  float total = c + deformed;
  if (total > 0.0)
  {
    color = mix(color, dc_overlayColor, deformed / total);
    c = max(c, deformed);
  }
}
