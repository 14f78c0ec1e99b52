#include "vtkDeformationVolumeProperty.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>

vtkStandardNewMacro(vtkDeformationVolumeProperty);

namespace
{
// Growth below |g| = 0.1 is left out: most registrations have that much
// noise; the ramp's softness gives limb darkening room to work.
vtkSmartPointer<vtkPiecewiseFunction> DefaultGrowthOpacity()
{
  return vtkDeformationVolumeProperty::OpacityRamp(0.1, 0.3, 0.5, 1.0);
}

// Contourness of a tissue boundary a few millimetres wide, seen edge-on,
// reaches 0.02 to 0.2 per mm; the ramp keeps the faint, oblique parts out,
// and the low opacity keeps silhouettes thin, since a ray grazing a surface
// runs inside its boundary for a long way.
vtkSmartPointer<vtkPiecewiseFunction> DefaultContourOpacity()
{
  return vtkDeformationVolumeProperty::OpacityRamp(0.01, 0.05, 0.3, 1.0);
}

// Negative becomes 0, NaN stays NaN for the mapper to refuse by name
// (std::max(0.0, NaN) would make it 0 without a word).
double ClampBelowToZero(double value)
{
  return value < 0.0 ? 0.0 : value;
}
}

vtkSmartPointer<vtkPiecewiseFunction> vtkDeformationVolumeProperty::OpacityRamp(
  double start, double full, double opacity, double end)
{
  auto ramp = vtkSmartPointer<vtkPiecewiseFunction>::New();
  ramp->AddPoint(std::min(0.0, start), 0.0);
  ramp->AddPoint(start, 0.0);
  ramp->AddPoint(full, opacity);
  ramp->AddPoint(end, opacity);
  return ramp;
}

vtkDeformationVolumeProperty::vtkDeformationVolumeProperty()
  : GrowthOpacity(DefaultGrowthOpacity())
  , ContourOpacity(DefaultContourOpacity())
{
}

vtkDeformationVolumeProperty::~vtkDeformationVolumeProperty() = default;

void vtkDeformationVolumeProperty::SetSigma(double x, double y, double z)
{
  const double sigma[3] = { ClampBelowToZero(x), ClampBelowToZero(y), ClampBelowToZero(z) };
  if (std::equal(sigma, sigma + 3, this->Sigma))
  {
    return;
  }
  std::copy(sigma, sigma + 3, this->Sigma);
  this->Modified();
}

int vtkDeformationVolumeProperty::GetGrowthStorageInUse() const
{
  // ANALYTIC's texture is chosen as central differences' is; the mapper
  // draws a B-spline chain live whatever this says.
  const bool gaussian = this->DerivativeMethod == vtkDeformationMeasures::GAUSSIAN;
  switch (this->GrowthStorage)
  {
    case GROWTH_LIVE:
      return gaussian ? GROWTH_FLOAT_TEXTURE : GROWTH_LIVE;
    case GROWTH_FLOAT_TEXTURE:
    case GROWTH_HALF_TEXTURE:
      return this->GrowthStorage;
    default:
      return this->Interacting && !gaussian ? GROWTH_LIVE : GROWTH_HALF_TEXTURE;
  }
}

void vtkDeformationVolumeProperty::SetGrowthOpacity(vtkPiecewiseFunction* function)
{
  if (!function || function != this->GrowthOpacity)
  {
    this->GrowthOpacity =
      function ? vtkSmartPointer<vtkPiecewiseFunction>(function) : DefaultGrowthOpacity();
    this->Modified();
  }
}

vtkPiecewiseFunction* vtkDeformationVolumeProperty::GetGrowthOpacity()
{
  return this->GrowthOpacity;
}

vtkPiecewiseFunction* vtkDeformationVolumeProperty::GetMagnitudeOpacity()
{
  return this->MagnitudeOpacity;
}

void vtkDeformationVolumeProperty::SetMagnitudeOpacity(vtkPiecewiseFunction* function)
{
  if (function != this->MagnitudeOpacity)
  {
    this->MagnitudeOpacity = function;
    this->Modified();
  }
}

void vtkDeformationVolumeProperty::SetContourOpacity(vtkPiecewiseFunction* function)
{
  if (!function || function != this->ContourOpacity)
  {
    this->ContourOpacity =
      function ? vtkSmartPointer<vtkPiecewiseFunction>(function) : DefaultContourOpacity();
    this->Modified();
  }
}

vtkPiecewiseFunction* vtkDeformationVolumeProperty::GetContourOpacity()
{
  return this->ContourOpacity;
}

vtkMTimeType vtkDeformationVolumeProperty::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  for (vtkPiecewiseFunction* function :
    { this->GrowthOpacity.Get(), this->MagnitudeOpacity.Get(), this->ContourOpacity.Get() })
  {
    if (function)
    {
      time = std::max(time, function->GetMTime());
    }
  }
  return time;
}

void vtkDeformationVolumeProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto printTriple = [&os](const double* v) { os << v[0] << ", " << v[1] << ", " << v[2] << "\n"; };
  os << indent << "FocusMeasure: " << (this->FocusMeasure == GROWTH ? "GROWTH" : "MAGNITUDE")
     << "\n";
  const char* methods[] = { "CENTRAL_DIFFERENCES", "GAUSSIAN", "ANALYTIC" };
  os << indent << "DerivativeMethod: " << methods[this->DerivativeMethod] << "\n";
  os << indent << "BSplineFiltering: " << (this->BSplineFiltering ? "On" : "Off") << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Sigma: ";
  printTriple(this->Sigma);
  os << indent << "ReverseSemantics: " << (this->ReverseSemantics ? "On" : "Off") << "\n";
  const char* const storages[] = { "AUTOMATIC", "LIVE", "FLOAT_TEXTURE", "HALF_TEXTURE" };
  os << indent << "GrowthStorage: " << storages[this->GrowthStorage] << " (in use "
     << storages[this->GetGrowthStorageInUse()] << ")\n";
  os << indent << "Interacting: " << (this->Interacting ? "On" : "Off") << "\n";
  os << indent << "GrowthOpacity: " << this->GrowthOpacity.Get() << "\n";
  os << indent << "MagnitudeOpacity: " << this->MagnitudeOpacity.Get() << "\n";
  os << indent << "ShrinkageColor: ";
  printTriple(this->ShrinkageColor);
  os << indent << "GrowthColor: ";
  printTriple(this->GrowthColor);
  os << indent << "MagnitudeColor: ";
  printTriple(this->MagnitudeColor);
  os << indent << "LimbDarkening: " << this->LimbDarkening << "\n";
  os << indent << "ShowFolds: " << (this->ShowFolds ? "On" : "Off") << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "On" : "Off") << "\n";
  os << indent << "FoldColor: ";
  printTriple(this->FoldColor);
  os << indent << "FoldOpacity: " << this->FoldOpacity << "\n";
  os << indent
     << "FoldCriterion: " << vtkDeformationMeasures::GetFoldCriterionName(this->FoldCriterion)
     << "\n";
  os << indent << "OpacityUnitDistance: " << this->OpacityUnitDistance << "\n";
  os << indent << "StaticContext: " << (this->StaticContext ? "On" : "Off") << "\n";
  const char* const scalarGradientStorages[] = { "AUTOMATIC", "LIVE", "TEXTURE" };
  os << indent << "ScalarGradientStorage: " << scalarGradientStorages[this->ScalarGradientStorage]
     << "\n";
  os << indent << "ContourSharpness: " << this->ContourSharpness << "\n";
  os << indent << "ContourColor: ";
  printTriple(this->ContourColor);
  os << indent << "ContourOpacity: " << this->ContourOpacity.Get() << "\n";
  os << indent << "Morph: " << this->Morph << "\n";
  os << indent << "Overlay: " << (this->Overlay ? "On" : "Off") << "\n";
  os << indent << "OverlayMorph: " << this->OverlayMorph << "\n";
  os << indent << "OverlayColor: ";
  printTriple(this->OverlayColor);
  os << indent << "Smear: " << (this->Smear ? "On" : "Off") << "\n";
  os << indent << "SmearLength: " << this->SmearLength << "\n";
  os << indent << "SmearSamples: " << this->SmearSamples << "\n";
  os << indent << "SmearSeed: " << this->SmearSeed << "\n";
  os << indent << "SmearDensity: " << this->SmearDensity << "\n";
  os << indent << "SmearColor: ";
  printTriple(this->SmearColor);
  os << indent << "SmearOpacity: " << this->SmearOpacity << "\n";
  os << indent << "ScalarTransferFunction: " << (this->ScalarTransferFunction ? "On" : "Off")
     << "\n";
  const char* const colorings[] = { "STRIPE_COLOR", "STRIPE_ANGLE", "STRIPE_MAGNITUDE" };
  os << indent << "Stripes: " << (this->Stripes ? "On" : "Off") << "\n";
  os << indent << "StripeWidth: " << this->StripeWidth << "\n";
  os << indent << "StripeColoring: " << colorings[this->StripeColoring] << "\n";
  os << indent << "StripeColor: ";
  printTriple(this->StripeColor);
  os << indent << "StripeMagnitudeMaximum: " << this->StripeMagnitudeMaximum << "\n";
  os << indent << "Lighting: " << (this->Lighting ? "On" : "Off") << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "Diffuse: " << this->Diffuse << "\n";
  os << indent << "Specular: " << this->Specular << "\n";
  os << indent << "SpecularPower: " << this->SpecularPower << "\n";
  os << indent << "FocusInterest: " << this->FocusInterest[0] << ", " << this->FocusInterest[1]
     << "\n";
  os << indent << "StaticContextInterest: " << this->StaticContextInterest[0] << ", "
     << this->StaticContextInterest[1] << "\n";
  os << indent << "DynamicContextInterest: " << this->DynamicContextInterest[0] << ", "
     << this->DynamicContextInterest[1] << "\n";
  os << indent << "DynamicContextWeight: " << this->DynamicContextWeight << "\n";
  os << indent << "FocusWeight: " << this->FocusWeight << "\n";
  os << indent << "StaticContextWeight: " << this->StaticContextWeight << "\n";
}
