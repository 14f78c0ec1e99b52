/**
 * @file DeformationGaussianDerivatives.h
 * @brief vtkDeformationMeasures' Gaussian derivatives with per-axis sigma,
 * computed separably one output slice at a time (private to the module).
 */
#ifndef DeformationGaussianDerivatives_h
#define DeformationGaussianDerivatives_h

class vtkDataArray;

namespace deformcast
{
class MeasureWriter;
class ProgressReporter;
struct Grid;

/// The measures of every voxel from Gaussian derivatives with @a sigma
/// (voxels, per axis), the kernels truncated at radiusFactor * sigma.
void ComputeGaussianDerivatives(vtkDataArray* displacement, const Grid& grid, const double sigma[3],
  double radiusFactor, const MeasureWriter& writer, ProgressReporter& progress);
}

#endif
