//! DeformCast: a linear + B-spline transform chain evaluated exactly at a
//! point: T(x) = L_post(y + b(y)), y = L_pre(x), b the B-spline of the
//! coefficient texture, so u = T(x) - x and
//! du/dx = M_post M_pre - I + M_post (db/dc) (dc/dx).
//! requires: bspline_weights.glsl
//! CPU twin: vtkDeformationBSplineChain (ChainDisplacement, ChainDisplacementGradient).

// Nodes per axis (whole numbers, exact in float).
uniform vec3 dc_bsplineSize;
uniform int dc_bsplineOrder;
// 1: nodes beyond the grid take the border's coefficient (NiftyReg);
// 0: b is 0 wherever the support leaves the grid (ITK, elastix).
uniform int dc_bsplineClamp;
// The field's texture coordinate to the continuous grid index c of L_pre(x).
uniform mat4 dc_fieldTextureToBSplineIndex;
// dc/dx: the grid's physical-to-index map times M_post's predecessor M_pre.
uniform mat3 dc_bsplineIndexPerPhysical;
uniform mat3 dc_bsplinePostMatrix;
// The linear pieces' share of du/dx (M_post M_pre - I) and of u (affine in
// the field's texture coordinate), composed in double on the CPU.
uniform mat3 dc_bsplineLinearGradient;
uniform mat4 dc_bsplineLinearDisplacement;

void bsplineSample(AxisWeights weights[3], ivec3 size, int order, out vec3 displacement,
  out mat3 indexGradient);

// b and db/dc at continuous index c: zero outside the support's grid.
void bsplineAt(vec3 c, out vec3 displacement, out mat3 indexGradient)
{
  displacement = vec3(0.0);
  indexGradient = mat3(0.0);
  ivec3 size = ivec3(dc_bsplineSize);
  AxisWeights weights[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    if (dc_bsplineClamp != 0)
    {
      weights[axis] = bsplineClampedAxisWeights(c[axis], size[axis], dc_bsplineOrder);
    }
    else if (bsplineInside(c[axis], size[axis], dc_bsplineOrder))
    {
      weights[axis] = bsplineAxisWeights(c[axis], dc_bsplineOrder);
    }
    else
    {
      return;
    }
  }
  bsplineSample(weights, size, dc_bsplineOrder, displacement, indexGradient);
}

vec3 chainDisplacement(vec3 fieldTexture)
{
  vec3 b;
  mat3 indexGradient;
  bsplineAt((dc_fieldTextureToBSplineIndex * vec4(fieldTexture, 1.0)).xyz, b, indexGradient);
  return (dc_bsplineLinearDisplacement * vec4(fieldTexture, 1.0)).xyz + dc_bsplinePostMatrix * b;
}

mat3 chainDisplacementGradient(vec3 fieldTexture)
{
  vec3 b;
  mat3 indexGradient;
  bsplineAt((dc_fieldTextureToBSplineIndex * vec4(fieldTexture, 1.0)).xyz, b, indexGradient);
  return dc_bsplineLinearGradient +
    dc_bsplinePostMatrix * indexGradient * dc_bsplineIndexPerPhysical;
}
