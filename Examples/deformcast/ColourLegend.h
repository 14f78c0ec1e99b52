// deformcast render --legend: a colour bar of the focus as it shows on the
// image: shrinkage and growth colours over g in [-1, 1] (or the magnitude
// colour over |u|), faded where the opacity ramp makes them faint, and a
// note on the fold colour.
#ifndef DeformCastColourLegend_h
#define DeformCastColourLegend_h

#include "CommandLine.h"

class vtkDeformationVolumeProperty;
class vtkRenderer;

namespace deformcast
{
/// --legend.
std::vector<OptionSpec> LegendSpecs();

/**
 * Adds the colour bar when --legend is given, in a strip of its own at the
 * right of @a renderer's window (which must hold @a renderer); @a renderer
 * keeps the rest. Call it before the camera is reset. @a largestMagnitude
 * is the field's largest |u| (the scale of the magnitude focus).
 */
void AddLegend(const ParsedOptions& options, vtkDeformationVolumeProperty* property,
  double largestMagnitude, vtkRenderer* renderer);
}

#endif
