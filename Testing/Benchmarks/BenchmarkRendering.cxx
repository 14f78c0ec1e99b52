// BenchmarkRendering: DeformCast's frame time against plain VTK, and image
// error against run time.
//
// 1. For each mode combination, the median frame time of an orbiting camera
//    as a ratio to vtkOpenGLGPUVolumeRayCastMapper on the same scalar
//    volume, unshaded and shaded, on the same viewport, sample distance and
//    camera. The three are drawn in turn at each orbit step, so that the
//    load of a shared machine weighs on all three alike: ratios carry across
//    machines, milliseconds do not.
// 2. The focus alone at sample distances from 1/4 to 4 times the scene's,
//    each image against a render at 1/8 of it (the fine-step reference) of
//    the same method and of live central differences: run time against
//    error, per derivative method; plotted as PNG (VTK's charts).
// 3. The frame-cost targets, judged from the tables, with what the pieces
//    cost.
//
//   BenchmarkRendering [--full 1] [--frames N] [--size PIXELS]
//     [--scenes fig2,knee,brain,elastix,elastix-masked,elastix-exact]
//     [--brain PATH] [--registration DIR] [--plot OUT.png]
//     [--errors-only 1 | --frames-only 1]
//     [--modes TEXT,...]   (part 1's rows whose names contain one; no verdicts)
//
// DIR is the brain example's output (Examples/brain/brain.sh --spacing 2
// --out DIR; default out/brain-2mm): the elastix scenes. With the mask,
// the rows are against plain VTK without it, as the unmasked ones.
//
// The default run (several minutes on llvmpipe) draws the brain, with the
// synthetic field and with elastix's, masked and not: part 1's
// headline rows over 8 orbit frames, part 2 at three distances against a
// reference at 1/4 of the step. --full 1 draws every scene, every row over
// 24 frames and five distances against 1/8 (about an hour on llvmpipe,
// the knee most of it). Either way each row is one run with its own plain
// frames beside it.
#include "BenchmarkRenderingScenes.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkAxis.h>
#include <vtkCamera.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  bool Full = false;
  int Frames = 8;
  int Size = 300;
  std::vector<std::string> Scenes = { "brain", "elastix", "elastix-masked" };
  std::string Brain = "/usr/share/mricron/templates/ch2.nii.gz";
  std::string Registration = "out/brain-2mm";
  std::string Plot = "benchmark-rendering.png";
  /// Part 2 (run time against error) alone, or parts 1 and 3 alone.
  bool ErrorsOnly = false;
  bool FramesOnly = false;
  /// Part 1's rows whose names contain one of these; empty: every row
  /// (the full run's) or the headline rows (the default run's).
  std::vector<std::string> Modes;
};

/// One window drawing one volume; every view of a scene starts from the
/// same camera and turns with it.
struct View
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVolume> Volume;

  View(vtkVolumeMapper* mapper, vtkVolumeProperty* property, int size)
  {
    this->Volume->SetMapper(mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
  }

  void StartOrbit(vtkCamera* start)
  {
    this->Renderer->GetActiveCamera()->DeepCopy(start);
    this->Renderer->ResetCameraClippingRange();
  }

  double TimedRender() { return ::TimedRender(this->Window); }

  double Turn(double degrees)
  {
    this->Renderer->GetActiveCamera()->Azimuth(degrees);
    this->Renderer->ResetCameraClippingRange();
    return this->TimedRender();
  }

  std::vector<unsigned char> Pixels()
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkUnsignedCharArray* rgb =
      vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
    return std::vector<unsigned char>(
      rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
  }
};

/// Median seconds per frame of each view, drawn in turn at each of
/// @a frames steps of one orbit, after a first frame each (shader build,
/// uploads) that is left out.
std::vector<double> Orbit(const std::vector<View*>& views, vtkCamera* start, int frames)
{
  std::vector<std::vector<double>> seconds(views.size());
  for (View* view : views)
  {
    view->StartOrbit(start);
    view->TimedRender();
  }
  for (int frame = 0; frame < frames; ++frame)
  {
    for (size_t i = 0; i < views.size(); ++i)
    {
      seconds[i].push_back(views[i]->Turn(360.0 / frames));
    }
  }
  std::vector<double> medians;
  for (const std::vector<double>& row : seconds)
  {
    medians.push_back(Median(row));
  }
  return medians;
}

