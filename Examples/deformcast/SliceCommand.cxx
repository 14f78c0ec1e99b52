// deformcast slice: planes through the anatomy with a measure of the field
// over them, as registration users read them (vtkDeformationSliceView), to a
// PNG.
#include "CommandLine.h"

#include "TransformInputs.h"

#include "ProgressBar.h"
#include "SceneInputs.h"

#include "vtkDeformationHeadlessRendering.h"
#include "vtkDeformationMessageCapture.h"
#include "vtkDeformationSliceView.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace deformcast
{
namespace
{
std::vector<OptionSpec> WithTransformSpecs(std::vector<OptionSpec> specs)
{
  const std::vector<OptionSpec> transform = TransformSpecs();
  specs.insert(specs.begin() + 2, transform.begin(), transform.end());
  return specs;
}

const std::vector<OptionSpec> SliceOptions = WithTransformSpecs({
  { "--field", "FILE",
    "the displacement field: .vti, .mhd, .mha, .nii, .nii.gz (required, unless --transform "
    "or --preset)" },
  VectorFrameSpec(),
  { "--preset", "NAME",
    "a synthetic field instead of --field: fig2, fig6, knee (knee with its anatomy unless "
    "--scalar is given; default none)" },
  { "--scalar", "FILE", "the anatomy drawn in grey under the overlay (default none)" },
  { "--plane", "axial|coronal|sagittal|all",
    "the plane in the patient's LPS frame; all: the three side by side (default axial)" },
  { "--position", "MM", "where the plane lies along its normal, mm (default the field's centre)" },
  { "--index", "I",
    "the plane through the field's voxel plane I along the grid axis closest to the normal "
    "(default the field's centre)" },
  { "--overlay", "growth|logdet|det|magnitude|folds|none",
    "the measure drawn over the anatomy (default growth)" },
  { "--overlay-opacity", "A", "the overlay's opacity over the anatomy, in [0, 1] (default 0.7)" },
  { "--threshold", "T",
    "draw nothing of the overlay where |g|, |ln det J|, |det J - 1| or |u| is below T "
    "(default 0; folds are always drawn)" },
  FoldCriterionSpec(),
  { "--grid", "MM", "the lines of a grid every MM mm, moved by u in the plane (default off)" },
  { "--glyphs", "MM", "arrows of the in-plane u every MM mm (default off)" },
  { "--glyph-scale", "S",
    "arrow length per mm of u (default automatic: the longest arrow MM long)" },
  { "--isolines", "L1,L2,...", "isolines of |u| at these levels, mm (default none)" },
  { "--legend", "", "a colour legend with units, and notes on the lines (default off)" },
  { "--convention", "radiological|neurological",
    "radiological: the patient's right on the image's left (default radiological)" },
  { "--window", "W", "the anatomy's grey window (default: its 1st to 99th percentile)" },
  { "--level", "L", "the anatomy's grey level (default: the middle of those percentiles)" },
  { "--size", "W,H", "the size of each plane's image in pixels (default 400,400)" },
  { "-o", "OUT.png", "where to write the image (required)" },
  { "--help", "", "show this help" },
});

const char* const Help =
  "Writes one plane (or three) through the anatomy with the field's measure over it:\n"
  "growth, ln det J and det J on a diverging map from the shrinkage colour (yellow) to\n"
  "the growth colour (blue), |u| on ColorBrewer's sequential yellow-orange-brown, folds\n"
  "(det J <= 0 under --fold-criterion) in the fold colour, magenta. Orientation letters\n"
  "mark the image's edges. Planes are axis-aligned in the patient's LPS frame whatever\n"
  "the field's direction matrix; the measures are the central differences of\n"
  "'deformcast measures' over the whole field.\n\n";

int ParsePlane(const std::string& name)
{
  if (name == "axial")
  {
    return vtkDeformationSliceView::AXIAL;
  }
  if (name == "coronal")
  {
    return vtkDeformationSliceView::CORONAL;
  }
  if (name == "sagittal")
  {
    return vtkDeformationSliceView::SAGITTAL;
  }
  if (name == "all")
  {
    return -1;
  }
  throw UsageError(
    "slice: option --plane needs axial, coronal, sagittal or all, not '" + name + "'");
}

int ParseOverlay(const std::string& name)
{
  for (int overlay = vtkDeformationSliceView::OVERLAY_NONE;
       overlay <= vtkDeformationSliceView::OVERLAY_FOLDS; ++overlay)
  {
    if (name == vtkDeformationSliceView::GetOverlayName(overlay))
    {
      return overlay;
    }
  }
  throw UsageError("slice: option --overlay needs growth, logdet, det, magnitude, folds or "
                   "none, not '" +
    name + "'");
}

/// A length in mm > 0, for --grid and --glyphs.
double PositiveLength(const ParsedOptions& options, const std::string& name)
{
  const double value = options.GetNumber(name, 0.0);
  if (!(value > 0.0))
  {
    throw UsageError("slice: option " + name + " needs MM > 0, not '" + options.Get(name) + "'");
  }
  return value;
}

std::vector<double> ParseLevels(const ParsedOptions& options)
{
  const std::string text = options.Get("--isolines");
  std::vector<double> levels;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ','))
  {
    char* end = nullptr;
    const double level = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(level) || level <= 0.0)
    {
      throw UsageError(
        "slice: option --isolines needs levels > 0 in mm, comma-separated, not '" + text + "'");
    }
    levels.push_back(level);
  }
  if (levels.empty() || text.back() == ',')
  {
    throw UsageError(
      "slice: option --isolines needs levels > 0 in mm, comma-separated, not '" + text + "'");
  }
  return levels;
}

