// What `render` and `slice` both read: a synthetic field by preset name, the
// anatomy (a file, or the knee's own for --preset knee) and an image size.
#ifndef DeformCastSceneInputs_h
#define DeformCastSceneInputs_h

#include "CommandLine.h"

#include "vtkSmartPointer.h" // For the images

#include <string>

class vtkImageData;

namespace deformcast
{
/// The synthetic field of preset @a preset; UsageError naming the presets
/// for an unknown one.
vtkSmartPointer<vtkImageData> LoadPresetField(
  const std::string& preset, const std::string& command);

/// The anatomy: --scalar's file (one component per voxel), else the knee's
/// for --preset knee, else null.
vtkSmartPointer<vtkImageData> LoadAnatomy(const ParsedOptions& options, const std::string& command);

/// --size W,H (each 16 to 8192), @a fallback square without it.
void ParseImageSize(
  const ParsedOptions& options, const std::string& command, int fallback, int size[2]);
}

#endif
