// The GPU's measures at every voxel centre of the field, through the same
// Shaders/ functions the ray caster calls (composed before this kernel):
// growth, det J - 1, the fold flag and |u|.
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
  bool folded;
  float g = sampleGrowth(fieldTexture, folded);
  float d = determinantMinusOne(displacementGradientCentral(fieldTexture));
  uint index = voxel.x + dimensions.x * (voxel.y + dimensions.y * voxel.z);
  results[4u * index] = g;
  results[4u * index + 1u] = d;
  results[4u * index + 2u] = folded ? 1.0 : 0.0;
  results[4u * index + 3u] = length(sampleDisplacement(fieldTexture));
}
