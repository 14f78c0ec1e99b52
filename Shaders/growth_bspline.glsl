//! DeformCast: growth from the transform chain's exact Jacobian at the
//! sample (ANALYTIC), evaluated live from the B-spline's coefficients.
//! requires: growth.glsl bspline_chain.glsl
//! CPU twin: vtkDeformationMeasures (ANALYTIC) on the same transform.

float sampleGrowth(vec3 fieldTexture, out bool folded)
{
  float d = determinantMinusOne(chainDisplacementGradient(fieldTexture));
  folded = isFolded(d);
  return growthFromDeterminantMinusOne(d);
}
