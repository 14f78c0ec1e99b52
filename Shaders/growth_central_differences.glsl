//! DeformCast: growth from central differences at scale h, sampled live.
//! requires: growth.glsl displacement_gradient.glsl field_texture.glsl
//! CPU twin: vtkDeformationMeasures (CENTRAL_DIFFERENCES).

// Sample spacing h in voxels; changing it uploads nothing.
uniform float dc_scale;

// Each sample stays inside the grid; the difference is divided by the
// distance actually spanned (exactly 2h in the interior), as the CPU filter
// does at boundaries.
vec3 indexDerivative(vec3 fieldTexture, vec3 axis)
{
  float voxels = dot(dc_fieldDimensions, axis);
  float texel = dot(dc_fieldTexelSize, axis);
  float position = dot(fieldTexture, axis) * voxels - 0.5;
  float forward = clamp(voxels - 1.0 - position, 0.0, dc_scale);
  float backward = clamp(position, 0.0, dc_scale);
  vec3 plus = sampleDisplacement(fieldTexture + axis * (forward * texel));
  vec3 minus = sampleDisplacement(fieldTexture - axis * (backward * texel));
  return centralDifference(plus, minus, forward + backward);
}

mat3 displacementGradientCentral(vec3 fieldTexture)
{
  mat3 indexGradient = mat3(indexDerivative(fieldTexture, vec3(1.0, 0.0, 0.0)),
    indexDerivative(fieldTexture, vec3(0.0, 1.0, 0.0)),
    indexDerivative(fieldTexture, vec3(0.0, 0.0, 1.0)));
  return physicalGradient(indexGradient, dc_physicalToIndex);
}

float sampleGrowth(vec3 fieldTexture, out bool folded)
{
  float d = determinantMinusOne(displacementGradientCentral(fieldTexture));
  folded = isFolded(d);
  return growthFromDeterminantMinusOne(d);
}
