#include "OutputSequence.h"

#include "ProgressBar.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace deformcast
{
namespace
{
constexpr int LargestFrameCount = 3600;

std::string ShellQuoted(const std::string& text)
{
  std::string quoted = "'";
  for (char c : text)
  {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

/// The first line @a command prints, or empty when it cannot run.
std::string FirstLine(const std::string& command)
{
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe)
  {
    return std::string();
  }
  char line[256] = { 0 };
  const bool read = std::fgets(line, sizeof(line), pipe) != nullptr;
  const int status = pclose(pipe);
  return read && status == 0 ? std::string(line) : std::string();
}

// Probed by what they print: a program named convert need not be ImageMagick.
bool HasFfmpeg()
{
  return FirstLine("ffmpeg -version").rfind("ffmpeg version", 0) == 0;
}

bool HasImageMagick()
{
  return FirstLine("convert -version").find("Version: ImageMagick") != std::string::npos;
}

bool EndsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

int GetFrameCount(const ParsedOptions& options, const std::string& name, int lowest)
{
  const double value = options.GetNumber(name, 0.0);
  if (value != std::floor(value) || value < lowest || value > LargestFrameCount)
  {
    throw UsageError("render: option " + name + " needs a whole N in [" + std::to_string(lowest) +
      ", " + std::to_string(LargestFrameCount) + "], not '" + options.Get(name) + "'");
  }
  return static_cast<int>(value);
}

std::string FrameStem(const std::string& output)
{
  return EndsWith(output, ".png") ? output.substr(0, output.size() - 4) : output;
}

size_t FrameDigits(int frames)
{
  return std::max<size_t>(3, std::to_string(frames - 1).size());
}

void WritePng(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw UsageError("render: '" + path + "': cannot write the image");
  }
}
}

std::vector<OptionSpec> SequenceSpecs()
{
  return {
    { "--orbit", "N",
      "write N frames OUT_000.png... around the volume, 360/N degrees apart about the view up "
      "(default off)" },
    { "--morph-frames", "N",
      "write N >= 2 frames OUT_000.png... of the morph from t = 0 to --morph T (default 1); "
      "needs --scalar or --preset knee (default off)" },
    { "--animation", "FILE.gif|FILE.mp4",
      "also make the frames an animation: GIF with ImageMagick's convert or ffmpeg, MP4 with "
      "ffmpeg, found on PATH when it runs (default none)" },
    { "--fps", "F", "frames per second of the animation, in [1, 100] (default 12)" },
  };
}

OutputSequence OutputSequence::Parse(const ParsedOptions& options, bool hasScalar)
{
  OutputSequence sequence;
  if (options.Has("--orbit") && options.Has("--morph-frames"))
  {
    throw UsageError("render: give --orbit N or --morph-frames N, not both");
  }
  if (options.Has("--orbit"))
  {
    sequence.OrbitFrames = GetFrameCount(options, "--orbit", 1);
  }
  if (options.Has("--morph-frames"))
  {
    sequence.MorphFrames = GetFrameCount(options, "--morph-frames", 2);
    if (!hasScalar)
    {
      throw UsageError("render: option --morph-frames needs a scalar (--scalar FILE or --preset "
                       "knee): the morph moves the anatomy");
    }
    sequence.MorphEnd = options.GetNumber("--morph", 1.0);
  }
  sequence.FramesPerSecond = options.GetNumber("--fps", 12.0);
  if (!(sequence.FramesPerSecond >= 1.0 && sequence.FramesPerSecond <= 100.0))
  {
    throw UsageError(
      "render: option --fps needs F in [1, 100], not '" + options.Get("--fps") + "'");
  }
  if (!options.Has("--animation"))
  {
    return sequence;
  }
  sequence.Animation = options.Get("--animation");
  if (sequence.OrbitFrames == 0 && sequence.MorphFrames == 0)
  {
    throw UsageError("render: option --animation needs --orbit N or --morph-frames N");
  }
  const bool gif = EndsWith(sequence.Animation, ".gif");
  if (!gif && !EndsWith(sequence.Animation, ".mp4"))
  {
    throw UsageError("render: '" + sequence.Animation + "': unknown extension (.gif or .mp4)");
  }
  if (gif && HasImageMagick())
  {
    sequence.AnimationCommand = "convert";
  }
  else if (HasFfmpeg())
  {
    sequence.AnimationCommand = "ffmpeg";
  }
  else
  {
    throw UsageError("render: '" + sequence.Animation + "': " +
      (gif ? "an animated GIF needs ImageMagick's convert or ffmpeg" : "an MP4 needs ffmpeg") +
      " on PATH, and none was found (apt-get install " + (gif ? "imagemagick" : "ffmpeg") + ")");
  }
  return sequence;
}

std::string OutputSequence::FrameName(const std::string& output, int frame, int frames)
{
  std::string number = std::to_string(frame);
  number.insert(0, FrameDigits(frames) - std::min(FrameDigits(frames), number.size()), '0');
  return FrameStem(output) + "_" + number + ".png";
}

std::vector<std::string> OutputSequence::Write(const std::string& output, vtkRenderWindow* window,
  vtkRenderer* renderer, vtkDeformationVolumeProperty* property) const
{
  const int frames = this->OrbitFrames > 0 ? this->OrbitFrames : this->MorphFrames;
  if (frames == 0)
  {
    WritePng(window, output);
    return { output };
  }
  std::vector<std::string> written;
  {
    ProgressBar progress("frames");
    progress.SetFraction(0.0);
    for (int frame = 0; frame < frames; ++frame)
    {
      if (this->OrbitFrames > 0 && frame > 0)
      {
        renderer->GetActiveCamera()->Azimuth(360.0 / frames);
        renderer->ResetCameraClippingRange();
      }
      if (this->MorphFrames > 0)
      {
        property->SetMorph(this->MorphEnd * frame / (frames - 1));
      }
      if (frame > 0 || this->MorphFrames > 0)
      {
        window->Render();
      }
      written.push_back(FrameName(output, frame, frames));
      WritePng(window, written.back());
      progress.SetFraction(static_cast<double>(frame + 1) / frames);
    }
  }
  if (this->Animation.empty())
  {
    return written;
  }
  std::ostringstream command;
  if (this->AnimationCommand == "convert")
  {
    command << "convert -delay " << 100.0 / this->FramesPerSecond << " -loop 0";
    for (const std::string& frame : written)
    {
      command << " " << ShellQuoted(frame);
    }
    command << " " << ShellQuoted(this->Animation);
  }
  else
  {
    // yuv420p (what players expect) needs even sizes.
    const std::string printfPattern =
      FrameStem(output) + "_%0" + std::to_string(FrameDigits(frames)) + "d.png";
    command << "ffmpeg -y -loglevel error -framerate " << this->FramesPerSecond << " -i "
            << ShellQuoted(printfPattern);
    if (EndsWith(this->Animation, ".mp4"))
    {
      command << " -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2'";
    }
    command << " " << ShellQuoted(this->Animation);
  }
  {
    ProgressBar progress("animation");
    if (std::system((command.str() + " > /dev/null 2>&1").c_str()) != 0)
    {
      throw UsageError("render: '" + this->Animation + "': " + this->AnimationCommand +
        " could not make the animation (the frames are written)");
    }
  }
  written.push_back(this->Animation);
  return written;
}
}
