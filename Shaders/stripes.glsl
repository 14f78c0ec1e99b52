//! DeformCast: stripes along the field on the focus's surfaces (paper 3.5,
//! fig. 6): u projected onto the axis-aligned plane closest to the tangent
//! plane (the surface's own tangent plane is noisy at small scales), stripes
//! along the projection, from the sample's 3-D position so they stay on the
//! anatomy as the camera moves; their colour, fixed or ramped by the angle
//! between u and the surface or by |u|.
//! CPU twin: DeformationMath.h.

// Width of a stripe (and of the gap after it), physical units.
uniform float dc_stripeWidth;
// 0: dc_stripeColor, 1: ramp by angle, 2: ramp by |u|.
uniform int dc_stripeColoring;
uniform vec3 dc_stripeColor;
// |u| at the top of the magnitude ramp.
uniform float dc_stripeMagnitudeMaximum;

// The axis (0, 1, 2) of the axis-aligned plane closest to the plane normal
// to @a normal: the axis along which the normal is largest.
int closestAxisPlane(vec3 normal)
{
  vec3 size = abs(normal);
  return size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
}

// In that plane, the unit vector across the projection of @a displacement;
// zero where the projection vanishes (u along the axis), which has no stripes.
vec3 stripeAcross(vec3 displacement, int axis)
{
  vec3 axisVector = vec3(axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0);
  vec3 across = cross(axisVector, displacement);
  float size = length(across);
  return size > 0.0 ? across / size : vec3(0.0);
}

// How much of a stripe covers @a physical, 0 in a gap to 1 on a stripe,
// with edges a tenth of a stripe wide so that steps do not alias.
float stripeCoverage(vec3 across, vec3 physical, float width)
{
  if (across == vec3(0.0))
  {
    return 0.0;
  }
  float phase = fract(dot(physical, across) / (2.0 * width));
  float fromCentre = 4.0 * abs(phase - 0.5);
  return 1.0 - smoothstep(0.9, 1.1, fromCentre);
}

// The angle between u and the surface over a right angle: 0 along the
// surface, 1 along its normal.
float angleToSurface(vec3 displacement, vec3 normal)
{
  float sizes = length(displacement) * length(normal);
  if (!(sizes > 0.0))
  {
    return 0.0;
  }
  float alongNormal = clamp(abs(dot(displacement, normal)) / sizes, 0.0, 1.0);
  return asin(alongNormal) / 1.5707963267948966;
}

// Paper fig. 6's ramp, blue (low) to orange (high).
vec3 blueToOrange(float t)
{
  return mix(vec3(0.15, 0.35, 1.0), vec3(1.0, 0.55, 0.05), clamp(t, 0.0, 1.0));
}

vec3 striped(vec3 color, vec3 gradient, vec3 displacement, vec3 physical)
{
  vec3 across = stripeAcross(displacement, closestAxisPlane(gradient));
  float coverage = stripeCoverage(across, physical, dc_stripeWidth);
  vec3 stripe = dc_stripeColoring == 1
    ? blueToOrange(angleToSurface(displacement, gradient))
    : (dc_stripeColoring == 2 ? blueToOrange(length(displacement) / dc_stripeMagnitudeMaximum)
                              : dc_stripeColor);
  return mix(color, stripe, coverage);
}
