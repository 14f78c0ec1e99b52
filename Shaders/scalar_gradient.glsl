//! DeformCast: the gradient of the normalised scalar in physical coordinates.
//! requires: scalar_texture.glsl displacement_gradient.glsl
//! CPU twin: vtkDeformationContourness (the measures' rule at scale 1).

// One voxel either way, clamped into the grid and divided by the distance
// actually spanned, as the CPU filter does at boundaries.
float scalarIndexDerivative(vec3 scalarTexture, vec3 axis, vec3 voxels)
{
  float count = dot(voxels, axis);
  float position = dot(scalarTexture, axis) * count - 0.5;
  float forward = clamp(count - 1.0 - position, 0.0, 1.0);
  float backward = clamp(position, 0.0, 1.0);
  float plus = sampleScalar(scalarTexture + axis * (forward / count));
  float minus = sampleScalar(scalarTexture - axis * (backward / count));
  return centralDifference(vec3(plus), vec3(minus), forward + backward).x;
}

vec3 scalarGradient(vec3 scalarTexture)
{
  vec3 voxels = vec3(textureSize(in_volume[0], 0));
  // Texture coordinates are index / N: scaling the rows of VTK's map by N
  // gives the scalar grid's physical-to-index matrix.
  mat3 toTexture = mat3(ip_inverseTextureDataAdjusted);
  mat3 physicalToIndex = mat3(toTexture[0] * voxels, toTexture[1] * voxels, toTexture[2] * voxels);
  // The scalar in every component lets the displacement's rule serve
  // unchanged (as on the CPU): row 0 of the result is grad s.
  mat3 indexGradient = mat3(vec3(scalarIndexDerivative(scalarTexture, vec3(1.0, 0.0, 0.0), voxels)),
    vec3(scalarIndexDerivative(scalarTexture, vec3(0.0, 1.0, 0.0), voxels)),
    vec3(scalarIndexDerivative(scalarTexture, vec3(0.0, 0.0, 1.0), voxels)));
  mat3 gradientRows = physicalGradient(indexGradient, physicalToIndex);
  return vec3(gradientRows[0][0], gradientRows[1][0], gradientRows[2][0]);
}

// s and grad s at one position (scalar_gradient_texture.glsl reads both
// with one fetch).
vec4 scalarAndGradient(vec3 scalarTexture)
{
  return vec4(sampleScalar(scalarTexture), scalarGradient(scalarTexture));
}
