//! DeformCast: growth read from a measure texture of d = det J - 1,
//! computed on the CPU by vtkDeformationMeasures (central differences at
//! scale h, or Gaussian derivatives) once per field and parameter, stored as
//! float or half (DeformationHalfFloat.h).
//! requires: growth.glsl field_texture.glsl

// R: det J - 1. One channel holds both measures: growth and the fold flag
// follow from it as on the live path, only interpolated after the
// derivatives instead of before. GBA, where the focus's surfaces are lit
// or striped: the gradient of |g| (focus_gradient_texture.glsl).
uniform sampler3D dc_measures;

float sampleGrowth(vec3 fieldTexture, out bool folded)
{
  float d = texture(dc_measures, fieldTexture).r;
  folded = isFolded(d);
  return growthFromDeterminantMinusOne(d);
}
