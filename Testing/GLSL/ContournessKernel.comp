// The GPU's contourness at every voxel centre of the scalar, through the
// same Shaders/ function the ray caster calls at each step (composed before
// this kernel), seen from the sample itself (no morph).
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(std430, binding = 0) buffer Results
{
  float results[];
};

void main()
{
  uvec3 voxel = gl_GlobalInvocationID;
  uvec3 dimensions = uvec3(textureSize(in_volume[0], 0));
  if (any(greaterThanEqual(voxel, dimensions)))
  {
    return;
  }
  vec3 scalarTexture = (vec3(voxel) + 0.5) / vec3(dimensions);
  vec3 physical = (inverse(ip_inverseTextureDataAdjusted) * vec4(scalarTexture, 1.0)).xyz;
  uint index = voxel.x + dimensions.x * (voxel.y + dimensions.y * voxel.z);
  vec3 gradient;
  results[index] = contournessAt(physical, physical, gradient);
}
