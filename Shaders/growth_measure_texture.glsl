//! DeformView: growth read from a measure texture (Gaussian derivatives,
//! computed once per sigma by vtkDeformationMeasures on the field's grid).
//! requires: field_texture.glsl

// R: growth, G: fold mask.
uniform sampler3D dv_measures;

float sampleGrowth(vec3 fieldTexture, out bool folded)
{
  vec2 measures = texture(dv_measures, fieldTexture).rg;
  folded = !(measures.g < 0.5);
  return measures.r;
}
