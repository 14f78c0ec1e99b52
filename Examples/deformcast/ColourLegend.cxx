#include "ColourLegend.h"

#include "vtkDeformationVolumeProperty.h"

#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkProperty2D.h>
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
  vtkNew<vtkLookupTable> table;
  table->SetNumberOfTableValues(Entries);
  double rgba[4];
  if (growth)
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
  }
  else
  {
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
      Blend(
        background, property->GetMagnitudeColor(), Visibility(opacity, magnitude, largest), rgba);
      table->SetTableValue(i, rgba);
    }
  }

  // Dark text on a light background, light on a dark one.
  const double brightness = (background[0] + background[1] + background[2]) / 3.0;
  const double ink = brightness > 0.5 ? 0.0 : 1.0;
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(table);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat(growth ? "%-#4.1f" : "%-#6.3g");
  bar->SetMaximumNumberOfColors(Entries);
  // At the right edge, its labels on its left so that they stay in the image.
  bar->SetTextPositionToPrecedeScalarBar();
  bar->SetPosition(0.75, 0.12);
  bar->SetWidth(0.23);
  bar->SetHeight(0.72);
  bar->SetBarRatio(0.3);
  bar->DrawFrameOn();
  bar->GetFrameProperty()->SetColor(ink, ink, ink);
  vtkTextProperty* labels = bar->GetLabelTextProperty();
  labels->SetColor(ink, ink, ink);
  labels->ShadowOff();
  labels->BoldOff();
  labels->ItalicOff();
  bar->UnconstrainedFontSizeOn();
  labels->SetFontSize(10);
  renderer->AddViewProp(bar);

  // The bar's own title is centred on the bar and runs out of the image at
  // its right edge: this one ends there.
  vtkNew<vtkTextActor> title;
  title->SetInput(growth ? "growth g" : "|u|");
  title->GetTextProperty()->SetColor(ink, ink, ink);
  title->GetTextProperty()->SetFontSize(12);
  title->GetTextProperty()->SetJustificationToRight();
  title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  title->SetPosition(0.98, 0.86);
  renderer->AddViewProp(title);

  if (property->GetShowFolds())
  {
    vtkNew<vtkTextActor> folds;
    folds->SetInput("folds (det J <= 0)");
    folds->GetTextProperty()->SetColor(property->GetFoldColor());
    folds->GetTextProperty()->SetFontSize(11);
    folds->GetTextProperty()->SetJustificationToRight();
    folds->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    folds->SetPosition(0.98, 0.03);
    renderer->AddViewProp(folds);
  }
}
}
