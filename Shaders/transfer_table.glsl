//! DeformCast: a user opacity transfer function as a 1-row table texture.
//! CPU twin: vtkDeformationTransferTable (CanBeNonZero reads it alike).

// Linear between texel centres, which cover [domain.x, domain.y], clamped
// beyond: two texel fetches and a mix, cheaper on llvmpipe than one
// filtered fetch (BenchmarkRendering), and what the filter gives.
float lookUpOpacity(sampler2D table, vec2 domain, float value)
{
  int last = textureSize(table, 0).x - 1;
  float position = clamp((value - domain.x) / (domain.y - domain.x), 0.0, 1.0) * float(last);
  int below = min(int(position), last - 1);
  float low = texelFetch(table, ivec2(below, 0), 0).r;
  float high = texelFetch(table, ivec2(below + 1, 0), 0).r;
  return mix(low, high, position - float(below));
}
