// A transform drawn exactly by the mapper (SetFieldTransform: the brain
// example's elastix chain, its Jacobian evaluated in the shader at every
// sample from the B-spline's coefficients) against the same chain through
// its dense field, in one run on one machine.
// 1. Frame time: the anatomy with VTK's transfer functions and the growth
//    focus (ScalarTransferFunction) at one step, against plain VTK and the
//    dense half texture; each row the median over an orbit of frames, with
//    its quartiles.
// 2. Run time against error, the focus alone: each route's det J on the CPU
//    against transformix -jac all at the fixed grid's points, and its image
//    against the exact render at the same step (the derivative's error, not
//    the step's): exact live, exact at a float texture's texels, dense
//    central differences on grids of 1, 1/2 and 1/4 the fixed spacing, and
//    Gaussian derivatives; plotted with VTK's charts (--plot).
// 3. Memory: the coefficient texture against the dense field's, on the
//    fixed grid and on a 512^3 one.
//   BenchmarkExactTransform DIR [--frames N] [--size S] [--plot OUT.png]
// DIR: the brain example's output (Examples/brain/brain.sh --out DIR):
// fixed.mha and elastix/TransformParameters.0.txt; transformix on PATH.
#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformReader.h"
#include "vtkDeformationTransformSampler.h"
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
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
using Property = vtkDeformationVolumeProperty;

struct Timing
{
  double Median, Low, High; // milliseconds: the median and the quartiles
};

struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> Plain;
  vtkNew<vtkDeformationVolumeMapper> Mapper;
  Property* Deformation() { return this->Mapper->GetDeformationProperty(); }

  /// An orbit of @a frames, a degree each, after one frame to upload.
  Timing Time(int frames)
  {
    this->Window->Render();
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i)
    {
      this->Renderer->GetActiveCamera()->Azimuth(1.0);
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      this->Window->Render();
      this->Window->WaitForCompletion();
      timer->StopTimer();
      ms.push_back(1e3 * timer->GetElapsedTime());
    }
    this->Renderer->GetActiveCamera()->Azimuth(-frames);
    std::sort(ms.begin(), ms.end());
    return { ms[ms.size() / 2], ms[ms.size() / 4], ms[(3 * ms.size()) / 4] };
  }

  std::vector<double> Pixels()
  {
    this->Window->Render();
    vtkNew<vtkUnsignedCharArray> rgb;
    const int* size = this->Window->GetSize();
    this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgb);
    std::vector<double> pixels(rgb->GetNumberOfValues());
    for (size_t i = 0; i < pixels.size(); ++i)
    {
      pixels[i] = rgb->GetValue(vtkIdType(i)) / 255.0;
    }
    return pixels;
  }
};

void StyleAnatomy(vtkImageData* scalar, vtkVolumeProperty* property)
{
  double range[2];
  scalar->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[0] + 0.25 * (range[1] - range[0]), 0.0);
  opacity->AddPoint(range[1], 0.05);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.3, 0.3, 0.3);
  color->AddRGBPoint(range[1], 0.9, 0.9, 0.9);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
}

/// The fixed grid refined @a factor times along each axis, over the same box.
vtkSmartPointer<vtkImageData> Refined(vtkImageData* grid, int factor)
{
  auto fine = vtkSmartPointer<vtkImageData>::New();
  fine->CopyStructure(grid);
  int dimensions[3];
  grid->GetDimensions(dimensions);
  const double* spacing = grid->GetSpacing();
  fine->SetExtent(0, (dimensions[0] - 1) * factor, 0, (dimensions[1] - 1) * factor, 0,
    (dimensions[2] - 1) * factor);
  fine->SetSpacing(spacing[0] / factor, spacing[1] / factor, spacing[2] / factor);
  return fine;
}

/// det J at the fixed grid's points: every @a factor-th point of @a grid's measures.
std::vector<double> Determinants(
  vtkImageData* grid, int factor, vtkAbstractTransform* transform, int method, vtkImageData* fixed)
{
  vtkNew<vtkDeformationTransformSampler> sampler;
  vtkNew<vtkDeformationMeasures> measures;
  if (method == vtkDeformationMeasures::ANALYTIC)
  {
    measures->SetInputData(grid);
    measures->SetTransform(transform);
  }
  else
  {
    sampler->SetInputData(grid);
    sampler->SetTransform(transform);
    measures->SetInputConnection(sampler->GetOutputPort());
    measures->SetDerivativeMethod(method);
  }
  measures->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  measures->Update();
  vtkDataArray* det =
    measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::DeterminantArrayName());
  int fine[3], coarse[3];
  measures->GetOutput()->GetDimensions(fine);
  fixed->GetDimensions(coarse);
  std::vector<double> values;
  for (int k = 0; k < coarse[2]; ++k)
    for (int j = 0; j < coarse[1]; ++j)
      for (int i = 0; i < coarse[0]; ++i)
        values.push_back(
          det->GetTuple1((vtkIdType(k * factor) * fine[1] + j * factor) * fine[0] + i * factor));
  return values;
}

