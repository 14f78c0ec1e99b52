//! DeformCast: a cubic B-spline's displacement and its derivatives along the
//! grid axes from its coefficient texture by the GPU's trilinear filtering
//! (Sigg & Hadwiger, GPU Gems 2, ch. 20): each pair of nodes along an axis
//! whose weights share a sign is one linear read between them, so each of
//! u and its three derivatives is 8 reads instead of 64. Exact where the
//! filtering weights are; GPUs that keep 8 bits of them (NVIDIA, AMD) err
//! by up to 1/512 of a node's weight.
//! requires: bspline_weights.glsl
//! CPU twin: DeformationBSpline.h (bsplineSample, which it equals in exact arithmetic).

uniform sampler3D dc_bsplineCoefficients;

// The two reads of one axis: their weights (x, y) and texture coordinates
// (z, w), nodes start, start + 1 folded into the first and start + 2,
// start + 3 into the second.
vec4 bsplineFilteredPair(int start, vec4 weights, float size)
{
  float first = weights.x + weights.y;
  float second = weights.z + weights.w;
  return vec4(first, second, (float(start) + weights.y / first + 0.5) / size,
    (float(start) + 2.0 + weights.w / second + 0.5) / size);
}

vec3 bsplineFilteredSum(vec4 alongX, vec4 alongY, vec4 alongZ)
{
  vec3 sum = vec3(0.0);
  for (int k = 0; k < 2; ++k)
  {
    for (int j = 0; j < 2; ++j)
    {
      for (int i = 0; i < 2; ++i)
      {
        vec3 position = vec3(alongX[2 + i], alongY[2 + j], alongZ[2 + k]);
        sum += alongX[i] * alongY[j] * alongZ[k] *
          texture(dc_bsplineCoefficients, position).rgb;
      }
    }
  }
  return sum;
}

// Cubic only (order is 3): the mapper reads lower orders node by node.
void bsplineSample(AxisWeights weights[3], ivec3 size, int order, out vec3 displacement,
  out mat3 indexGradient)
{
  vec3 nodes = vec3(size);
  vec4 valueX = bsplineFilteredPair(weights[0].start, weights[0].value, nodes.x);
  vec4 valueY = bsplineFilteredPair(weights[1].start, weights[1].value, nodes.y);
  vec4 valueZ = bsplineFilteredPair(weights[2].start, weights[2].value, nodes.z);
  displacement = bsplineFilteredSum(valueX, valueY, valueZ);
  indexGradient[0] = bsplineFilteredSum(
    bsplineFilteredPair(weights[0].start, weights[0].derivative, nodes.x), valueY, valueZ);
  indexGradient[1] = bsplineFilteredSum(
    valueX, bsplineFilteredPair(weights[1].start, weights[1].derivative, nodes.y), valueZ);
  indexGradient[2] = bsplineFilteredSum(
    valueX, valueY, bsplineFilteredPair(weights[2].start, weights[2].derivative, nodes.z));
}