/// The field the options name, and, with --transform, its chain in @a transform.
vtkSmartPointer<vtkImageData> LoadSliceField(
  const ParsedOptions& options, std::string& name, TransformInput& transform)
{
  for (const char* source : { "--field", "--transform" })
  {
    if (options.Has(source) && options.Has("--preset"))
    {
      throw UsageError(std::string("slice: give ") + source + " FILE or --preset NAME, not both");
    }
  }
  if (!options.Has("--field") && !options.Has("--transform") && !options.Has("--preset"))
  {
    throw UsageError("slice: missing --field FILE (or --transform FILE)");
  }
  transform = ReadTransformInput(options, "slice");
  if (transform)
  {
    name = transform.Files;
    return SampleTransform(
      transform, "slice", "for the grid and the arrows (the measures are the transform's own)");
  }
  if (options.Has("--field"))
  {
    name = options.Get("--field");
    vtkSmartPointer<vtkImageData> field = ReadInput(options, name, "slice");
    field->GetPointData()->SetVectors(FindDisplacement(field, name, "slice"));
    return field;
  }
  name = "preset " + options.Get("--preset");
  return LoadPresetField(options.Get("--preset"), "slice");
}

void WriteSlicePng(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  vtkDeformationMessageCapture quiet;
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw UsageError("slice: '" + path + "': cannot write the image");
  }
}

/// Every option of slice but the inputs, checked before anything is read.
struct SliceSettings
{
  int Plane = 0;
  int Overlay = 0;
  double Opacity = 0.7;
  double Threshold = 0.0;
  int Criterion = 0;
  double Grid = 0.0;
  double Glyphs = 0.0;
  double GlyphScale = 0.0;
  std::vector<double> Levels;
  int Convention = 0;
  bool FixedWindow = false;
  double Window = 1.0;
  double Level = 0.0;
  bool Legend = false;
  int Size[2] = { 400, 400 };
  std::string Output;
};

/// The plane, and where it lies: --plane, --position, --index.
void ParsePlacement(const ParsedOptions& options, SliceSettings& settings)
{
  settings.Plane = ParsePlane(options.Get("--plane", "axial"));
  if (options.Has("--position") && options.Has("--index"))
  {
    throw UsageError("slice: give --position MM or --index I, not both");
  }
  if (settings.Plane < 0 && (options.Has("--position") || options.Has("--index")))
  {
    throw UsageError("slice: --plane all puts each plane through the field's centre: "
                     "--position and --index need one plane");
  }
}

