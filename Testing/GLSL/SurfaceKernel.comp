// The GPU's stripe and lighting functions at every voxel centre of the
// field, through the same Shaders/ functions the ray caster calls (composed
// before this kernel), with the magnitude focus's gradient as the normal,
// the voxel index as the position and fixed stripe and light settings
// (TestGLSLSurfaces holds the CPU twins to them): the closest axis plane,
// the stripe coverage, the angle to the surface and the lit green channel.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(std430, binding = 0) buffer Results
{
  float results[];
};

void main()
{
  uvec3 voxel = gl_GlobalInvocationID;
  uvec3 dimensions = uvec3(dc_fieldDimensions);
  if (any(greaterThanEqual(voxel, dimensions)))
  {
    return;
  }
  vec3 fieldTexture = (vec3(voxel) + 0.5) / dc_fieldDimensions;
  vec3 normal = focusMeasureGradient(fieldTexture);
  vec3 displacement = sampleDisplacement(fieldTexture);
  int axis = closestAxisPlane(normal);
  float coverage = stripeCoverage(stripeAcross(displacement, axis), vec3(voxel), 2.5);
  vec3 shaded = phong(vec3(0.2, 0.5, 0.9), normalize(normal), normalize(vec3(0.48, 0.6, 0.64)),
    vec3(0.0, 0.0, 1.0), vec4(0.3, 0.7, 0.5, 20.0), vec3(1.0));
  uint index = voxel.x + dimensions.x * (voxel.y + dimensions.y * voxel.z);
  results[4u * index] = float(axis);
  results[4u * index + 1u] = coverage;
  results[4u * index + 2u] = angleToSurface(displacement, normal);
  results[4u * index + 3u] = shaded.g;
}
