/**
 * @file DeformationUnitScaleDifferences.h
 * @brief vtkDeformationMeasures' central differences at h = 1, the default
 * and the case that has to keep up with memory bandwidth: vectorised along
 * every grid row, faces included (private to the module).
 */
#ifndef DeformationUnitScaleDifferences_h
#define DeformationUnitScaleDifferences_h

class vtkDataArray;

namespace deformcast
{
class MeasureWriter;
class ProgressReporter;
struct Grid;

/// The measures of every voxel from central differences at h = 1.
void ComputeUnitScaleDifferences(vtkDataArray* displacement, const Grid& grid,
  const MeasureWriter& writer, ProgressReporter& progress);
}

#endif