/// What the planes draw: the overlay, its threshold, the lines.
void ParseLayers(const ParsedOptions& options, SliceSettings& settings)
{
  settings.Overlay = ParseOverlay(options.Get("--overlay", "growth"));
  settings.Opacity = options.GetNumber("--overlay-opacity", 0.7);
  if (!(settings.Opacity >= 0.0 && settings.Opacity <= 1.0))
  {
    throw UsageError("slice: option --overlay-opacity needs A in [0, 1], not '" +
      options.Get("--overlay-opacity") + "'");
  }
  settings.Threshold = options.GetNumber("--threshold", 0.0);
  if (!(settings.Threshold >= 0.0))
  {
    throw UsageError(
      "slice: option --threshold needs T >= 0, not '" + options.Get("--threshold") + "'");
  }
  settings.Criterion = ParseFoldCriterion(options);
  settings.Grid = options.Has("--grid") ? PositiveLength(options, "--grid") : 0.0;
  settings.Glyphs = options.Has("--glyphs") ? PositiveLength(options, "--glyphs") : 0.0;
  settings.GlyphScale =
    options.Has("--glyph-scale") ? PositiveLength(options, "--glyph-scale") : 0.0;
  settings.Levels = options.Has("--isolines") ? ParseLevels(options) : std::vector<double>();
}

/// How the picture looks and where it goes: the anatomy's grey window, the
/// convention, the legend, the size and -o.
void ParsePicture(const ParsedOptions& options, SliceSettings& settings)
{
  settings.Convention = options.GetChoice("--convention",
    { { "radiological", vtkDeformationSliceView::RADIOLOGICAL },
      { "neurological", vtkDeformationSliceView::NEUROLOGICAL } });
  if (options.Has("--window") != options.Has("--level"))
  {
    throw UsageError("slice: give --window W and --level L together");
  }
  settings.FixedWindow = options.Has("--window");
  settings.Window = options.GetNumber("--window", 1.0);
  settings.Level = options.GetNumber("--level", 0.0);
  if (settings.FixedWindow && !(settings.Window > 0.0))
  {
    throw UsageError("slice: option --window needs W > 0, not '" + options.Get("--window") + "'");
  }
  settings.Legend = options.Has("--legend");
  ParseImageSize(options, "slice", 400, settings.Size);
  if (!options.Has("-o"))
  {
    throw UsageError("slice: missing -o OUT.png");
  }
  settings.Output = options.Get("-o");
  const std::string& output = settings.Output;
  if (output.size() < 4 || output.compare(output.size() - 4, 4, ".png") != 0)
  {
    throw UsageError("slice: '" + output + "': unknown extension (the image is a .png)");
  }
}

/// Puts @a view's plane where --position or --index say (the field's centre
/// by default), inside the field.
void PlaceView(
  vtkDeformationSliceView* view, const ParsedOptions& options, const std::string& fieldName)
{
  const char* planeName = vtkDeformationSliceView::GetPlaneName(view->GetPlane());
  view->SetPosition(view->GetCentre());
  if (options.Has("--position"))
  {
    view->SetPosition(options.GetNumber("--position", 0.0));
  }
  if (options.Has("--index"))
  {
    const std::string text = options.Get("--index");
    char* end = nullptr;
    const long index = std::strtol(text.c_str(), &end, 10);
    double position = 0.0;
    if (text.empty() || *end != '\0' || !view->GetIndexPosition(static_cast<int>(index), &position))
    {
      throw UsageError("slice: '" + fieldName + "': --index " + text + " is not a voxel plane " +
        "of the field along the " + planeName + " plane's normal");
    }
    view->SetPosition(position);
  }
  double range[2];
  view->GetPositionRange(range);
  if (!(view->GetPosition() >= range[0] && view->GetPosition() <= range[1]))
  {
    std::ostringstream text;
    text << "slice: '" << fieldName << "': the " << planeName << " plane at " << view->GetPosition()
         << " mm lies outside the field (" << range[0] << " to " << range[1] << " mm along "
         << "xyz"[vtkDeformationSliceView::GetNormalAxis(view->GetPlane())] << ")";
    throw UsageError(text.str());
  }
}

