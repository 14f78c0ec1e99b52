// deformcast render's camera: a named view in the patient frame, azimuth,
// elevation, zoom and parallel projection.
#ifndef DeformCastCameraOptions_h
#define DeformCastCameraOptions_h

#include "CommandLine.h"

class vtkRenderer;

namespace deformcast
{
/// --view, --azimuth, --elevation, --zoom, --parallel.
std::vector<OptionSpec> CameraSpecs();

/**
 * Points @a renderer's camera at its volume as the options say. The named
 * views look along the patient (LPS) axes of the data's physical frame,
 * radiologically: axial from the feet (anterior up, the patient's left on
 * the image's right), coronal from the front (superior up, left on the
 * right), sagittal from the patient's left (superior up, anterior on the
 * left). Without --view the camera looks from +z, or from the front for a
 * scene that stands along z (@a standsAlongZ, the knee), turned by the
 * default azimuth 30 and elevation 20; with --view those default to 0.
 */
void ApplyCamera(const ParsedOptions& options, vtkRenderer* renderer, bool standsAlongZ);
}

#endif
