//! DeformCast: the direction from a sample towards the viewer, which the
//! contours' e and the lighting's highlight both follow.
//! CPU twin: DeformationMath.h.

uniform int dc_parallelProjection;

// VTK's camera position in the volume's dataset frame. VTK releases keep it
// in different names: vtkDeformationRaycasterInterface::Complete() defines
// this function at the end of the finished shader from the one it holds.
vec3 eyePositionInDataset();

// Unit vector from the sample towards a perspective camera; zero at the
// camera itself, where no direction exists.
vec3 directionTowardsCamera(vec3 samplePosition, vec3 cameraPosition)
{
  vec3 offset = cameraPosition - samplePosition;
  float distance = length(offset);
  return distance > 0.0 ? offset / distance : vec3(0.0);
}

// Per sample, so that a perspective camera sees each sample along its own
// line of sight.
vec3 towardsCamera(vec3 physical)
{
  return dc_parallelProjection != 0 ? -computeRayDirection()
                                    : directionTowardsCamera(physical, eyePositionInDataset());
}
