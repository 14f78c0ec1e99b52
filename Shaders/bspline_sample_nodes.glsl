//! DeformCast: a B-spline's displacement and its derivatives along the grid
//! axes from its coefficient texture, node by node: 64 exact reads
//! (texelFetch) over a 4 x 4 x 4 support, contracted one axis at a time.
//! Lower orders read the same support, their nodes past order + 1 weighted
//! 0: loops of constant length unroll, and cost the cubic's reads.
//! requires: bspline_weights.glsl
//! CPU twin: DeformationBSpline.h (bsplineSample).

uniform sampler3D dc_bsplineCoefficients;

// The support's nodes along one axis, clamped to the grid (a no-op inside it).
ivec4 bsplineNodes(AxisWeights weights, int size)
{
  return clamp(ivec4(weights.start) + ivec4(0, 1, 2, 3), ivec4(0), ivec4(size - 1));
}

// Column a of indexGradient: du/dc along grid axis a.
void bsplineSample(AxisWeights weights[3], ivec3 size, int order, out vec3 displacement,
  out mat3 indexGradient)
{
  ivec4 x = bsplineNodes(weights[0], size.x);
  ivec4 y = bsplineNodes(weights[1], size.y);
  ivec4 z = bsplineNodes(weights[2], size.z);
  displacement = vec3(0.0);
  indexGradient = mat3(0.0);
  for (int k = 0; k < 4; ++k)
  {
    vec3 value = vec3(0.0);
    vec3 alongX = vec3(0.0);
    vec3 alongY = vec3(0.0);
    for (int j = 0; j < 4; ++j)
    {
      vec3 rowValue = vec3(0.0);
      vec3 rowAlongX = vec3(0.0);
      for (int i = 0; i < 4; ++i)
      {
        vec3 coefficient = texelFetch(dc_bsplineCoefficients, ivec3(x[i], y[j], z[k]), 0).rgb;
        rowValue += weights[0].value[i] * coefficient;
        rowAlongX += weights[0].derivative[i] * coefficient;
      }
      value += weights[1].value[j] * rowValue;
      alongX += weights[1].value[j] * rowAlongX;
      alongY += weights[1].derivative[j] * rowValue;
    }
    displacement += weights[2].value[k] * value;
    indexGradient[0] += weights[2].value[k] * alongX;
    indexGradient[1] += weights[2].value[k] * alongY;
    indexGradient[2] += weights[2].derivative[k] * value;
  }
}
