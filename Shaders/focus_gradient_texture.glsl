//! DeformCast: the gradient of the focus's |g| in physical coordinates, read
//! with det J - 1 from the measure texture's other three channels: computed
//! on the CPU at the voxels as focus_gradient.glsl's differences find it
//! there, and interpolated like the measure, so a sample's normal costs no
//! fetch beyond its growth's.
//! requires: growth_measure_texture.glsl
//! CPU twin: vtkDeformationGrowthMeasure.cxx (FocusMeasureGradient).

vec3 focusMeasureGradient(vec3 fieldTexture)
{
  return texture(dc_measures, fieldTexture).gba;
}