/// The anatomy as `deformcast render` draws it: a faint grey ramp.
void StyleScalar(vtkImageData* scalar, vtkVolumeProperty* property, bool shaded)
{
  double range[2];
  scalar->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[0] + 0.25 * (range[1] - range[0]), 0.0);
  opacity->AddPoint(range[1], 0.3);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.3, 0.3, 0.3);
  color->AddRGBPoint(range[1], 0.9, 0.9, 0.9);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  property->SetShade(shaded);
}

void FixSampling(vtkGPUVolumeRayCastMapper* mapper, double distance)
{
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(static_cast<float>(distance));
}

/// The default view of `deformcast render` (azimuth 30, elevation 20) of
/// the union of both boxes, for every view of the scene.
void StartCamera(const BenchmarkScene& scene, vtkCamera* camera)
{
  double bounds[6], field[6];
  scene.Scalar->GetBounds(bounds);
  scene.Field->GetBounds(field);
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = std::min(bounds[2 * k], field[2 * k]);
    bounds[2 * k + 1] = std::max(bounds[2 * k + 1], field[2 * k + 1]);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetActiveCamera(camera);
  renderer->ResetCamera(bounds);
  camera->Azimuth(30.0);
  camera->Elevation(20.0);
  camera->OrthogonalizeViewUp();
  camera->Zoom(1.2);
}

using Configure = std::function<void(vtkDeformationVolumeProperty*)>;

struct Mode
{
  std::string Name;
  /// In the default run's table (the targets' rows), not only the full one.
  bool Headline;
  /// With the scalar volume on port 0 (context), or the field alone.
  bool Scalar;
  Configure Setup;
  /// Applied after the first frame: a mode switched on, then off again.
  Configure ThenSwitch = nullptr;
};

void Live(vtkDeformationVolumeProperty* p)
{
  p->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_LIVE);
}

void HalfTexture(vtkDeformationVolumeProperty* p)
{
  p->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE);
}

void FloatTexture(vtkDeformationVolumeProperty* p)
{
  p->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_FLOAT_TEXTURE);
}

void WithoutLimbOrFolds(vtkDeformationVolumeProperty* p)
{
  p->SetLimbDarkening(0.0);
  p->SetShowFolds(false);
}

void Gaussian(vtkDeformationVolumeProperty* p)
{
  p->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN);
}

void ScalarOnly(vtkDeformationVolumeProperty* p)
{
  p->SetStaticContext(false);
  p->SetScalarTransferFunction(true);
}

/// Both configurations, in order.
Configure And(Configure first, Configure second)
{
  return [first, second](vtkDeformationVolumeProperty* p)
  {
    first(p);
    second(p);
  };
}

void AllContexts(vtkDeformationVolumeProperty* p)
{
  p->SetOverlay(true);
  p->SetSmear(true);
}

/// The morph, as the "all modes" target's row has it.
void Morphed(vtkDeformationVolumeProperty* p)
{
  p->SetMorph(0.5);
}

void LitAndStriped(vtkDeformationVolumeProperty* p)
{
  p->SetLighting(true);
  p->SetStripes(true);
}

