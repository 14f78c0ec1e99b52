// Frame time of the fig2 focus scenes, alone and in the context of a scalar
// volume (its contours; the scalar is the field's |u| on the same grid),
// and of the focus alone on a sparse scene (one blob in a 181 x 217 x 181
// grid), with and without empty-space skipping, against plain VTK volume
// rendering of that |u|, on the same viewport and sample distance, in one
// run (ratios, not absolute times, are what carries across machines); then
// what the skip grid costs to rebuild at 181 x 217 x 181.
//   BenchmarkFocusFrameTime [frames] [size] [all|fig2|sparse]
#include "vtkDeformationMeasures.h"
#include "vtkDeformationSkipGrid.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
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
#include <cmath>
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

struct Mode
{
  std::string Name;
  std::function<void(vtkDeformationVolumeProperty*)> Configure;
  bool Context = false;
};

void SkippingOff(vtkDeformationVolumeProperty* property)
{
  property->EmptySpaceSkippingOff();
}

// One table: plain VTK of |u| and each mode, in one run.
void PrintTable(const std::string& title, vtkImageData* field, const std::vector<Mode>& modes,
  int frames, int size)
{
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

  std::printf("%s, %dx%d pixels, sample distance %.2f, median of %d frames\n", title.c_str(), size,
    size, SampleDistance, frames);
  // The variant column shows what each scene compiles: a mode that is off
  // is absent from it, so it costs what the scene without it costs.
  std::printf("%-40s %12s %8s  %s\n", "scene", "ms/frame", "ratio", "shader variant");
  std::printf("%-40s %12.2f %8.2f\n", "VTK GPU ray cast of |u| (plain)", 1e3 * reference, 1.0);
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
    std::printf("%-40s %12.2f %8.2f  %s\n", mode.Name.c_str(), 1e3 * seconds, seconds / reference,
      mapper->GetShaderVariant().GetName().c_str());
  }
  std::printf("\n");
}

