// Soak: renders FRAMES frames (1000) of the focus with a scalar volume as
// context, changing a parameter every frame (h, sigma and the derivative
// method, the growth threshold, the morph t, the focus measure, static and
// dynamic context and smear on and off) and swapping the field for another
// (fig. 2's, scaled) every 100 frames, and prints host RSS and GL texture memory every 100
// frames. The bound: RSS after frame 1000 within 16 MiB of RSS after frame
// 300. The first 300 frames build the shader variants the schedule reaches,
// each kept in VTK's shader cache (some 60 MiB on llvmpipe); after them RSS
// is flat. The exit status is 1 when the bound is exceeded.
// Not a timed test, a program:
//   xvfb-run -a build/bin/SoakRender [FRAMES] [SIZE]
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkDeformationGPUMemory.h"
#include "vtkDeformationMeasures.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
constexpr double RssBoundMiB = 16.0;
constexpr int WarmUpFrames = 300;

double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (4096.0 / (1024.0 * 1024.0));
}

/// Free texture memory the driver reports, in MiB; -1 where it reports none.
double FreeTextureMiB(vtkRenderWindow* window)
{
  const vtkIdType bytes =
    vtkDeformationGPUMemory::ReportedFree(vtkOpenGLRenderWindow::SafeDownCast(window));
  return bytes == vtkDeformationGPUMemory::Unknown ? -1.0 : bytes / (1024.0 * 1024.0);
}

/// Paper fig. 2's field times @a factor: a new image each, as a reader makes them.
vtkSmartPointer<vtkImageData> Field(double factor)
{
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset("fig2");
  source->Update();
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(source->GetOutput());
  vtkDataArray* u = copy->GetPointData()->GetVectors();
  for (vtkIdType i = 0; i < u->GetNumberOfValues(); ++i)
  {
    u->SetVariantValue(i, u->GetVariantValue(i).ToDouble() * factor);
  }
  return copy;
}

/// A soft ball on the fields' 64^3 grid: contours for the static context.
vtkSmartPointer<vtkImageData> Ball()
{
  auto ball = vtkSmartPointer<vtkImageData>::New();
  ball->SetDimensions(64, 64, 64);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(ball->GetNumberOfPoints());
  for (vtkIdType id = 0; id < ball->GetNumberOfPoints(); ++id)
  {
    double x[3];
    ball->GetPoint(id, x);
    const double r = std::sqrt((x[0] - 32) * (x[0] - 32) + (x[1] - 32) * (x[1] - 32) +
      (x[2] - 32) * (x[2] - 32));
    values->SetValue(id, static_cast<float>(1.0 / (1.0 + std::exp((r - 20.0) / 2.0))));
  }
  ball->GetPointData()->SetScalars(values);
  return ball;
}

/// One parameter change a frame, cycling through all of them.
void ChangeParameter(vtkDeformationVolumeProperty* property, int frame)
{
  const double phase = (frame % 10) / 10.0;
  switch (frame % 9)
  {
    case 0:
      property->SetScale(1.0 + 2.0 * phase);
      break;
    case 1:
      property->SetDerivativeMethod(frame % 18 < 9 ? vtkDeformationMeasures::GAUSSIAN
                                                   : vtkDeformationMeasures::CENTRAL_DIFFERENCES);
      property->SetSigma(0.7 + phase, 1.0, 1.3 - 0.5 * phase);
      break;
    case 2:
      property->SetGrowthOpacity(
        vtkDeformationVolumeProperty::OpacityRamp(0.02 + 0.1 * phase, 0.3, 0.8, 1.0));
      break;
    case 3:
      property->SetMorph(2.0 * phase);
      break;
    case 4:
      property->SetFocusMeasure(frame % 36 < 18 ? vtkDeformationVolumeProperty::GROWTH
                                                : vtkDeformationVolumeProperty::MAGNITUDE);
      break;
    case 5:
      property->SetStaticContext(frame % 45 < 27);
      break;
    case 6:
      property->SetOverlay(frame % 54 < 27);
      property->SetOverlayMorph(1.0 + phase);
      break;
    case 7:
      property->SetSmear(frame % 63 < 36);
      property->SetSmearLength(1.0 + 2.0 * phase);
      break;
    default:
      property->SetReverseSemantics(frame % 72 < 36);
      break;
  }
}
}

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int size = argc > 2 ? std::atoi(argv[2]) : 96;
  std::vector<vtkSmartPointer<vtkImageData>> fields = { Field(1.0), Field(-0.6), Field(0.4) };

  vtkNew<vtkDeformationVolumeMapper> mapper;
  mapper->SetInputData(Ball());
  mapper->SetFieldInputData(fields[0]);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->GetProperty()->SetInterpolationTypeToLinear();
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  // VTK's own report of the context, whatever loader (GLEW, glad) it uses.
  const std::string capabilities =
    vtkOpenGLRenderWindow::SafeDownCast(window)->ReportCapabilities();
  const std::string label = "OpenGL renderer string:";
  const size_t line = capabilities.find(label);
  const size_t name = capabilities.find_first_not_of(' ', line + label.size());
  std::printf("GL: %s\n",
    line == std::string::npos
      ? "unknown"
      : capabilities.substr(name, capabilities.find('\n', name) - name).c_str());
  std::printf("%6s %9s %16s %8s %8s %8s\n", "frame", "RSS MiB", "free tex MiB", "shaders",
    "uploads", "measures");
  double rssAfterWarmUp = 0.0, rss = 0.0;
  for (int frame = 1; frame <= frames; ++frame)
  {
    if (frame % 100 == 0)
    {
      mapper->SetFieldInputData(fields[(frame / 100) % fields.size()]);
    }
    ChangeParameter(mapper->GetDeformationProperty(), frame);
    renderer->GetActiveCamera()->Azimuth(3.0);
    window->Render();
    if (frame == 1 || frame % 100 == 0)
    {
      rss = ResidentMiB();
      rssAfterWarmUp = frame == WarmUpFrames ? rss : rssAfterWarmUp;
      const double freeTexture = FreeTextureMiB(window);
      std::printf("%6d %9.1f %16s %8d %8d %8d\n", frame, rss,
        freeTexture < 0 ? "n/a" : std::to_string(freeTexture).c_str(),
        mapper->GetNumberOfShaderBuilds(), mapper->GetNumberOfFieldUploads(),
        mapper->GetNumberOfMeasureComputations());
      std::fflush(stdout);
    }
  }
  if (FreeTextureMiB(window) < 0)
  {
    std::printf("free texture memory: unknown (the driver reports neither GL_NVX_gpu_memory_info "
                "nor GL_ATI_meminfo, or is a software rasteriser, which keeps textures in host "
                "memory, inside RSS)\n");
  }
  const bool held = frames < WarmUpFrames || rss - rssAfterWarmUp <= RssBoundMiB;
  std::printf("RSS growth from frame %d to %d: %.1f MiB (bound %.0f MiB): %s\n", WarmUpFrames,
    frames, rss - rssAfterWarmUp, RssBoundMiB, held ? "held" : "EXCEEDED");
  return held ? 0 : 1;
}
