// BenchmarkScaleChange: the time from a change of h or sigma to the next
// finished frame on the brain's 181 x 217 x 181 grid (target
// 150 ms), per growth storage, split into compute (CPU), upload and
// frame, with the upload rate measured and what 10 GB/s (a PCIe GPU's
// upload) would make of the upload. Then a drag: Interacting on, h changed
// frame by frame (the live path), and the texture once it settles.
//
//   BenchmarkScaleChange [--size PIXELS] [--changes N] [--brain PATH]
#include "BenchmarkRenderingScenes.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
constexpr double RealGpuUploadBytesPerSecond = 10e9;

struct Scene
{
  vtkNew<vtkDeformationVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  Scene(const BenchmarkScene& scene, int size)
  {
    this->Mapper->SetFieldInputData(scene.Field);
    this->Mapper->SetInputData(scene.Scalar);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(static_cast<float>(scene.SampleDistance));
    this->Volume->SetMapper(this->Mapper);
    this->Volume->GetProperty()->SetInterpolationTypeToLinear();
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(30.0);
    this->Renderer->GetActiveCamera()->Elevation(20.0);
    this->Renderer->GetActiveCamera()->OrthogonalizeViewUp();
  }

  vtkDeformationVolumeProperty* Property() { return this->Mapper->GetDeformationProperty(); }

  double Frame() { return TimedRender(this->Window); }
};

struct Split
{
  double Total = 0.0, Compute = 0.0, Upload = 0.0;
};

/// Medians over @a changes parameter changes, each followed by one frame.
Split TimeChanges(
  Scene& scene, int changes, const std::function<void(vtkDeformationVolumeProperty*, int)>& change)
{
  std::vector<double> total, compute, upload;
  const int computedBefore = scene.Mapper->GetNumberOfMeasureComputations();
  for (int i = 0; i < changes; ++i)
  {
    const int computations = scene.Mapper->GetNumberOfMeasureComputations();
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    change(scene.Property(), i);
    scene.Window->Render();
    scene.Window->WaitForCompletion();
    timer->StopTimer();
    const bool computed = scene.Mapper->GetNumberOfMeasureComputations() > computations;
    total.push_back(timer->GetElapsedTime());
    compute.push_back(computed ? scene.Mapper->GetMeasureComputeSeconds() : 0.0);
    upload.push_back(computed ? scene.Mapper->GetMeasureUploadSeconds() : 0.0);
  }
  if (scene.Mapper->GetNumberOfMeasureComputations() - computedBefore > changes)
  {
    std::fprintf(stderr, "more computations than changes\n");
  }
  return { Median(total), Median(compute), Median(upload) };
}

/// The split, and the total with the measured upload replaced by one at
/// 10 GB/s (compute and frame as measured here).
void PrintRow(const char* name, const Split& split, double bytes)
{
  const double rate = split.Upload > 0.0 ? bytes / split.Upload / 1e9 : 0.0;
  const double projected = split.Total - split.Upload + bytes / RealGpuUploadBytesPerSecond;
  std::printf("%-36s %8.0f %8.0f %8.0f %8.0f %8.2f %12.0f\n", name, 1e3 * split.Total,
    1e3 * split.Compute, 1e3 * split.Upload, 1e3 * (split.Total - split.Compute - split.Upload),
    rate, 1e3 * projected);
}
}

