//! DeformCast: derivatives of the displacement. CPU twin: DeformationMath.h.

// Zero distance (a volume one voxel thick along that axis) has no derivative.
vec3 centralDifference(vec3 plus, vec3 minus, float distance)
{
  return distance > 0.0 ? (plus - minus) / distance : vec3(0.0);
}

// Index-space derivatives (column k = dU/di_k) to physical ones.
mat3 physicalGradient(mat3 indexGradient, mat3 physicalToIndex)
{
  return indexGradient * physicalToIndex;
}
