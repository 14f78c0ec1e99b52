// deformcast render: an offscreen render of a deformation scene to a PNG.
#include "CommandLine.h"

#include "CameraOptions.h"
#include "ColourLegend.h"
#include "FocusThreshold.h"
#include "OutputSequence.h"
#include "ProgressBar.h"
#include "SceneInputs.h"
#include "TissueMask.h"
#include "TransformInputs.h"

#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationHeadlessRendering.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationMessageCapture.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace deformcast
{
namespace
{
std::vector<OptionSpec> MakeRenderOptions()
{
  std::vector<OptionSpec> specs = {
    { "--scalar", "FILE", "anatomy, the context (.vti .mhd .mha .nii .nii.gz; default none)" },
    { "--field", "FILE", "displacement field (3 components, physical units; default none)" },
    VectorFrameSpec(),
    { "--preset", "NAME",
      "synthetic field instead: fig2, fig6, knee (with its anatomy unless --scalar is given; "
      "with --overlay 3, the default scene; default fig2 unless --field, --transform or "
      "--scalar is given)" },
    { "--focus", "growth|magnitude", "what the focus shows (default growth)" },
  };
  for (const auto& group : { TransformSpecs(), DerivativeOptions::Specs(true) })
  {
    specs.insert(specs.end(), group.begin(), group.end());
  }
  specs.insert(specs.end(),
    {
      { "--threshold", "T",
        "growth |g| (or magnitude) where features start (default 0.1, or half the field's "
        "largest |g| over the mask where that is lower; magnitude: 30% of the largest)" },
      { "--opacity", "A", "feature opacity per unit length (default 0.5)" },
      { "--threshold-full", "F",
        "where the opacity reaches --opacity, above --threshold (default 3 x the threshold; "
        "close to it, features read as surfaces, which suits --stripes)" },
      { "--limb-darkening", "L", "rim darkening in [0, 1] (default 0.6; 0 off)" },
      { "--no-folds", "", "do not flag folding (det J <= 0) in its own colour" },
      FoldCriterionSpec(),
      { "--shrink-color", "R,G,B", "shrinkage colour (default yellow)" },
      { "--grow-color", "R,G,B", "growth colour (default blue)" },
      { "--magnitude-color", "R,G,B", "magnitude colour (default orange)" },
      { "--no-contours", "", "no contours (static context) from the anatomy" },
      { "--contour-sharpness", "K", "contourness exponent kappa >= 1 (default 8)" },
      { "--contour-color", "R,G,B", "contour colour (default dark grey)" },
      { "--contour-opacity", "A", "contour opacity per unit length (default 0.3)" },
      { "--contour-threshold", "A,B",
        "contourness where contours start and reach full opacity and interest "
        "(default 0.01,0.05)" },
      { "--morph", "T", "context sampled at p + T u(p); outside [0, 1] a caricature (default 0)" },
      { "--overlay", "T1", "also the contours at p + T1 u(p), in their own colour (default off)" },
      { "--overlay-color", "R,G,B", "colour of the overlaid contours (default orange-red)" },
      { "--smear-length", "L",
        "also noise smeared along u over p + lambda u(p), lambda in [0, L] (dynamic context; "
        "default off)" },
      { "--smear-samples", "N", "values of lambda the smear samples, 1 to 64 (default 8)" },
      { "--smear-seed", "S", "seed of the smear's noise (default 1)" },
      { "--smear-density", "D",
        "spots per noise texel (half the field's spacing), in [0, 1] (default 0.004)" },
      { "--smear-color", "R,G,B", "colour of the smears (default grey-green)" },
      { "--smear-opacity", "A", "smear opacity per unit length (default 0.6)" },
      { "--stripes", "", "stripes along u on the focus's surfaces (paper fig. 6)" },
      { "--stripe-width", "W", "stripe width in physical units (default 2)" },
      { "--stripe-color", "angle|magnitude|R,G,B",
        "stripe colour: by the angle between u and the surface, by |u| (blue low, orange "
        "high), or fixed (default dark grey)" },
      { "--stripe-magnitude-max", "M",
        "|u| at the orange end of the magnitude colours "
        "(default: the field's largest)" },
      { "--lighting", "", "Phong lighting of the focus and the contours" },
      { "--light-azimuth", "DEG",
        "light direction's azimuth from the camera's (default 0: a "
        "headlight)" },
      { "--light-elevation", "DEG", "light direction's elevation from the camera's (default 0)" },
      { "--ambient", "A", "ambient lighting coefficient in [0, 1] (default 0.3)" },
      { "--diffuse", "D", "diffuse lighting coefficient in [0, 1] (default 0.7)" },
      { "--specular", "S", "specular lighting coefficient in [0, 1] (default 0.3)" },
      { "--specular-power", "P", "specular exponent in [1, 128] (default 20)" },
      { "--focus-interest", "A,B",
        "focus interest ramp on |g| (default 0.1,0.3; start it below --threshold for an empty "
        "shell around features)" },
      { "--focus-weight", "W", "focus interest weight (default 0.8)" },
      { "--context-weight", "W", "contour interest weight (default 1, above the focus)" },
      { "--dynamic-interest", "A,B",
        "overlay and smear (dynamic context) interest ramp on |u|, physical units (default "
        "0.5,2)" },
      { "--dynamic-weight", "W",
        "overlay and smear interest weight (default 0.6, below the focus)" },
      { "--scalar-transfer-function", "",
        "also draw the anatomy with VTK's transfer functions (a faint grey ramp)" },
      { "--scalar-opacity", "A",
        "largest opacity of the anatomy's transfer function (default 0.05)" },
      { "--jitter", "", "jitter ray starts against wood-grain artefacts" },
      { "--sample-distance", "D", "ray step in physical units (default: VTK's, from the spacing)" },
      { "--growth-storage", "auto|live|half|float",
        "where growth comes from: a half- or float-texture of det J - 1 computed once, or "
        "central differences at every sample (default auto: the half texture)" },
      { "--scalar-gradient", "auto|live|texture",
        "where the contours read the anatomy's gradient: a texture built once, or seven fetches "
        "at every sample (default auto: the texture where it fits the GPU memory)" },
      { "--background", "R,G,B", "background colour (default white)" },
      { "--size", "W,H", "image size in pixels (default 300,300)" },
      { "-o", "OUT.png", "where to write the image (required)" },
      { "--help", "", "show this help" },
    });
  // Camera, frame sequences, legend and mask have units of their own; their
  // options go before -o and --help.
  for (const std::vector<OptionSpec>& group :
    { CameraSpecs(), SequenceSpecs(), LegendSpecs(), MaskSpecs() })
  {
    specs.insert(specs.end() - 2, group.begin(), group.end());
  }
  return specs;
}

const std::vector<OptionSpec> RenderOptions = MakeRenderOptions();

/**
 * The transform drawn by @a mapper: exactly where it is a linear + B-spline
 * chain, and sampled once onto the reference grid for what reads u; that
 * field, for the legend and the mask.
 */
vtkSmartPointer<vtkImageData> DrawTransform(
  const TransformInput& input, vtkDeformationVolumeMapper* mapper)
{
  // --method (analytic by default with --transform) as Configure set it.
  vtkDeformationVolumeProperty* property = mapper->GetDeformationProperty();
  const int method = property->GetDerivativeMethod();
  mapper->SetFieldInputData(input.Grid);
  mapper->SetFieldTransform(input.Transform());
  property->SetDerivativeMethod(method);
  vtkNew<vtkDeformationBSplineChain> chain;
  int size[3];
  input.Grid->GetDimensions(size);
  std::cerr << "deformcast: render: " << input.Files << " sampled once onto a dense field on "
            << input.GridName << ", " << size[0] << " x " << size[1] << " x " << size[2]
            << " points"
            << (chain->SetTransform(input.Transform())
                   ? "; the ray caster evaluates its Jacobian exactly at every sample, from the "
                     "B-spline's coefficients (--method analytic)"
                   : "")
            << "\n";
  vtkDeformationMessageCapture capture;
  ProgressBar progress("sampling the transform");
  mapper->GetInputAlgorithm(vtkDeformationVolumeMapper::FIELD_PORT, 0)->Update();
  if (capture.HasError())
  {
    throw UsageError("render: " + input.Files + ": " + capture.GetFirstMessage());
  }
  return mapper->GetFieldInput();
}

/// The field the mapper draws (on its field port), or null for the scalar alone.
vtkSmartPointer<vtkImageData> LoadField(
  const ParsedOptions& options, vtkDeformationVolumeMapper* mapper)
{
  for (const char* source : { "--field", "--transform" })
  {
    if (options.Has(source) && options.Has("--preset"))
    {
      throw UsageError(std::string("render: give ") + source + " FILE or --preset NAME, not both");
    }
  }
  if (const TransformInput transform = ReadTransformInput(options, "render"))
  {
    return DrawTransform(transform, mapper);
  }
  vtkSmartPointer<vtkImageData> field;
  if (options.Has("--field"))
  {
    const std::string path = options.Get("--field");
    field = ReadInput(options, path, "render");
    // The mapper draws the active vectors: make them the array chosen here.
    field->GetPointData()->SetVectors(FindDisplacement(field, path, "render"));
  }
  else if (options.Has("--preset") || !options.Has("--scalar"))
  {
    field = LoadPresetField(options.Get("--preset", "fig2"), "render");
  }
  if (field)
  {
    mapper->SetFieldInputData(field);
  }
  return field;
}

// The anatomy as VTK draws it: a faint grey ramp over its range.
void StyleScalar(vtkImageData* scalar, double opacity, vtkVolumeProperty* property)
{
  double range[2];
  scalar->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkPiecewiseFunction> opacityFunction;
  opacityFunction->AddPoint(range[0], 0.0);
  opacityFunction->AddPoint(range[0] + 0.25 * (range[1] - range[0]), 0.0);
  opacityFunction->AddPoint(range[1], opacity);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.3, 0.3, 0.3);
  color->AddRGBPoint(range[1], 0.9, 0.9, 0.9);
  property->SetScalarOpacity(opacityFunction);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
}

/// "a,b" with a <= b, both finite.
void GetPair(const ParsedOptions& options, const std::string& name, double pair[2])
{
  const std::string text = options.Get(name);
  const size_t comma = text.find(',');
  char* end = nullptr;
  bool ok = comma != std::string::npos;
  if (ok)
  {
    pair[0] = std::strtod(text.c_str(), &end);
    ok = end == text.c_str() + comma;
  }
  if (ok)
  {
    pair[1] = std::strtod(text.c_str() + comma + 1, &end);
    ok = *end == '\0' && std::isfinite(pair[0]) && std::isfinite(pair[1]) && pair[0] <= pair[1];
  }
  if (!ok)
  {
    throw UsageError("render: option " + name + " needs A,B with A <= B, not '" + text + "'");
  }
}

double GetBounded(const ParsedOptions& options, const std::string& name, double fallback,
  double lowest, double highest, const std::string& what)
{
  const double value = options.GetNumber(name, fallback);
  if (!(value >= lowest && value <= highest))
  {
    throw UsageError(
      "render: option " + name + " needs " + what + ", not '" + options.Get(name) + "'");
  }
  return value;
}

int GetWholeBounded(const ParsedOptions& options, const std::string& name, int fallback, int lowest,
  int highest, const std::string& what)
{
  const double value = GetBounded(options, name, fallback, lowest, highest, what);
  if (value != std::floor(value))
  {
    throw UsageError(
      "render: option " + name + " needs " + what + ", not '" + options.Get(name) + "'");
  }
  return static_cast<int>(value);
}

void ConfigureSmear(const ParsedOptions& options, vtkDeformationVolumeProperty* property)
{
  property->SetSmear(options.Has("--smear-length"));
  property->SetSmearLength(GetBounded(
    options, "--smear-length", property->GetSmearLength(), 0.0, 1.0e3, "L in [0, 1000]"));
  property->SetSmearSamples(GetWholeBounded(
    options, "--smear-samples", property->GetSmearSamples(), 1, 64, "a whole N in [1, 64]"));
  property->SetSmearSeed(GetWholeBounded(
    options, "--smear-seed", property->GetSmearSeed(), -2147483647, 2147483647, "a whole number"));
  property->SetSmearDensity(
    GetBounded(options, "--smear-density", property->GetSmearDensity(), 0.0, 1.0, "D in [0, 1]"));
  if (options.Has("--smear-color"))
  {
    double rgb[3];
    options.GetColor("--smear-color", rgb);
    property->SetSmearColor(rgb);
  }
  property->SetSmearOpacity(
    GetBounded(options, "--smear-opacity", property->GetSmearOpacity(), 0.0, 1.0e6, "A >= 0"));
}

void ConfigureSurfaces(const ParsedOptions& options, vtkDeformationVolumeProperty* property)
{
  property->SetStripes(options.Has("--stripes"));
  property->SetStripeWidth(
    GetBounded(options, "--stripe-width", property->GetStripeWidth(), 1.0e-6, 1.0e6, "W > 0"));
  const std::string coloring = options.Get("--stripe-color", "");
  if (coloring == "angle")
  {
    property->SetStripeColoringToAngle();
  }
  else if (coloring == "magnitude")
  {
    property->SetStripeColoringToMagnitude();
  }
  else if (!coloring.empty())
  {
    double rgb[3];
    options.GetColor("--stripe-color", rgb);
    property->SetStripeColor(rgb);
  }
  property->SetStripeMagnitudeMaximum(GetBounded(options, "--stripe-magnitude-max",
    property->GetStripeMagnitudeMaximum(), 0.0, 1.0e12, "M >= 0"));
  property->SetLighting(options.Has("--lighting"));
  property->SetAmbient(
    GetBounded(options, "--ambient", property->GetAmbient(), 0.0, 1.0, "A in [0, 1]"));
  property->SetDiffuse(
    GetBounded(options, "--diffuse", property->GetDiffuse(), 0.0, 1.0, "D in [0, 1]"));
  property->SetSpecular(
    GetBounded(options, "--specular", property->GetSpecular(), 0.0, 1.0, "S in [0, 1]"));
  property->SetSpecularPower(GetBounded(
    options, "--specular-power", property->GetSpecularPower(), 1.0, 128.0, "P in [1, 128]"));
}

/// The headlight, or a camera light that many degrees off it.
void ConfigureLight(const ParsedOptions& options, vtkRenderer* renderer)
{
  if (!options.Has("--light-azimuth") && !options.Has("--light-elevation"))
  {
    return;
  }
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetDirectionAngle(
    options.GetNumber("--light-elevation", 0.0), options.GetNumber("--light-azimuth", 0.0));
  renderer->AddLight(light);
}

void ConfigureContext(const ParsedOptions& options, vtkDeformationVolumeProperty* property)
{
  ConfigureSmear(options, property);
  property->SetStaticContext(!options.Has("--no-contours"));
  property->SetScalarTransferFunction(options.Has("--scalar-transfer-function"));
  property->SetContourSharpness(GetBounded(
    options, "--contour-sharpness", property->GetContourSharpness(), 1.0, 1.0e3, "K in [1, 1000]"));
  double rgb[3];
  if (options.Has("--contour-color"))
  {
    options.GetColor("--contour-color", rgb);
    property->SetContourColor(rgb);
  }
  if (options.Has("--contour-threshold") || options.Has("--contour-opacity"))
  {
    double threshold[2] = { 0.01, 0.05 };
    if (options.Has("--contour-threshold"))
    {
      GetPair(options, "--contour-threshold", threshold);
    }
    const double opacity = GetBounded(options, "--contour-opacity", 0.3, 0.0, 1.0, "A in [0, 1]");
    property->SetContourOpacity(vtkDeformationVolumeProperty::OpacityRamp(threshold[0],
      std::max(threshold[1], threshold[0] + 1e-6), opacity, std::max(1.0, threshold[1] + 1e-6)));
    property->SetStaticContextInterest(threshold);
  }
  property->SetMorph(GetBounded(options, "--morph", 0.0, -1.0e3, 1.0e3, "T in [-1000, 1000]"));
  property->SetOverlay(options.Has("--overlay"));
  property->SetOverlayMorph(
    GetBounded(options, "--overlay", 1.0, -1.0e3, 1.0e3, "T1 in [-1000, 1000]"));
  if (options.Has("--overlay-color"))
  {
    options.GetColor("--overlay-color", rgb);
    property->SetOverlayColor(rgb);
  }
  if (options.Has("--focus-interest"))
  {
    double interest[2];
    GetPair(options, "--focus-interest", interest);
    property->SetFocusInterest(interest);
  }
  property->SetFocusWeight(
    GetBounded(options, "--focus-weight", property->GetFocusWeight(), 0.0, 1.0e6, "W >= 0"));
  property->SetStaticContextWeight(GetBounded(
    options, "--context-weight", property->GetStaticContextWeight(), 0.0, 1.0e6, "W >= 0"));
  if (options.Has("--dynamic-interest"))
  {
    double interest[2];
    GetPair(options, "--dynamic-interest", interest);
    property->SetDynamicContextInterest(interest);
  }
  property->SetDynamicContextWeight(GetBounded(
    options, "--dynamic-weight", property->GetDynamicContextWeight(), 0.0, 1.0e6, "W >= 0"));
}

void Configure(const ParsedOptions& options, vtkDeformationVolumeProperty* property)
{
  ConfigureContext(options, property);
  ConfigureSurfaces(options, property);
  property->SetFocusMeasure(options.GetChoice("--focus",
    { { "growth", vtkDeformationVolumeProperty::GROWTH },
      { "magnitude", vtkDeformationVolumeProperty::MAGNITUDE } }));
  DerivativeOptions::Parse(options, "render", options.Has("--transform")).ApplyTo(property);
  property->SetShowFolds(!options.Has("--no-folds"));
  property->SetFoldCriterion(ParseFoldCriterion(options));
  property->SetGrowthStorage(options.GetChoice("--growth-storage",
    { { "auto", vtkDeformationVolumeProperty::GROWTH_AUTOMATIC },
      { "live", vtkDeformationVolumeProperty::GROWTH_LIVE },
      { "half", vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE },
      { "float", vtkDeformationVolumeProperty::GROWTH_FLOAT_TEXTURE } }));
  property->SetScalarGradientStorage(options.GetChoice("--scalar-gradient",
    { { "auto", vtkDeformationVolumeProperty::SCALAR_GRADIENT_AUTOMATIC },
      { "live", vtkDeformationVolumeProperty::SCALAR_GRADIENT_LIVE },
      { "texture", vtkDeformationVolumeProperty::SCALAR_GRADIENT_TEXTURE } }));
  const double limb = options.GetNumber("--limb-darkening", property->GetLimbDarkening());
  if (limb < 0.0 || limb > 1.0)
  {
    throw UsageError("render: option --limb-darkening needs L in [0, 1], not '" +
      options.Get("--limb-darkening") + "'");
  }
  property->SetLimbDarkening(limb);
  double rgb[3];
  if (options.Has("--shrink-color"))
  {
    options.GetColor("--shrink-color", rgb);
    property->SetShrinkageColor(rgb);
  }
  if (options.Has("--grow-color"))
  {
    options.GetColor("--grow-color", rgb);
    property->SetGrowthColor(rgb);
  }
  if (options.Has("--magnitude-color"))
  {
    options.GetColor("--magnitude-color", rgb);
    property->SetMagnitudeColor(rgb);
  }

  const double opacity = options.GetNumber("--opacity", 0.5);
  if (opacity < 0.0 || opacity > 1.0)
  {
    throw UsageError(
      "render: option --opacity needs A in [0, 1], not '" + options.Get("--opacity") + "'");
  }
}
}

