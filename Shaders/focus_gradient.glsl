//! DeformCast: the gradient of the focus's domain value (|g|, or |u| for the
//! magnitude focus) in physical coordinates, by central differences one
//! field voxel either way: the normal of the focus's surfaces.
//! requires: field_texture.glsl

float focusMeasure(vec3 fieldTexture);

vec3 focusMeasureGradient(vec3 fieldTexture)
{
  vec3 texel = dc_fieldTexelSize;
  vec3 dx = vec3(texel.x, 0.0, 0.0);
  vec3 dy = vec3(0.0, texel.y, 0.0);
  vec3 dz = vec3(0.0, 0.0, texel.z);
  vec3 indexGradient = 0.5 *
    vec3(focusMeasure(fieldTexture + dx) - focusMeasure(fieldTexture - dx),
      focusMeasure(fieldTexture + dy) - focusMeasure(fieldTexture - dy),
      focusMeasure(fieldTexture + dz) - focusMeasure(fieldTexture - dz));
  // A row vector: df/dx = df/di di/dx.
  return indexGradient * dc_physicalToIndex;
}