std::vector<Mode> Modes()
{
  auto nothing = [](vtkDeformationVolumeProperty*) {};
  auto magnitude = [](vtkDeformationVolumeProperty* p) { p->SetFocusMeasureToMagnitude(); };
  auto overlay = [](vtkDeformationVolumeProperty* p) { p->SetOverlay(true); };
  auto smear = [](vtkDeformationVolumeProperty* p) { p->SetSmear(true); };
  auto scalar = [](vtkDeformationVolumeProperty* p) { p->SetScalarTransferFunction(true); };
  auto automatic = [](vtkDeformationVolumeProperty*) {};
  return {
    { "growth central live h=1", false, false, Live },
    { "growth central half texture", true, false, HalfTexture },
    { "growth central float texture", false, false, FloatTexture },
    { "growth central live, no limb/folds", false, false, And(Live, WithoutLimbOrFolds) },
    { "growth gaussian s=1 (half texture)", false, false, Gaussian },
    { "magnitude", false, false, magnitude },
    { "growth auto, lit + stripes", true, false, LitAndStriped },
    { "growth live, lit + stripes", true, false, And(Live, LitAndStriped) },
    { "growth live + scalar", true, true, And(Live, ScalarOnly) },
    { "growth half texture + scalar", true, true, And(HalfTexture, ScalarOnly) },
    { "growth gaussian + scalar", false, true, And(Gaussian, ScalarOnly) },
    { "growth live + scalar, no limb/folds", false, true,
      And(Live, And(ScalarOnly, WithoutLimbOrFolds)) },
    { "magnitude + scalar", false, true, And(magnitude, ScalarOnly) },
    { "growth auto + contours", true, true, automatic },
    { "growth live + contours", false, true, Live },
    { "growth live + contours + overlay", false, true, And(Live, overlay) },
    { "growth live + contours + smear", false, true, And(Live, smear) },
    { "all live: contours+overlay+smear", false, true, And(Live, AllContexts) },
    { "all auto: contours+morph+overlay+smear", true, true, And(Morphed, AllContexts) },
    { "all, half texture", false, true, And(HalfTexture, AllContexts) },
    { "all live + scalar", false, true, And(Live, And(AllContexts, scalar)) },
    { "contours, overlay on then off", false, true, And(Live, overlay),
      [](vtkDeformationVolumeProperty* p) { p->SetOverlay(false); } },
    { "contours, smear on then off", false, true, And(Live, smear),
      [](vtkDeformationVolumeProperty* p) { p->SetSmear(false); } },
    { "live + scalar, contours on then off", false, true, And(Live, scalar),
      [](vtkDeformationVolumeProperty* p) { p->SetStaticContext(false); } },
    { "live + scalar, folds on then off", false, true, And(Live, ScalarOnly),
      [](vtkDeformationVolumeProperty* p) { p->SetShowFolds(false); } },
    { "live + scalar, no folds", false, true,
      And(Live, And(ScalarOnly, [](vtkDeformationVolumeProperty* p) { p->SetShowFolds(false); })) },
  };
}

struct Ratios
{
  double Milliseconds;
  double Unshaded;
  double Shaded;
};

vtkSmartPointer<vtkDeformationVolumeMapper> MakeMapper(
  const BenchmarkScene& scene, bool withScalar, double sampleDistance)
{
  auto mapper = vtkSmartPointer<vtkDeformationVolumeMapper>::New();
  mapper->SetFieldInputData(scene.Field);
  mapper->SetFieldTransform(scene.Transform);
  if (scene.Mask)
  {
    mapper->SetMaskInput(scene.Mask);
    mapper->SetMaskTypeToBinary();
  }
  if (withScalar)
  {
    mapper->SetInputData(scene.Scalar);
  }
  FixSampling(mapper, sampleDistance);
  return mapper;
}

std::map<std::string, Ratios> FrameTimes(const BenchmarkScene& scene, const Options& options)
{
  vtkNew<vtkCamera> start;
  StartCamera(scene, start);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> plain;
  plain->SetInputData(scene.Scalar);
  FixSampling(plain, scene.SampleDistance);
  vtkNew<vtkVolumeProperty> unshadedProperty, shadedProperty, deformationProperty;
  StyleScalar(scene.Scalar, unshadedProperty, false);
  StyleScalar(scene.Scalar, shadedProperty, true);
  StyleScalar(scene.Scalar, deformationProperty, false);
  View unshaded(plain, unshadedProperty, options.Size);
  View shaded(plain, shadedProperty, options.Size);

  int dimensions[3];
  scene.Scalar->GetDimensions(dimensions);
  std::printf("\n== %s: scalar %d x %d x %d, %d x %d pixels, sample distance %.2f mm, "
              "medians of %d orbit frames, interleaved with plain VTK%s\n",
    scene.Name.c_str(), dimensions[0], dimensions[1], dimensions[2], options.Size, options.Size,
    scene.SampleDistance, options.Frames,
    scene.Mask ? " (without the mask, which DeformCast's rows have)" : "");
  // The skip grid's blocks where anything may show, and where a fold may
  // (held rays sample those past early termination).
  std::printf("%-38s %9s %9s %9s %9s %8s %8s\n", "mode", "ms/frame", "plain ms", "/unshaded",
    "/shaded", "shown %", "fold %");
  std::map<std::string, Ratios> results;
  for (const Mode& mode : Modes())
  {
    const bool chosen = options.Modes.empty()
      ? options.Full || mode.Headline
      : std::any_of(options.Modes.begin(), options.Modes.end(),
          [&mode](const std::string& part) { return mode.Name.find(part) != std::string::npos; });
    if (!chosen)
    {
      continue;
    }
    vtkSmartPointer<vtkDeformationVolumeMapper> mapper =
      MakeMapper(scene, mode.Scalar, scene.SampleDistance);
    mode.Setup(mapper->GetDeformationProperty());
    View deformation(mapper, deformationProperty, options.Size);
    if (mode.ThenSwitch)
    {
      deformation.StartOrbit(start);
      deformation.TimedRender();
      mode.ThenSwitch(mapper->GetDeformationProperty());
    }
    const std::vector<double> medians =
      Orbit({ &unshaded, &shaded, &deformation }, start, options.Frames);
    const Ratios ratios = { 1e3 * medians[2], medians[2] / medians[0], medians[2] / medians[1] };
    int blocks = 0, visible = 0, mayFold = 0;
    mapper->GetSkipGridCounts(blocks, visible, mayFold);
    const double percent = blocks > 0 ? 100.0 / blocks : 0.0;
    std::printf("%-38s %9.1f %9.1f %9.2f %9.2f %8.1f %8.1f\n", mode.Name.c_str(),
      ratios.Milliseconds, 1e3 * medians[0], ratios.Unshaded, ratios.Shaded, visible * percent,
      mayFold * percent);
    results[mode.Name] = ratios;
  }
  return results;
}

