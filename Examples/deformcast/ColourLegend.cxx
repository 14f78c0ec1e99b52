#include "ColourLegend.h"

#include "vtkDeformationVolumeProperty.h"

#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace deformcast
{
namespace
{
constexpr int Entries = 256;
/// The share of the image's width the legend's strip takes, and the fewest
/// pixels its labels need.
constexpr double LegendWidth = 0.22;
constexpr int LegendPixels = 64;

/// The ramp's opacity at @a value relative to its largest: how strongly a
/// feature of that value shows over the background.
double Visibility(vtkPiecewiseFunction* opacity, double value, double largest)
{
  return largest > 0.0 ? std::min(1.0, opacity->GetValue(value) / largest) : 1.0;
}

double LargestOpacity(vtkPiecewiseFunction* opacity, double range[2])
{
  double largest = 0.0;
  for (int i = 0; i <= Entries; ++i)
  {
    largest = std::max(largest, opacity->GetValue(range[0] + (range[1] - range[0]) * i / Entries));
  }
  return largest;
}

void Blend(const double background[3], const double colour[3], double weight, double rgba[4])
{
  for (int c = 0; c < 3; ++c)
  {
    rgba[c] = background[c] + (colour[c] - background[c]) * weight;
  }
  rgba[3] = 1.0;
}

/// The focus's colours as the eye sees them over @a background: growth
/// and shrinkage over [-1, 1], or |u| over [0, @a largestMagnitude].
vtkSmartPointer<vtkLookupTable> FocusColours(
  vtkDeformationVolumeProperty* property, double largestMagnitude, const double background[3])
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(Entries);
  double rgba[4];
  if (property->GetFocusMeasure() == vtkDeformationVolumeProperty::GROWTH)
  {
    vtkPiecewiseFunction* opacity = property->GetGrowthOpacity();
    double range[2] = { 0.0, 1.0 };
    const double largest = LargestOpacity(opacity, range);
    table->SetTableRange(-1.0, 1.0);
    for (int i = 0; i < Entries; ++i)
    {
      const double g = -1.0 + 2.0 * (i + 0.5) / Entries;
      Blend(background, g < 0.0 ? property->GetShrinkageColor() : property->GetGrowthColor(),
        Visibility(opacity, std::abs(g), largest), rgba);
      table->SetTableValue(i, rgba);
    }
    return table;
  }
  double range[2] = { 0.0, std::max(largestMagnitude, 1e-12) };
  vtkSmartPointer<vtkPiecewiseFunction> opacity = property->GetMagnitudeOpacity();
  if (!opacity)
  {
    // The focus's own default: from 30% to 100% of the largest |u|.
    opacity = vtkDeformationVolumeProperty::OpacityRamp(0.3 * range[1], range[1], 0.5, range[1]);
  }
  const double largest = LargestOpacity(opacity, range);
  table->SetTableRange(range);
  for (int i = 0; i < Entries; ++i)
  {
    const double magnitude = range[1] * (i + 0.5) / Entries;
    Blend(background, property->GetMagnitudeColor(), Visibility(opacity, magnitude, largest), rgba);
    table->SetTableValue(i, rgba);
  }
  return table;
}

/// A strip of its own at the right of @a renderer, so that the legend never
/// covers the volume; the camera, reset after this, fits the volume to what
/// is left.
vtkRenderer* AddLegendStrip(vtkRenderer* renderer, const double background[3])
{
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double width = std::min(0.5, std::max(LegendWidth, double(LegendPixels) / size[0]));
  renderer->SetViewport(0.0, 0.0, 1.0 - width, 1.0);
  vtkNew<vtkRenderer> strip;
  strip->SetViewport(1.0 - width, 0.0, 1.0, 1.0);
  strip->SetBackground(background);
  strip->InteractiveOff();
  renderer->GetRenderWindow()->AddRenderer(strip);
  return strip;
}

/// Centred text in @a strip at (0.5, @a height) of its viewport.
void AddStripText(
  vtkRenderer* strip, const char* text, const double colour[3], int size, double height)
{
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text);
  actor->GetTextProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetTextProperty()->SetFontSize(size);
  actor->GetTextProperty()->SetJustificationToCentered();
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->SetPosition(0.5, height);
  strip->AddViewProp(actor);
}
}

std::vector<OptionSpec> LegendSpecs()
{
  return { { "--legend", "",
    "add a colour bar: shrinkage to growth over g in [-1, 1] (or |u| for --focus "
    "magnitude) as the features show, and the fold colour (default off)" } };
}

void AddLegend(const ParsedOptions& options, vtkDeformationVolumeProperty* property,
  double largestMagnitude, vtkRenderer* renderer)
{
  if (!options.Has("--legend"))
  {
    return;
  }
  double background[3];
  renderer->GetBackground(background);
  const bool growth = property->GetFocusMeasure() == vtkDeformationVolumeProperty::GROWTH;
  vtkRenderer* strip = AddLegendStrip(renderer, background);
  // Dark text on a light background, light on a dark one.
  const double brightness = (background[0] + background[1] + background[2]) / 3.0;
  const double ink = brightness > 0.5 ? 0.0 : 1.0;
  const double inkColour[3] = { ink, ink, ink };
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(FocusColours(property, largestMagnitude, background));
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat(growth ? "%-#4.1f" : "%-#6.3g");
  bar->SetMaximumNumberOfColors(Entries);
  // Its labels on its left, so that they stay in the strip.
  bar->SetTextPositionToPrecedeScalarBar();
  bar->SetPosition(0.05, 0.14);
  bar->SetWidth(0.85);
  bar->SetHeight(0.7);
  bar->SetBarRatio(0.35);
  bar->DrawFrameOn();
  bar->GetFrameProperty()->SetColor(ink, ink, ink);
  vtkTextProperty* labels = bar->GetLabelTextProperty();
  labels->SetColor(ink, ink, ink);
  labels->ShadowOff();
  labels->BoldOff();
  labels->ItalicOff();
  bar->UnconstrainedFontSizeOn();
  labels->SetFontSize(10);
  strip->AddViewProp(bar);
  // The bar's own title is centred on the bar and would run out of the
  // strip: this one is centred on the strip.
  AddStripText(strip, growth ? "growth g" : "|u|", inkColour, 11, 0.88);
  if (property->GetShowFolds())
  {
    AddStripText(strip, "folds\ndet J <= 0", property->GetFoldColor(), 10, 0.02);
  }
}
}
