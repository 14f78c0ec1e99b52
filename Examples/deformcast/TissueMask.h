// deformcast render --mask FILE | --mask-threshold V: limits what the rays
// draw to tissue. A B-spline registration is free outside the head and puts
// large growth and folds in the background (SPEC "Real data"); they are
// real, and shown by default, but they hide the brain. The mask is VTK's own
// binary mask on the scalar's grid: samples outside it are skipped, focus and
// contours alike (the background has no anatomy to contour).
#ifndef DeformCastTissueMask_h
#define DeformCastTissueMask_h

#include "CommandLine.h"

class vtkDeformationVolumeMapper;

namespace deformcast
{
/// --mask, --mask-threshold.
std::vector<OptionSpec> MaskSpecs();

/**
 * Sets the mask on @a mapper when an option asks for one: tissue where the
 * mask file is nonzero, or where @a scalar >= V. UsageError without a
 * scalar, for a mask file on another grid, or where the field's box reaches
 * beyond the scalar's (the mask lies on the scalar's grid).
 */
void ApplyMask(const ParsedOptions& options, vtkImageData* scalar, vtkImageData* field,
  vtkDeformationVolumeMapper* mapper);
}

#endif