// ---------------------------------------------------------- run time vs error

struct Method
{
  std::string Name;
  Configure Setup;
};

std::vector<Method> Methods()
{
  return {
    { "central h=1 live", Live },
    { "central h=1 float texture", FloatTexture },
    { "central h=1 half texture", HalfTexture },
    { "gaussian s=1 half texture", Gaussian },
  };
}

/// RMS and largest difference of two RGB images, in [0, 1].
std::pair<double, double> ImageError(
  const std::vector<unsigned char>& image, const std::vector<unsigned char>& reference)
{
  double sum = 0.0, largest = 0.0;
  for (size_t i = 0; i < image.size(); ++i)
  {
    const double difference = std::abs(double(image[i]) - double(reference[i])) / 255.0;
    sum += difference * difference;
    largest = std::max(largest, difference);
  }
  return { std::sqrt(sum / image.size()), largest };
}

struct ErrorSeries
{
  std::string Name;
  std::vector<double> Milliseconds;
  std::vector<double> Errors;
};

std::vector<ErrorSeries> RunTimeAgainstError(const BenchmarkScene& scene, const Options& options)
{
  vtkNew<vtkCamera> start;
  StartCamera(scene, start);
  vtkNew<vtkVolumeProperty> property;
  const std::vector<double> factors = options.Full ? std::vector<double>{ 0.25, 0.5, 1.0, 2.0, 4.0 }
                                                   : std::vector<double>{ 0.5, 1.0, 2.0 };
  const double ReferenceFactor = options.Full ? 0.125 : 0.25;
  std::printf("\n-- %s, focus alone: error against the fine-step reference (distance %.3f mm); "
              "RMS and max over RGB in [0, 1]\n",
    scene.Name.c_str(), ReferenceFactor * scene.SampleDistance);
  std::printf("%-24s %9s %9s %10s %10s %12s\n", "method", "distance", "ms/frame", "rms own",
    "max own", "rms central");

  std::vector<ErrorSeries> series;
  std::vector<unsigned char> centralReference;
  for (const Method& method : Methods())
  {
    auto render = [&](double factor, double* milliseconds)
    {
      vtkSmartPointer<vtkDeformationVolumeMapper> mapper =
        MakeMapper(scene, false, factor * scene.SampleDistance);
      method.Setup(mapper->GetDeformationProperty());
      View view(mapper, property, options.Size);
      view.StartOrbit(start);
      view.TimedRender();
      if (milliseconds)
      {
        std::vector<double> seconds;
        for (int i = 0; i < std::max(1, options.Frames / 4); ++i)
        {
          seconds.push_back(view.TimedRender());
        }
        *milliseconds = 1e3 * Median(seconds);
      }
      return view.Pixels();
    };
    const std::vector<unsigned char> reference = render(ReferenceFactor, nullptr);
    if (centralReference.empty())
    {
      centralReference = reference;
    }
    ErrorSeries line{ scene.Name + " " + method.Name, {}, {} };
    for (double factor : factors)
    {
      double milliseconds = 0.0;
      const std::vector<unsigned char> image = render(factor, &milliseconds);
      const std::pair<double, double> own = ImageError(image, reference);
      const std::pair<double, double> central = ImageError(image, centralReference);
      std::printf("%-24s %9.3f %9.1f %10.5f %10.4f %12.5f\n", method.Name.c_str(),
        factor * scene.SampleDistance, milliseconds, own.first, own.second, central.first);
      line.Milliseconds.push_back(milliseconds);
      line.Errors.push_back(std::max(own.first, 1e-6));
    }
    series.push_back(line);
  }
  return series;
}