/**
 * The default scene, paper fig. 4's integration: the knee's focus among its
 * contours (static context) and its contours deformed to t1 = 3 (dynamic
 * context). Options given on the command line come after, so they win.
 */
std::vector<std::string> WithDefaultScene(const std::vector<std::string>& arguments)
{
  const ParsedOptions given("render", RenderOptions, arguments);
  if (given.Has("--field") || given.Has("--transform") || given.Has("--preset") ||
    given.Has("--scalar"))
  {
    return arguments;
  }
  std::vector<std::string> withDefaults = { "--preset", "knee", "--overlay", "3" };
  withDefaults.insert(withDefaults.end(), arguments.begin(), arguments.end());
  return withDefaults;
}

namespace
{
/// The volume: the anatomy (VTK's faint grey ramp) on port 0 where there
/// is one, jitter and the sample distance.
void SetUpVolume(const ParsedOptions& options, vtkImageData* scalar,
  vtkDeformationVolumeMapper* mapper, vtkVolume* volume)
{
  volume->SetMapper(mapper);
  if (scalar)
  {
    mapper->SetInputData(scalar);
    StyleScalar(scalar, options.GetNumber("--scalar-opacity", 0.05), volume->GetProperty());
  }
  mapper->SetUseJittering(options.Has("--jitter"));
  if (options.Has("--sample-distance"))
  {
    const double distance = options.GetNumber("--sample-distance", 1.0);
    if (!(distance > 0.0))
    {
      throw UsageError("render: option --sample-distance needs D > 0, not '" +
        options.Get("--sample-distance") + "'");
    }
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetSampleDistance(distance);
  }
}

/// The renderer and its offscreen window: background, light, size.
void SetUpWindow(const ParsedOptions& options, vtkVolume* volume, const int size[2],
  vtkRenderer* renderer, vtkRenderWindow* window)
{
  renderer->AddVolume(volume);
  double background[3] = { 1.0, 1.0, 1.0 };
  if (options.Has("--background"))
  {
    options.GetColor("--background", background);
  }
  renderer->SetBackground(background);
  ConfigureLight(options, renderer);
  window->SetOffScreenRendering(1);
  window->SetSize(size[0], size[1]);
  window->AddRenderer(renderer);
}

/// The first frame, with the legend and the camera. What the mapper finds
/// wrong with the data becomes one line and exit 2 (the camera's reset
/// already runs the mapper's input pipeline); warnings (grids that overlap
/// only partly) still yield the image.
void RenderFirstFrame(const ParsedOptions& options, vtkImageData* field,
  vtkDeformationVolumeMapper* mapper, vtkRenderer* renderer, vtkRenderWindow* window)
{
  vtkDeformationMessageCapture capture;
  AddLegend(options, mapper->GetDeformationProperty(),
    field ? field->GetPointData()->GetVectors()->GetMaxNorm() : 0.0, renderer);
  // The leg stands along z: seen from the side, as the paper's fig. 4.
  ApplyCamera(options, renderer, options.Get("--preset", "") == "knee");
  {
    ProgressBar progress("uploading and rendering");
    window->Render();
  }
  if (capture.HasError())
  {
    throw UsageError("render: " + capture.GetFirstMessage());
  }
  if (!capture.GetFirstMessage().empty())
  {
    std::cerr << "render: warning: " << capture.GetFirstMessage() << "\n";
  }
}
}

