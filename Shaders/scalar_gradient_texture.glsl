//! DeformCast: the normalised scalar and its gradient in physical coordinates
//! from one RGBA texture on the scalar's grid, computed on the CPU once per
//! scalar and context range (the rule of scalar_gradient.glsl at the
//! voxels), so that contours, the overlay and their lighting read one texel
//! at each position instead of seven.
//! requires: scalar_texture.glsl
//! CPU twin: DeformationMath.h (scalarGradient), vtkDeformationScalarGradient.

// R: s normalised to the context's range; GBA: grad s.
uniform sampler3D dc_scalarGradient;

vec4 scalarAndGradient(vec3 scalarTexture)
{
  return texture(dc_scalarGradient, scalarTexture);
}