bool WritePlot(const std::vector<ErrorSeries>& series, const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(900, 600);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle("DeformCast focus: run time against image error (llvmpipe)");
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per frame");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMS error against the fine-step reference");
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  const unsigned char palette[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 } };
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (size_t i = 0; i < series.size(); ++i)
  {
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkFloatArray> time, error;
    time->SetName("ms");
    error->SetName(series[i].Name.c_str());
    for (size_t k = 0; k < series[i].Errors.size(); ++k)
    {
      time->InsertNextValue(static_cast<float>(series[i].Milliseconds[k]));
      error->InsertNextValue(static_cast<float>(series[i].Errors[k]));
    }
    table->AddColumn(time);
    table->AddColumn(error);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const unsigned char* rgb = palette[i % 8];
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(2.0);
    tables.push_back(table);
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  return writer->GetErrorCode() == 0;
}

// ------------------------------------------------------------------- targets

void Judge(const std::string& scene, const std::map<std::string, Ratios>& r)
{
  auto verdict = [](bool met) { return met ? "met" : "MISSED"; };
  auto has = [&r](const char* name) { return r.count(name) > 0; };
  std::printf("\n-- %s: the frame-cost targets (ratios of one interleaved run)\n", scene.c_str());
  const struct
  {
    const char* Row;
    const char* Against;
    double Bound;
  } targets[] = {
    { "growth half texture + scalar", "plain unshaded", 1.5 },
    { "growth live + scalar", "plain unshaded", 3.0 },
    { "growth auto + contours", "plain shaded", 1.2 },
    { "all auto: contours+morph+overlay+smear", "plain shaded", 2.0 },
  };
  for (const auto& target : targets)
  {
    if (has(target.Row))
    {
      const Ratios& ratios = r.at(target.Row);
      const double ratio =
        std::string(target.Against) == "plain shaded" ? ratios.Shaded : ratios.Unshaded;
      std::printf("%-40s %6.2fx %s (<= %.1f): %s\n", target.Row, ratio, target.Against,
        target.Bound, verdict(ratio <= target.Bound));
    }
  }
  if (!has("growth live + scalar"))
  {
    return;
  }
  // Rows measured minutes apart are compared through their ratios to the
  // plain frames drawn beside them, in plain milliseconds: a shared
  // machine's load changes between rows, not within one.
  const double plain =
    r.at("growth live + scalar").Milliseconds / r.at("growth live + scalar").Unshaded;
  auto ms = [&r, plain](const char* name) { return r.at(name).Unshaded * plain; };
  const std::pair<const char*, const char*> offPairs[] = {
    { "contours, overlay on then off", "growth live + contours" },
    { "contours, smear on then off", "growth live + contours" },
    { "live + scalar, contours on then off", "growth live + scalar" },
    { "live + scalar, folds on then off", "live + scalar, no folds" },
  };
  for (const auto& pair : offPairs)
  {
    if (has(pair.first) && has(pair.second))
    {
      const double change = ms(pair.first) / ms(pair.second) - 1.0;
      std::printf("%-40s %+6.1f%% of '%s' (within 3%%): %s\n", pair.first, 1e2 * change,
        pair.second, verdict(std::abs(change) <= 0.03));
    }
  }
  // What the pieces cost: each the difference of two measured rows.
  std::printf("cost of the pieces, in ms of the plain frame of one row (%.1f):\n", plain);
  const struct
  {
    const char* Piece;
    const char* With;
    const char* Without;
  } pieces[] = {
    { "focus from a half texture, with scalar", "growth half texture + scalar", nullptr },
    { "six field fetches instead of one", "growth live + scalar", "growth half texture + scalar" },
    { "limb darkening and fold flag", "growth live + scalar",
      "growth live + scalar, no limb/folds" },
    { "fold flag alone", "growth live + scalar", "live + scalar, no folds" },
    { "contours instead of VTK's scalar", "growth live + contours", "growth live + scalar" },
    { "overlay", "growth live + contours + overlay", "growth live + contours" },
    { "smear", "growth live + contours + smear", "growth live + contours" },
    { "live gradient instead of the texture's", "growth live, lit + stripes",
      "growth auto, lit + stripes" },
  };
  for (const auto& piece : pieces)
  {
    if (has(piece.With) && (!piece.Without || has(piece.Without)))
    {
      const double without = piece.Without ? ms(piece.Without) : plain;
      std::printf("  %-40s %+8.1f  ('%s' - '%s')\n", piece.Piece, ms(piece.With) - without,
        piece.With, piece.Without ? piece.Without : "plain unshaded");
    }
  }
}

