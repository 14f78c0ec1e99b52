// The chain at each point, through the same Shaders/ functions the ray
// caster calls (composed before this kernel): u, then du/dx column by column.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(std430, binding = 0) buffer Results
{
  float results[];
};

layout(std430, binding = 1) buffer Points
{
  float points[];
};

uniform int dc_harnessPointCount;

void main()
{
  uint i = gl_GlobalInvocationID.x;
  if (gl_GlobalInvocationID.y > 0u || gl_GlobalInvocationID.z > 0u ||
    i >= uint(dc_harnessPointCount))
  {
    return;
  }
  vec3 fieldTexture = vec3(points[3u * i], points[3u * i + 1u], points[3u * i + 2u]);
  vec3 u = chainDisplacement(fieldTexture);
  mat3 gradient = chainDisplacementGradient(fieldTexture);
  for (int k = 0; k < 3; ++k)
  {
    results[12u * i + uint(k)] = u[k];
    for (int row = 0; row < 3; ++row)
    {
      results[12u * i + 3u + uint(3 * k + row)] = gradient[k][row];
    }
  }
}
