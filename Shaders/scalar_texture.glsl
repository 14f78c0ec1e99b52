//! DeformCast: the scalar (context) volume read from VTK's own texture at
//! any physical point, not only at the ray position, so that the morph can
//! move where the context is sampled. Contours, overlay and morph all read
//! the scalar through these functions.

// VTK's dataset-to-texture map of its volume (for point data grid point i of
// N lands on the texel centre (i + 0.5) / N). VTK binds only the current
// brick of a partitioned volume: DeformCast samples volumes of one brick.
vec3 scalarTextureCoordinate(vec3 physical)
{
  return (ip_inverseTextureDataAdjusted * vec4(physical, 1.0)).xyz;
}

// Between the outermost texel centres; outside, the scalar is undefined.
bool insideScalar(vec3 scalarTexture)
{
  // A thousandth of a texel of round-off is let in: reads there clamp to
  // the outermost texel anyway. In texels, multiplied, not divided: a
  // software rasteriser would divide at every step.
  vec3 size = vec3(textureSize(in_volume[0], 0));
  vec3 texel = scalarTexture * size;
  return all(greaterThanEqual(texel, vec3(0.499))) && all(lessThanEqual(texel, size - 0.499));
}

// VTK's scale and bias normalise the texel to the range of the volume VTK
// uploads, a piece's own when distributed; this affine map (scale, offset)
// takes that to the context's range (vtkDeformationVolumeMapper's
// ScalarContextRange), (1, 0) when that is the volume's own.
uniform vec2 dc_scalarRenormalisation;

// The first component normalised to the context's range, (value - minimum)
// / (maximum - minimum), as vtkDeformationContourness normalises s.
float sampleScalar(vec3 scalarTexture)
{
  float uploaded =
    texture(in_volume[0], scalarTexture).r * in_volume_scale[0].r + in_volume_bias[0].r;
  return uploaded * dc_scalarRenormalisation.x + dc_scalarRenormalisation.y;
}
