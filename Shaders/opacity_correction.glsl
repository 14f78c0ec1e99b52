//! DeformCast: opacity per unit length to opacity per ray step, as VTK
//! corrects its own transfer functions, so images do not change with the
//! sample distance.

// One over the property's OpacityUnitDistance.
uniform float dc_inverseOpacityUnitDistance;

float opacityPerStep(float opacityPerUnit)
{
  return 1.0 -
    pow(1.0 - clamp(opacityPerUnit, 0.0, 1.0), in_sampleDistance * dc_inverseOpacityUnitDistance);
}
