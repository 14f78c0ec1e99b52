//! DeformCast: the displacement field as a 3D texture (RGB: u in physical units).
//! CPU twin: vtkDeformationMeasures samples the same grid.

uniform sampler3D dc_field;
// Voxels per axis, to convert index offsets to texture offsets.
uniform vec3 dc_fieldDimensions;
// The field grid's physical-to-index matrix (inverse of direction times spacing).
uniform mat3 dc_physicalToIndex;

vec3 sampleDisplacement(vec3 fieldTexture)
{
  return texture(dc_field, fieldTexture).rgb;
}

// Texel centres span [0.5 / N, 1 - 0.5 / N]; outside, the field is undefined.
bool insideField(vec3 fieldTexture)
{
  vec3 halfTexel = 0.5 / dc_fieldDimensions;
  return all(greaterThanEqual(fieldTexture, halfTexel)) &&
    all(lessThanEqual(fieldTexture, 1.0 - halfTexel));
}
