//! DeformCast: growth read from a measure texture (Gaussian derivatives,
//! computed once per sigma by vtkDeformationMeasures on the field's grid).
//! requires: field_texture.glsl

// R: growth, G: fold mask.
uniform sampler3D dc_measures;

float sampleGrowth(vec3 fieldTexture, out bool folded)
{
  vec2 measures = texture(dc_measures, fieldTexture).rg;
  folded = !(measures.g < 0.5);
  return measures.r;
}
