//! DeformCast: the digital fold criterion (Liu et al., IJCV 2024): a fold
//! is a voxel that any of ten finite-difference stencils folds, computed on
//! the CPU (vtkDeformationDigitalFolds) and read from a mask, 1 where
//! folded: a position is folded in the cells of those voxels, where the
//! interpolated mask reads at least 1/2. Central differences cannot see a
//! voxel that moves against both its neighbours; these stencils can.
//! Non-finite input stays flagged wherever the focus meets it.

uniform sampler3D dc_digitalFolds;

bool foldedByCriterion(vec3 fieldTexture, bool centralFolded, bool nonFinite)
{
  return nonFinite || texture(dc_digitalFolds, fieldTexture).r >= 0.5;
}
