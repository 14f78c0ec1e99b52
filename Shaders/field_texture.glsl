//! DeformCast: the displacement field as a 3D texture (RGB: u in physical units).
//! CPU twin: vtkDeformationMeasures samples the same grid.

uniform sampler3D dc_field;
// Voxels per axis, to convert index offsets to texture offsets.
uniform vec3 dc_fieldDimensions;
// Their reciprocals, one texel in texture coordinates: set once, since a
// software rasteriser would divide at every step.
uniform vec3 dc_fieldTexelSize;
// The field grid's physical-to-index matrix (inverse of direction times spacing).
uniform mat3 dc_physicalToIndex;

vec3 sampleDisplacement(vec3 fieldTexture)
{
  return texture(dc_field, fieldTexture).rgb;
}

// Texel centres span [0.5, N - 0.5] in texels; outside, the field is
// undefined. Multiplied, not divided: a software rasteriser would divide
// at every step.
bool insideField(vec3 fieldTexture)
{
  vec3 texel = fieldTexture * dc_fieldDimensions;
  return all(greaterThanEqual(texel, vec3(0.5))) &&
    all(lessThanEqual(texel, dc_fieldDimensions - 0.5));
}
