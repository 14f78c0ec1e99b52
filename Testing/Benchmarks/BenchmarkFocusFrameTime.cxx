// Frame time of the fig2 focus scenes, alone and in the context of a scalar
// volume (its contours; the scalar is the field's |u| on the same grid),
// against plain VTK volume rendering of that |u|, on the same viewport and
// sample distance, in one run (ratios, not absolute times, are what carries
// across machines).
//   BenchmarkFocusFrameTime [frames] [size]
#include "vtkDeformationMeasures.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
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
constexpr double SampleDistance = 0.5;

// Median seconds per frame over @a frames renders, the camera turning a
// little each frame so that nothing can be reused.
double TimeFrames(vtkRenderWindow* window, vtkRenderer* renderer, int frames)
{
  window->Render();
  std::vector<double> seconds;
  for (int i = 0; i < frames; ++i)
  {
    renderer->GetActiveCamera()->Azimuth(1.0);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    window->Render();
    timer->StopTimer();
    seconds.push_back(timer->GetElapsedTime());
  }
  std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
  return seconds[seconds.size() / 2];
}

struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVolume> Volume;

  Scene(vtkVolumeMapper* mapper, int size)
  {
    this->Volume->SetMapper(mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Elevation(20.0);
    this->Renderer->GetActiveCamera()->OrthogonalizeViewUp();
  }
};

void FixSampling(vtkGPUVolumeRayCastMapper* mapper)
{
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(SampleDistance);
}
}

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::max(3, std::atoi(argv[1])) : 20;
  const int size = argc > 2 ? std::max(64, std::atoi(argv[2])) : 300;
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset("fig2");
  source->Update();
  vtkImageData* field = source->GetOutput();

  // The reference: VTK's own mapper on |u|, with the magnitude mode's
  // transfer function shape.
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field);
  measures->Update();
  vtkNew<vtkImageData> magnitude;
  magnitude->ShallowCopy(measures->GetOutput());
  magnitude->GetPointData()->SetActiveScalars(vtkDeformationMeasures::MagnitudeArrayName());
  double range[2];
  magnitude->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> plain;
  plain->SetInputData(magnitude);
  FixSampling(plain);
  Scene plainScene(plain, size);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.3 * range[1], 0.0);
  opacity->AddPoint(range[1], 0.5);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 0.55, 0.1);
  plainScene.Volume->GetProperty()->SetScalarOpacity(opacity);
  plainScene.Volume->GetProperty()->SetColor(color);
  const double reference = TimeFrames(plainScene.Window, plainScene.Renderer, frames);

  struct Mode
  {
    std::string Name;
    std::function<void(vtkDeformationVolumeProperty*)> Configure;
    bool Context = false;
  };
  auto live = [](vtkDeformationVolumeProperty* p)
  { p->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_LIVE); };
  const std::vector<Mode> modes = {
    { "focus growth, central h=1 live", live },
    { "focus growth, central h=2 live",
      [live](vtkDeformationVolumeProperty* p)
      {
        live(p);
        p->SetScale(2.0);
      } },
    { "focus growth, live, no limb/folds",
      [live](vtkDeformationVolumeProperty* p)
      {
        live(p);
        p->SetLimbDarkening(0.0);
        p->SetShowFolds(false);
      } },
    { "focus growth, central half texture", [](vtkDeformationVolumeProperty*) {} },
    { "focus growth, gaussian sigma=1",
      [](vtkDeformationVolumeProperty* p)
      { p->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN); } },
    { "focus magnitude", [](vtkDeformationVolumeProperty* p) { p->SetFocusMeasureToMagnitude(); } },
    { "growth + contours", [](vtkDeformationVolumeProperty*) {}, true },
    { "growth + contours, morph t=1", [](vtkDeformationVolumeProperty* p) { p->SetMorph(1.0); },
      true },
    { "growth + contours + overlay t1=1",
      [](vtkDeformationVolumeProperty* p) { p->SetOverlay(true); }, true },
    { "growth + contours + smear L=1 N=8",
      [](vtkDeformationVolumeProperty* p) { p->SetSmear(true); }, true },
    { "growth + contours + smear + overlay",
      [](vtkDeformationVolumeProperty* p)
      {
        p->SetSmear(true);
        p->SetOverlay(true);
      },
      true },
    { "growth + contours + VTK transfer fn",
      [](vtkDeformationVolumeProperty* p) { p->SetScalarTransferFunction(true); }, true },
  };

  std::printf("fig2 (64^3), %dx%d pixels, sample distance %.2f, median of %d frames\n", size, size,
    SampleDistance, frames);
  std::printf("%-34s %12s %10s\n", "scene", "ms/frame", "ratio");
  std::printf("%-34s %12.2f %10.2f\n", "VTK GPU ray cast of |u| (plain)", 1e3 * reference, 1.0);
  for (const Mode& mode : modes)
  {
    vtkNew<vtkDeformationVolumeMapper> mapper;
    mapper->SetFieldInputData(field);
    if (mode.Context)
    {
      mapper->SetInputData(magnitude);
    }
    FixSampling(mapper);
    mode.Configure(mapper->GetDeformationProperty());
    Scene scene(mapper, size);
    scene.Volume->GetProperty()->SetScalarOpacity(opacity);
    scene.Volume->GetProperty()->SetColor(color);
    const double seconds = TimeFrames(scene.Window, scene.Renderer, frames);
    std::printf("%-34s %12.2f %10.2f\n", mode.Name.c_str(), 1e3 * seconds, seconds / reference);
  }
  return 0;
}