// What the skip grid costs to rebuild on @a field: the voxel pass (on a new
// field or measure texture) and the classification (on a new h or opacity
// function), medians of five.
void PrintSkipGridCost(vtkImageData* field)
{
  using FocusKind = vtkDeformationShaderVariant::FocusKind;
  int dimensions[3];
  field->GetDimensions(dimensions);
  vtkNew<vtkFloatArray> displacement;
  displacement->DeepCopy(field->GetPointData()->GetVectors());
  const float physicalToIndex[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double largest = 0.0;
  for (vtkIdType i = 0; i < displacement->GetNumberOfTuples(); ++i)
  {
    const float* u = displacement->GetPointer(3 * i);
    largest = std::max(largest, std::sqrt(double(u[0]) * u[0] + u[1] * u[1] + u[2] * u[2]));
  }
  auto median = [](std::vector<double> values)
  {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  std::printf("skip grid rebuild, %dx%dx%d voxels, blocks of %d^3 (ms, median of 5)\n",
    dimensions[0], dimensions[1], dimensions[2], vtkDeformationSkipGrid::BlockSize);
  std::printf("%-40s %12s %12s %14s\n", "focus", "voxel pass", "classify", "blocks shown");
  // The default opacity ramps: growth from |g| = 0.1, |u| from 30 % of its largest.
  struct Kind
  {
    const char* Name;
    FocusKind Focus;
    double Threshold;
  };
  const Kind kinds[] = {
    { "growth, central h=1", FocusKind::GrowthCentralDifferences, 0.1 },
    { "magnitude", FocusKind::Magnitude, 0.3 * largest },
  };
  for (const auto& kind : kinds)
  {
    std::vector<double> pass, classify;
    vtkDeformationSkipGrid grid;
    const double threshold = kind.Threshold;
    for (int i = 0; i < 5; ++i)
    {
      grid.ComputeFromDisplacement(kind.Focus, displacement->GetPointer(0), dimensions);
      grid.Classify(
        physicalToIndex, 1.0, [threshold](double, double high) { return high > threshold; });
      pass.push_back(grid.GetLastVoxelPassSeconds());
      classify.push_back(grid.GetLastClassifySeconds());
    }
    const std::vector<unsigned char>& shown = grid.GetVisible();
    const auto count = std::count(shown.begin(), shown.end(), 1);
    std::printf("%-40s %12.1f %12.1f %7ld/%ld\n", kind.Name, 1e3 * median(pass),
      1e3 * median(classify), long(count), long(shown.size()));
  }
  std::printf("\n");
}
}

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::max(3, std::atoi(argv[1])) : 20;
  const int size = argc > 2 ? std::max(64, std::atoi(argv[2])) : 300;
  const std::string tables = argc > 3 ? argv[3] : "all";
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset("fig2");
  source->Update();

  auto live = [](vtkDeformationVolumeProperty* p)
  { p->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_LIVE); };
  const std::vector<Mode> modes = {
    { "focus growth, central h=1 live", live },
    { "focus growth, central h=1 live, no skipping",
      [live](vtkDeformationVolumeProperty* p)
      {
        live(p);
        p->EmptySpaceSkippingOff();
      } },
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
    { "focus growth + stripes", [](vtkDeformationVolumeProperty* p) { p->SetStripes(true); } },
    { "focus growth + lighting", [](vtkDeformationVolumeProperty* p) { p->SetLighting(true); } },
    { "focus growth + stripes + lighting",
      [](vtkDeformationVolumeProperty* p)
      {
        p->SetStripes(true);
        p->SetLighting(true);
      } },
    { "focus gaussian + stripes + lighting",
      [](vtkDeformationVolumeProperty* p)
      {
        p->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN);
        p->SetStripes(true);
        p->SetLighting(true);
      } },
    { "focus magnitude + stripes + lighting",
      [](vtkDeformationVolumeProperty* p)
      {
        p->SetFocusMeasureToMagnitude();
        p->SetStripes(true);
        p->SetLighting(true);
      } },
    { "focus magnitude, no skipping",
      [](vtkDeformationVolumeProperty* p)
      {
        p->SetFocusMeasureToMagnitude();
        p->EmptySpaceSkippingOff();
      } },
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
    { "growth + contours + lighting", [](vtkDeformationVolumeProperty* p) { p->SetLighting(true); },
      true },
  };
  if (tables != "sparse")
  {
    PrintTable("fig2 (64^3)", source->GetOutput(), modes, frames, size);
  }

  // A sparse scene: one growing blob (a source of radius 6) in a brain-sized
  // grid, where plain VTK marches the whole box and skipping need not.
  vtkNew<vtkSyntheticDeformationSource> sparse;
  sparse->SetDimensions(181, 217, 181);
  const double center[3] = { 90.0, 108.0, 90.0 };
  sparse->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, center, 0.3, 6.0, nullptr);
  sparse->Update();
  const std::vector<Mode> focusModes = {
    { "focus growth, central h=1", [](vtkDeformationVolumeProperty*) {} },
    { "focus growth, central h=1, no skipping", SkippingOff },
    { "focus growth, gaussian sigma=1",
      [](vtkDeformationVolumeProperty* p)
      { p->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN); } },
    { "focus magnitude", [](vtkDeformationVolumeProperty* p) { p->SetFocusMeasureToMagnitude(); } },
    { "focus magnitude, no skipping",
      [](vtkDeformationVolumeProperty* p)
      {
        p->SetFocusMeasureToMagnitude();
        p->EmptySpaceSkippingOff();
      } },
  };
  if (tables != "fig2")
  {
    PrintTable("sparse: one blob in 181x217x181", sparse->GetOutput(), focusModes,
      std::max(3, frames / 4), size);
    PrintSkipGridCost(sparse->GetOutput());
  }
  return 0;
}
