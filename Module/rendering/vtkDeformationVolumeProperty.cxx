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
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.1, 0.0);
  opacity->AddPoint(0.3, 0.5);
  opacity->AddPoint(1.0, 0.5);
  return opacity;
}
}

vtkDeformationVolumeProperty::vtkDeformationVolumeProperty()
  : GrowthOpacity(DefaultGrowthOpacity())
{
  this->SigmaTime.Modified();
}

vtkDeformationVolumeProperty::~vtkDeformationVolumeProperty() = default;

void vtkDeformationVolumeProperty::SetSigma(double x, double y, double z)
{
  const double sigma[3] = { std::max(0.0, x), std::max(0.0, y), std::max(0.0, z) };
  if (std::equal(sigma, sigma + 3, this->Sigma))
  {
    return;
  }
  std::copy(sigma, sigma + 3, this->Sigma);
  this->SigmaTime.Modified();
  this->Modified();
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

vtkMTimeType vtkDeformationVolumeProperty::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  for (vtkPiecewiseFunction* function : { this->GrowthOpacity.Get(), this->MagnitudeOpacity.Get() })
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
  os << indent << "DerivativeMethod: "
     << (this->DerivativeMethod == vtkDeformationMeasures::GAUSSIAN ? "GAUSSIAN"
                                                                    : "CENTRAL_DIFFERENCES")
     << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Sigma: ";
  printTriple(this->Sigma);
  os << indent << "ReverseSemantics: " << (this->ReverseSemantics ? "On" : "Off") << "\n";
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
  os << indent << "FoldColor: ";
  printTriple(this->FoldColor);
  os << indent << "FoldOpacity: " << this->FoldOpacity << "\n";
  os << indent << "OpacityUnitDistance: " << this->OpacityUnitDistance << "\n";
}