Options Parse(int argc, char* argv[])
{
  Options options;
  bool framesGiven = false, scenesGiven = false;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string name = argv[i], value = argv[i + 1];
    if (name == "--full")
    {
      options.Full = value == "1";
    }
    else if (name == "--frames")
    {
      framesGiven = true;
      options.Frames = std::max(3, std::atoi(value.c_str()));
    }
    else if (name == "--size")
    {
      options.Size = std::max(64, std::atoi(value.c_str()));
    }
    else if (name == "--brain")
    {
      options.Brain = value;
    }
    else if (name == "--registration")
    {
      options.Registration = value;
    }
    else if (name == "--plot")
    {
      options.Plot = value;
    }
    else if (name == "--errors-only")
    {
      options.ErrorsOnly = value == "1";
    }
    else if (name == "--frames-only")
    {
      options.FramesOnly = value == "1";
    }
    else if (name == "--scenes" || name == "--modes")
    {
      scenesGiven = scenesGiven || name == "--scenes";
      std::vector<std::string>& list = name == "--scenes" ? options.Scenes : options.Modes;
      list.clear();
      std::istringstream words(value);
      for (std::string word; std::getline(words, word, ',');)
      {
        list.push_back(word);
      }
    }
    else
    {
      std::fprintf(stderr, "unknown option %s\n", name.c_str());
      std::exit(2);
    }
  }
  if (options.Full)
  {
    options.Frames = framesGiven ? options.Frames : 24;
    if (!scenesGiven)
    {
      options.Scenes = { "fig2", "knee", "brain", "elastix", "elastix-masked", "elastix-exact" };
    }
  }
  return options;
}

/// Which OpenGL draws: llvmpipe's numbers are not a GPU's.
void PrintRenderer()
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(8, 8);
  window->Render();
  std::istringstream lines(window->ReportCapabilities());
  for (std::string line; std::getline(lines, line);)
  {
    if (line.find("OpenGL renderer string") != std::string::npos ||
      line.find("OpenGL version string") != std::string::npos)
    {
      std::printf("%s\n", line.c_str());
    }
  }
}
}

int main(int argc, char* argv[])
{
  const Options options = Parse(argc, argv);
  // Line by line, so that a long run redirected to a file shows its tables
  // as they are measured.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  PrintRenderer();
  std::vector<ErrorSeries> allSeries;
  for (const std::string& name : options.Scenes)
  {
    BenchmarkScene scene = name == "fig2" ? MakeFig2Scene()
      : name == "knee"                    ? MakeKneeScene()
      : name == "brain"                   ? MakeBrainScene(options.Brain)
      : name.rfind("elastix", 0) == 0     ? MakeRegistrationScene(name, options.Registration)
                                          : BenchmarkScene{};
    if (!scene.Scalar || !scene.Field)
    {
      std::fprintf(stderr,
        "scene '%s' left out (fig2, knee, brain, elastix, elastix-masked or elastix-exact)\n",
        name.c_str());
      continue;
    }
    if (!options.ErrorsOnly)
    {
      const std::map<std::string, Ratios> ratios = FrameTimes(scene, options);
      if (options.Modes.empty())
      {
        Judge(scene.Name, ratios);
      }
    }
    // Run time against error compares derivative methods, which the
    // registration's scenes share with the brain's: only a full run draws it.
    if (options.FramesOnly || (!options.Full && name.rfind("elastix", 0) == 0))
    {
      continue;
    }
    for (ErrorSeries& line : RunTimeAgainstError(scene, options))
    {
      allSeries.push_back(line);
    }
    // After each scene, so that a long run leaves what it has measured.
    const bool written = WritePlot(allSeries, options.Plot);
    std::printf("\nplot: %s%s\n", options.Plot.c_str(), written ? "" : " (could not be written)");
  }
  return 0;
}