int RunRender(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("render", RenderOptions, WithDefaultScene(arguments));
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast render [--scalar FILE] [--field FILE | --transform FILE... | "
                 "--preset NAME] "
                 "[options] -o OUT.png\n\nWith no input it renders the default scene, "
                 "--preset knee --overlay 3: focus, contours and deformed contours.\n\n"
              << DescribeOptions(RenderOptions);
    return 0;
  }
  if (!options.Has("-o"))
  {
    throw UsageError("render: missing -o OUT.png");
  }
  int size[2];
  ParseImageSize(options, "render", 300, size);
  vtkNew<vtkDeformationVolumeMapper> mapper;
  Configure(options, mapper->GetDeformationProperty());
  vtkSmartPointer<vtkImageData> scalar = LoadAnatomy(options, "render");
  vtkSmartPointer<vtkImageData> field = LoadField(options, mapper);
  const OutputSequence sequence = OutputSequence::Parse(options, scalar != nullptr);
  ApplyMask(options, scalar, field, mapper);
  ApplyFocusThreshold(options, field, mapper->GetMaskInput(), mapper->GetDeformationProperty());
  std::string noDisplay;
  if (!vtkDeformationHeadlessRendering::Prepare(&noDisplay))
  {
    throw UsageError("render: " + noDisplay);
  }

  vtkNew<vtkVolume> volume;
  SetUpVolume(options, scalar, mapper, volume);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  SetUpWindow(options, volume, size, renderer, window);
  RenderFirstFrame(options, field, mapper, renderer, window);
  for (const std::string& written :
    sequence.Write(options.Get("-o"), window, renderer, mapper->GetDeformationProperty()))
  {
    std::cout << "wrote " << written << "\n";
  }
  return 0;
}
}
