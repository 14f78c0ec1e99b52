// deformcast render's outputs: one image, or a sequence of frames (an orbit
// around the volume, a morph from t = 0 to t1) and, when ffmpeg or
// ImageMagick is on PATH, an animated GIF or an MP4 made of them.
#ifndef DeformCastOutputSequence_h
#define DeformCastOutputSequence_h

#include "CommandLine.h"

class vtkDeformationVolumeProperty;
class vtkRenderWindow;
class vtkRenderer;

namespace deformcast
{
/// --orbit, --morph-frames, --animation, --fps.
std::vector<OptionSpec> SequenceSpecs();

/// What the sequence options ask for, checked before anything renders.
struct OutputSequence
{
  int OrbitFrames = 0; ///< 0: no orbit
  int MorphFrames = 0; ///< 0: no morph sequence
  double MorphEnd = 1.0;
  std::string Animation; ///< .gif or .mp4; empty for none
  double FramesPerSecond = 12.0;
  std::string AnimationCommand; ///< the tool that makes it, found on PATH

  /// UsageError for bad values, or an animation no tool on PATH can make.
  static OutputSequence Parse(const ParsedOptions& options, bool hasScalar);

  /// "OUT_007.png" for OUT.png.
  static std::string FrameName(const std::string& output, int frame, int frames);

  /**
   * Writes the image @a output, or the frames OUT_000.png... (the first
   * frame the camera as set, each next one orbited by 360 / N degrees, or
   * the morph's t from 0 to MorphEnd), then the animation. The window has
   * rendered once already. Returns the files written.
   */
  std::vector<std::string> Write(const std::string& output, vtkRenderWindow* window,
    vtkRenderer* renderer, vtkDeformationVolumeProperty* property) const;
};
}

#endif