/// @a view drawing what @a settings ask for; @a legend: this view carries it.
void ConfigureView(vtkDeformationSliceView* view, const SliceSettings& settings, bool legend)
{
  view->SetOverlay(settings.Overlay);
  view->SetOverlayOpacity(settings.Opacity);
  view->SetThreshold(settings.Threshold);
  view->SetFoldCriterion(settings.Criterion);
  view->SetGridSpacing(settings.Grid);
  view->SetGlyphSpacing(settings.Glyphs);
  view->SetGlyphScale(settings.GlyphScale);
  for (double isoline : settings.Levels)
  {
    view->AddIsolineLevel(isoline);
  }
  view->SetLegend(legend);
  view->SetConvention(settings.Convention);
  if (settings.FixedWindow)
  {
    view->AutomaticWindowLevelOff();
    view->SetWindow(settings.Window);
    view->SetLevel(settings.Level);
  }
}

/// The planes --plane names: one, or the three.
std::vector<int> SlicePlanes(int plane)
{
  if (plane >= 0)
  {
    return { plane };
  }
  return { vtkDeformationSliceView::AXIAL, vtkDeformationSliceView::CORONAL,
    vtkDeformationSliceView::SAGITTAL };
}

/// What the planes cut: the field (sampled from its chain, if a transform),
/// the anatomy, and the name errors give the field.
struct SliceInputs
{
  vtkSmartPointer<vtkImageData> Field;
  TransformInput Transform;
  vtkSmartPointer<vtkImageData> Scalar;
  std::string FieldName;
};

/// Plane @a i of @a count, populated in its own viewport of @a window.
vtkSmartPointer<vtkDeformationSliceView> AddPlaneView(vtkRenderWindow* window, size_t i,
  size_t count, int plane, const SliceInputs& inputs, const ParsedOptions& options,
  const SliceSettings& settings)
{
  const std::string& fieldName = inputs.FieldName;
  auto view = vtkSmartPointer<vtkDeformationSliceView>::New();
  view->SetFieldData(inputs.Field);
  view->SetFieldTransform(inputs.Transform.Transform());
  view->SetScalarData(inputs.Scalar);
  view->SetPlane(plane);
  PlaceView(view, options, fieldName);
  // One legend for the three planes: at the right of the last.
  ConfigureView(view, settings, settings.Legend && i + 1 == count);
  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(
    static_cast<double>(i) / count, 0.0, static_cast<double>(i + 1) / count, 1.0);
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(renderer);
  vtkDeformationMessageCapture capture;
  {
    ProgressBar progress(
      std::string("slicing (") + vtkDeformationSliceView::GetPlaneName(plane) + ")");
    view->Populate(renderer);
  }
  if (capture.HasError())
  {
    throw UsageError("slice: '" + fieldName + "': " + capture.GetFirstMessage());
  }
  return view;
}
}

int RunSlice(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("slice", SliceOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast slice (--field FILE | --transform FILE...) [--scalar FILE] "
                 "[--plane axial|coronal|sagittal|all] [--position MM | --index I] "
                 "[--overlay NAME] [options] -o OUT.png\n\n"
              << Help << DescribeOptions(SliceOptions);
    return 0;
  }
  // Options first, so that bad usage costs no reading.
  SliceSettings settings;
  ParsePlacement(options, settings);
  ParseLayers(options, settings);
  ParsePicture(options, settings);

  SliceInputs inputs;
  inputs.Field = LoadSliceField(options, inputs.FieldName, inputs.Transform);
  inputs.Scalar = LoadAnatomy(options, "slice");
  std::string noDisplay;
  if (!vtkDeformationHeadlessRendering::Prepare(&noDisplay))
  {
    throw UsageError("slice: " + noDisplay);
  }
  const std::vector<int> planes = SlicePlanes(settings.Plane);
  vtkNew<vtkRenderWindow> renderWindow;
  renderWindow->SetOffScreenRendering(1);
  renderWindow->SetSize(settings.Size[0] * static_cast<int>(planes.size()), settings.Size[1]);
  std::vector<vtkSmartPointer<vtkDeformationSliceView>> views;
  for (size_t i = 0; i < planes.size(); ++i)
  {
    views.push_back(
      AddPlaneView(renderWindow, i, planes.size(), planes[i], inputs, options, settings));
  }
  {
    vtkDeformationMessageCapture capture;
    ProgressBar progress("rendering");
    renderWindow->Render();
    if (capture.HasError())
    {
      throw UsageError("slice: " + capture.GetFirstMessage());
    }
  }
  WriteSlicePng(renderWindow, settings.Output);
  std::cout << "wrote " << settings.Output << "\n";
  return 0;
}
}
