//! DeformCast: B-spline kernels as ITK and elastix evaluate them: the
//! weights of one axis at a continuous grid index, for orders 1 to 3.
//! CPU twin: DeformationBSpline.h (bsplineAxisWeights,
//! bsplineClampedAxisWeights, bsplineInside).

// The support's first node along one axis and the value and derivative
// weights of its order + 1 nodes (unused entries 0).
struct AxisWeights { int start; vec4 value; vec4 derivative; };

// The support starts at floor(c - (n - 1) / 2) (ITK's
// BSplineInterpolationWeightFunction); t is c's distance past it.
AxisWeights bsplineAxisWeights(float c, int order)
{
  AxisWeights weights;
  float shifted = c - 0.5 * float(order - 1);
  float first = floor(shifted);
  weights.start = int(first);
  float t = shifted - first;
  float s = 1.0 - t;
  if (order == 3)
  {
    weights.value = vec4(s * s * s, 4.0 - 6.0 * t * t + 3.0 * t * t * t,
                      1.0 + 3.0 * t + 3.0 * t * t - 3.0 * t * t * t, t * t * t) / 6.0;
    weights.derivative = vec4(-0.5 * s * s, 1.5 * t * t - 2.0 * t, -1.5 * t * t + t + 0.5,
      0.5 * t * t);
  }
  else if (order == 2)
  {
    weights.value = vec4(0.5 * s * s, 0.75 - (t - 0.5) * (t - 0.5), 0.5 * t * t, 0.0);
    weights.derivative = vec4(-s, 1.0 - 2.0 * t, t, 0.0);
  }
  else
  {
    weights.value = vec4(s, t, 0.0, 0.0);
    weights.derivative = vec4(-1.0, 1.0, 0.0, 0.0);
  }
  return weights;
}

// Where the whole support lies on a grid of size nodes along the axis:
// [(n - 1) / 2, size - 1 - (n - 1) / 2), as elastix tests it.
bool bsplineInside(float c, int size, int order)
{
  float lower = 0.5 * float(order - 1);
  return c >= lower && c < float(size - 1) - lower;
}

// Nodes beyond the grid take the border node's coefficient (NiftyReg):
// the reads are clamped to the grid; beyond two nodes outside nothing
// changes, so c is brought within [-2, size + 1] first.
AxisWeights bsplineClampedAxisWeights(float c, int size, int order)
{
  return bsplineAxisWeights(clamp(c, -2.0, float(size) + 1.0), order);
}