int main(int argc, char* argv[])
{
  int size = 300, changes = 5;
  std::string brain = "/usr/share/mricron/templates/ch2.nii.gz";
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string name = argv[i];
    if (name == "--size")
    {
      size = std::max(64, std::atoi(argv[i + 1]));
    }
    else if (name == "--changes")
    {
      changes = std::max(1, std::atoi(argv[i + 1]));
    }
    else if (name == "--brain")
    {
      brain = argv[i + 1];
    }
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const BenchmarkScene brainScene = MakeBrainScene(brain);
  if (!brainScene.Scalar)
  {
    return 1;
  }
  const double voxels = static_cast<double>(brainScene.Field->GetNumberOfPoints());
  int dimensions[3];
  brainScene.Field->GetDimensions(dimensions);
  std::printf("brain %d x %d x %d, growth and contours, %d x %d pixels, medians of %d changes; "
              "a loaded machine (llvmpipe), so say which run a number comes from\n",
    dimensions[0], dimensions[1], dimensions[2], size, size, changes);
  std::printf("%-36s %8s %8s %8s %8s %8s %12s\n", "change -> next frame (ms)", "total", "compute",
    "upload", "frame", "GB/s", "at 10 GB/s");

  using Property = vtkDeformationVolumeProperty;
  auto scaleStep = [](Property* p, int i) { p->SetScale(1.0 + 0.5 * ((i + 1) % 4)); };
  auto sigmaStep = [](Property* p, int i)
  {
    const double sigma = 1.0 + 0.25 * ((i + 1) % 4);
    p->SetSigma(sigma, sigma, sigma);
  };
  const struct
  {
    const char* Name;
    int Storage;
    bool Gaussian;
    double BytesPerVoxel;
    bool Lit = false;
  } rows[] = {
    { "h, live (six fetches)", Property::GROWTH_LIVE, false, 0.0 },
    { "h, float texture", Property::GROWTH_FLOAT_TEXTURE, false, 4.0 },
    { "h, half texture", Property::GROWTH_HALF_TEXTURE, false, 2.0 },
    { "h, half texture + grad |g|, lit", Property::GROWTH_HALF_TEXTURE, false, 8.0, true },
    { "sigma, float texture", Property::GROWTH_FLOAT_TEXTURE, true, 4.0 },
    { "sigma, half texture", Property::GROWTH_HALF_TEXTURE, true, 2.0 },
  };
  for (const auto& row : rows)
  {
    Scene scene(brainScene, size);
    scene.Property()->SetGrowthStorage(row.Storage);
    if (row.Gaussian)
    {
      scene.Property()->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN);
    }
    scene.Property()->SetLighting(row.Lit);
    scene.Frame();
    std::vector<double> frames;
    for (int i = 0; i < 3; ++i)
    {
      frames.push_back(scene.Frame());
    }
    std::printf("%-36s %8.0f\n", (std::string(row.Name) + ": frame, no change").c_str(),
      1e3 * Median(frames));
    const Split split = TimeChanges(scene, changes, row.Gaussian ? sigmaStep : scaleStep);
    PrintRow(row.Name, split, row.BytesPerVoxel * voxels);
  }

  // A drag: the slider's start sets Interacting, each value renders live,
  // its end (a last value, then the release) computes the half texture once.
  Scene scene(brainScene, size);
  scene.Frame();
  scene.Property()->InteractingOn();
  scene.Frame();
  const Split drag = TimeChanges(scene, changes, scaleStep);
  PrintRow("h dragged (automatic: live)", drag, 0.0);
  const Split settle = TimeChanges(scene, 1,
    [](Property* p, int)
    {
      p->SetScale(1.75);
      p->InteractingOff();
    });
  PrintRow("drag ends (automatic: half texture)", settle, 2.0 * voxels);
  std::printf("frame = total - compute - upload; 'at 10 GB/s' = total with the upload at "
              "10 GB/s instead.\n");

  // The contours' scalar gradient texture: built with the first frame, again
  // for a new context range, and for nothing else.
  vtkDeformationVolumeMapper* mapper = scene.Mapper;
  std::printf("scalar gradient texture (s, grad s; RGBA half, %.0f MB): first frame %.0f ms "
              "compute, %.0f ms upload\n",
    mapper->GetScalarGradientTextureBytes() / 1e6, 1e3 * mapper->GetScalarGradientComputeSeconds(),
    1e3 * mapper->GetScalarGradientUploadSeconds());
  const int built = mapper->GetNumberOfScalarGradientComputations();
  mapper->AutomaticScalarContextRangeOff();
  mapper->SetScalarContextRange(0.0, 200.0);
  const double rangeFrame = scene.Frame();
  std::printf("new context range -> next frame: %.0f ms total, %.0f ms compute, %.0f ms upload "
              "(%d rebuild)\n",
    1e3 * rangeFrame, 1e3 * mapper->GetScalarGradientComputeSeconds(),
    1e3 * mapper->GetScalarGradientUploadSeconds(),
    mapper->GetNumberOfScalarGradientComputations() - built);
  return 0;
}
