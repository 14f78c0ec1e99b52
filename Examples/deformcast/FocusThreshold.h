// deformcast render's focus threshold: where the growth focus starts and
// reaches full opacity. A fixed default (|g| 0.1) suits the synthetic
// scenes and a registration's background, and hides a real field whose
// growth is a few per cent (a year's atrophy): there the default follows the
// field's own largest |g| over the tissue, and a threshold that hides every
// feature says so.
#ifndef DeformCastFocusThreshold_h
#define DeformCastFocusThreshold_h

#include "CommandLine.h"

class vtkDeformationVolumeProperty;
class vtkImageData;

namespace deformcast
{
/**
 * The largest finite |g| of @a field, with @a property's derivatives
 * (central differences at its Scale, or Gaussian ones at its Sigma), over
 * the voxels where @a mask (on a grid of its own, nonzero inside) is
 * nonzero, or over every voxel without one.
 */
double LargestGrowth(
  vtkImageData* field, vtkImageData* mask, vtkDeformationVolumeProperty* property);

/**
 * Sets the growth focus's opacity ramp and interest from --threshold,
 * --threshold-full and --opacity. Without --threshold, the ramp starts at
 * 0.1, or at half the field's largest |g| over the tissue (@a mask) where
 * that is lower, and says so on stderr; a --threshold at or above the
 * largest |g| gets a warning with what to try.
 */
void ApplyFocusThreshold(const ParsedOptions& options, vtkImageData* field, vtkImageData* mask,
  vtkDeformationVolumeProperty* property);
}

#endif