/// transformix -jac all's det J on the fixed grid, or empty without transformix.
std::vector<double> TransformixDeterminants(const std::string& directory)
{
  const std::string out = directory + "/benchmark-jacobian";
  const std::string command = "mkdir -p '" + out + "' && transformix -jac all -tp '" + directory +
    "/elastix/TransformParameters.0.txt' -out '" + out + "' > /dev/null 2>&1";
  std::string error;
  vtkSmartPointer<vtkImageData> jacobian = std::system(command.c_str()) == 0
    ? vtkDeformationIO::Read(out + "/spatialJacobian.mhd", error)
    : nullptr;
  std::vector<double> values;
  vtkDataArray* array = jacobian ? jacobian->GetPointData()->GetArray(0) : nullptr;
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    values.push_back(array->GetTuple1(i));
  }
  return values;
}
}

namespace
{
struct Route
{
  std::string Name;
  std::string Family; // the chart's series
  int Factor;         // the dense grid: the fixed grid refined this many times
  int Method;
  int Storage;
};

struct Measured
{
  Timing Frame;
  double CpuLargest = 0.0, CpuP99 = 0.0, ImageRms = 0.0, ImageLargest = 0.0;
};

std::pair<double, double> LargestAndP99(std::vector<double> errors)
{
  std::sort(errors.begin(), errors.end());
  return { errors.back(), errors[errors.size() * 99 / 100] };
}

Measured Measure(Scene& scene, const Route& route, vtkImageData* fixed,
  vtkAbstractTransform* transform, const std::vector<double>& truth,
  const std::vector<double>& exactImage, int frames)
{
  Measured m;
  vtkSmartPointer<vtkImageData> grid = Refined(fixed, route.Factor);
  scene.Mapper->SetFieldInputData(grid);
  scene.Deformation()->SetDerivativeMethod(route.Method);
  scene.Deformation()->SetGrowthStorage(route.Storage);
  m.Frame = scene.Time(frames);
  const std::vector<double> image = scene.Pixels();
  double sum = 0.0;
  for (size_t i = 0; i < image.size() && !exactImage.empty(); ++i)
  {
    const double d = std::abs(image[i] - exactImage[i]);
    sum += d * d;
    m.ImageLargest = std::max(m.ImageLargest, d);
  }
  m.ImageRms = exactImage.empty() ? 0.0 : std::sqrt(sum / image.size());
  if (!truth.empty())
  {
    std::vector<double> det = Determinants(grid, route.Factor, transform, route.Method, fixed);
    for (size_t i = 0; i < det.size(); ++i)
    {
      det[i] = std::abs(det[i] - truth[i]);
    }
    std::tie(m.CpuLargest, m.CpuP99) = LargestAndP99(det);
  }
  return m;
}

bool WriteChart(const std::vector<Route>& routes, const std::vector<Measured>& results, bool drawn,
  const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(900, 600);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(drawn ? "brain chain, focus alone: frame time against the image's error"
                        : "brain chain: frame time against det J's error (CPU)");
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per frame (median; llvmpipe)");
  chart->GetAxis(vtkAxis::LEFT)
    ->SetTitle(drawn ? "RMS against the exact render, same step"
                     : "largest |det J error| against transformix -jac");
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  const unsigned char palette[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 } };
  std::vector<std::string> families;
  for (const Route& route : routes)
  {
    if (std::find(families.begin(), families.end(), route.Family) == families.end())
    {
      families.push_back(route.Family);
    }
  }
  for (size_t f = 0; f < families.size(); ++f)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkFloatArray> time, error;
    time->SetName("ms");
    error->SetName(families[f].c_str());
    for (size_t r = 0; r < routes.size(); ++r)
    {
      if (routes[r].Family == families[f])
      {
        const double value = drawn ? results[r].ImageRms : results[r].CpuLargest;
        time->InsertNextValue(static_cast<float>(results[r].Frame.Median));
        error->InsertNextValue(static_cast<float>(std::max(value, 1e-9)));
      }
    }
    table->AddColumn(time);
    table->AddColumn(error);
    vtkPlot* plot =
      chart->AddPlot(time->GetNumberOfValues() > 1 ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(palette[f % 5][0], palette[f % 5][1], palette[f % 5][2], 255);
    plot->SetWidth(3.0);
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

void PrintFrameRows(Scene& scene, int frames)
{
  Property* p = scene.Deformation();
  const struct
  {
    const char* Name;
    std::function<void()> Select;
  } rows[] = {
    { "plain VTK (the anatomy alone)", [&] { scene.Volume->SetMapper(scene.Plain); } },
    { "dense: central h=1, half texture",
      [&]
      {
        scene.Volume->SetMapper(scene.Mapper);
        p->SetDerivativeMethod(vtkDeformationMeasures::CENTRAL_DIFFERENCES);
        p->SetGrowthStorage(Property::GROWTH_HALF_TEXTURE);
      } },
    { "exact at texels, float texture",
      [&]
      {
        p->SetDerivativeMethod(vtkDeformationMeasures::ANALYTIC);
        p->SetGrowthStorage(Property::GROWTH_FLOAT_TEXTURE);
      } },
    { "exact live, 64 node reads",
      [&]
      {
        p->SetGrowthStorage(Property::GROWTH_AUTOMATIC);
        p->BSplineFilteringOff();
      } },
    { "exact live, 24 filtered reads", [&] { p->BSplineFilteringOn(); } },
  };
  std::printf("| focus + VTK's scalar | ms (median [quartiles]) | x plain | x dense | blocks: "
              "visible, may fold, of |\n|---|---|---|---|---|\n");
  double plain = 0.0, dense = 0.0;
  for (const auto& row : rows)
  {
    row.Select();
    const Timing t = scene.Time(frames);
    plain = plain > 0.0 ? plain : t.Median;
    dense = dense > 0.0 || row.Name[0] != 'd' ? dense : t.Median;
    int blocks = 0, visible = 0, mayFold = 0;
    scene.Mapper->GetSkipGridCounts(blocks, visible, mayFold);
    std::printf("| %s | %.1f [%.1f, %.1f] | %.2f | %s | %d, %d, %d |\n", row.Name, t.Median, t.Low,
      t.High, t.Median / plain,
      dense > 0.0 ? std::to_string(t.Median / dense).substr(0, 4).c_str() : "", visible, mayFold,
      blocks);
  }
  p->BSplineFilteringOff();
}

void PrintErrorRows(Scene& scene, vtkImageData* fixed, vtkAbstractTransform* transform,
  const std::vector<double>& truth, int frames, const std::string& plot)
{
  using M = vtkDeformationMeasures;
  const double s = fixed->GetSpacing()[0];
  auto mm = [s](int factor) { return std::to_string(s / factor).substr(0, 4) + " mm"; };
  const std::vector<Route> routes = {
    { "exact live (64 node reads)", "exact live", 1, M::ANALYTIC, Property::GROWTH_AUTOMATIC },
    { "exact at " + mm(1) + " texels, float", "exact at texels", 1, M::ANALYTIC,
      Property::GROWTH_FLOAT_TEXTURE },
    { "dense central h=1 at " + mm(1), "dense central (half texture)", 1, M::CENTRAL_DIFFERENCES,
      Property::GROWTH_HALF_TEXTURE },
    { "dense central h=1 at " + mm(2), "dense central (half texture)", 2, M::CENTRAL_DIFFERENCES,
      Property::GROWTH_HALF_TEXTURE },
    { "dense central h=1 at " + mm(4), "dense central (half texture)", 4, M::CENTRAL_DIFFERENCES,
      Property::GROWTH_HALF_TEXTURE },
    { "dense Gaussian sigma 1 at " + mm(1), "dense Gaussian", 1, M::GAUSSIAN,
      Property::GROWTH_HALF_TEXTURE },
  };
  scene.Volume->SetMapper(scene.Mapper);
  scene.Mapper->SetInputConnection(vtkDeformationVolumeMapper::SCALAR_PORT, nullptr);
  scene.Deformation()->SetScalarTransferFunction(false);
  scene.Renderer->ResetCamera();
  std::printf("\n| focus alone | ms (median [quartiles]) | det J error, largest / p99 (CPU) | "
              "image RMS / largest vs exact |\n|---|---|---|---|\n");
  std::vector<double> exactImage;
  std::vector<Measured> results;
  for (const Route& route : routes)
  {
    results.push_back(Measure(scene, route, fixed, transform, truth, exactImage, frames));
    exactImage = exactImage.empty() ? scene.Pixels() : exactImage;
    const Measured& m = results.back();
    std::printf("| %s | %.1f [%.1f, %.1f] | %.2g / %.2g | %.2g / %.2g |\n", route.Name.c_str(),
      m.Frame.Median, m.Frame.Low, m.Frame.High, m.CpuLargest, m.CpuP99, m.ImageRms,
      m.ImageLargest);
  }
  if (!plot.empty())
  {
    const std::string stem = plot.substr(0, plot.rfind('.'));
    const bool written = WriteChart(routes, results, false, stem + "-cpu.png") &&
      WriteChart(routes, results, true, stem + "-drawn.png");
    std::printf("\ncharts: %s-cpu.png, %s-drawn.png%s\n", stem.c_str(), stem.c_str(),
      written ? "" : " (could not be written)");
  }
}

void PrintMemory(vtkAbstractTransform* transform, vtkImageData* fixed)
{
  // Both textures hold four floats per texel: the field one per point of
  // the reference grid, the coefficients one per node whatever the grid.
  vtkNew<vtkDeformationBSplineChain> chain;
  chain->SetTransform(transform);
  int nodes[3], points[3];
  chain->GetBSpline()->GetCoefficients()->GetDimensions(nodes);
  fixed->GetDimensions(points);
  const double coefficients = 16.0 * nodes[0] * nodes[1] * nodes[2];
  const double field = 16.0 * points[0] * points[1] * points[2];
  const double large = 16.0 * 512 * 512 * 512;
  std::printf("\nmemory: coefficient texture %d x %d x %d nodes, %.3f MB; dense field texture "
              "%d x %d x %d points, %.1f MB (%.0fx); at a 512^3 reference %.0f MB (%.0fx)\n",
    nodes[0], nodes[1], nodes[2], coefficients / 1e6, points[0], points[1], points[2], field / 1e6,
    field / coefficients, large / 1e6, large / coefficients);
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(
      stderr, "usage: BenchmarkExactTransform DIR [--frames N] [--size S] [--plot OUT.png]\n");
    return 2;
  }
  const std::string directory = argv[1];
  int frames = 24, size = 300;
  std::string plot;
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string option = argv[i];
    frames = option == "--frames" ? std::atoi(argv[i + 1]) : frames;
    size = option == "--size" ? std::atoi(argv[i + 1]) : size;
    plot = option == "--plot" ? argv[i + 1] : plot;
  }
  std::string error;
  vtkSmartPointer<vtkImageData> scalar = vtkDeformationIO::Read(directory + "/fixed.mha", error);
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName((directory + "/elastix/TransformParameters.0.txt").c_str());
  if (!scalar || !reader->Update())
  {
    std::fprintf(
      stderr, "BenchmarkExactTransform: %s%s\n", error.c_str(), reader->GetErrorMessage());
    return 1;
  }
  vtkNew<vtkImageData> fixed;
  fixed->CopyStructure(scalar);
  const double* spacing = scalar->GetSpacing();
  const double step = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  Scene scene;
  scene.Window->SetOffScreenRendering(1);
  scene.Window->SetSize(size, size);
  scene.Window->AddRenderer(scene.Renderer);
  scene.Renderer->SetBackground(1.0, 1.0, 1.0);
  StyleAnatomy(scalar, scene.Volume->GetProperty());
  scene.Renderer->AddVolume(scene.Volume);
  scene.Plain->SetInputData(scalar);
  scene.Mapper->SetInputData(scalar);
  scene.Mapper->SetFieldInputData(fixed);
  scene.Mapper->SetFieldTransform(reader->GetTransform());
  scene.Deformation()->SetScalarTransferFunction(true);
  for (vtkGPUVolumeRayCastMapper* m : { static_cast<vtkGPUVolumeRayCastMapper*>(scene.Plain),
         static_cast<vtkGPUVolumeRayCastMapper*>(scene.Mapper) })
  {
    m->AutoAdjustSampleDistancesOff();
    m->SetSampleDistance(step);
  }
  scene.Volume->SetMapper(scene.Plain);
  scene.Renderer->ResetCamera();
  scene.Renderer->GetActiveCamera()->Elevation(20.0);
  scene.Renderer->GetActiveCamera()->OrthogonalizeViewUp();
  std::printf("brain chain, %d x %d, step %.2f mm, %d orbit frames per row, one run\n\n", size,
    size, step, frames);
  PrintFrameRows(scene, frames);
  const std::vector<double> truth = TransformixDeterminants(directory);
  if (truth.empty())
  {
    std::printf("\n(no transformix: the CPU errors are not measured)\n");
  }
  PrintErrorRows(scene, fixed, reader->GetTransform(), truth, frames, plot);
  PrintMemory(reader->GetTransform(), fixed);
  return 0;
}
