#include "vtkSyntheticAnatomySource.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSyntheticAnatomySource);

namespace
{
/**
 * The knee, in millimetres: x anterior, y superior (the leg's axis), z
 * across the joint. Structures are approximate signed distances (negative
 * inside), which only need to be right near their surfaces: they set layer
 * thicknesses and anti-aliasing.
 */
namespace knee
{
constexpr double AxisX = 72.0;
constexpr double AxisZ = 79.0;
constexpr double JointLine = 76.0;
constexpr double FatThickness = 6.0;
constexpr double CortexThickness = 2.0;
constexpr double CartilageThickness = 2.0;
constexpr double EdgeWidth = 1.0; // anti-aliasing, about a millimetre

// T1-weighted contrast: fat and fatty marrow bright, muscle and cartilage
// intermediate, joint fluid and cortical bone dark.
constexpr double Air = 0.0;
constexpr double Fat = 1000.0;
constexpr double Muscle = 320.0;
constexpr double Cartilage = 450.0;
constexpr double Fluid = 180.0;
constexpr double Cortex = 80.0;
constexpr double Marrow = 850.0;

double Ellipsoid(double x, double y, double z, const double centre[3], const double radii[3])
{
  const double dx = (x - centre[0]) / radii[0];
  const double dy = (y - centre[1]) / radii[1];
  const double dz = (z - centre[2]) / radii[2];
  return (std::sqrt(dx * dx + dy * dy + dz * dz) - 1.0) *
    std::min({ radii[0], radii[1], radii[2] });
}

/// An elliptic cylinder along y, between @a bottom and @a top.
double Cylinder(double x, double y, double z, double centreX, double centreZ, double radiusX,
  double radiusZ, double bottom, double top)
{
  const double dx = (x - centreX) / radiusX;
  const double dz = (z - centreZ) / radiusZ;
  const double radial = (std::sqrt(dx * dx + dz * dz) - 1.0) * std::min(radiusX, radiusZ);
  return std::max({ radial, bottom - y, y - top });
}

double Skin(double x, double y, double z)
{
  return Cylinder(x, y, z, AxisX + 4.0, AxisZ, 58.0, 66.0, -1e9, 1e9);
}

/// Shaft above the joint and two condyles whose lowest points sit 2.5 mm above the joint line.
double Femur(double x, double y, double z)
{
  const double radii[3] = { 22.0, 17.0, 16.0 };
  const double lateral[3] = { AxisX - 2.0, JointLine + 19.5, AxisZ + 19.0 };
  const double medial[3] = { AxisX - 2.0, JointLine + 19.5, AxisZ - 19.0 };
  const double shaft = Cylinder(x, y, z, AxisX, AxisZ, 14.0, 14.0, JointLine + 19.5, 1e9);
  return std::min({ shaft, Ellipsoid(x, y, z, lateral, radii), Ellipsoid(x, y, z, medial, radii) });
}

/// A plateau whose top sits 2.5 mm below the joint line, on a shaft.
double Tibia(double x, double y, double z)
{
  const double plateau =
    Cylinder(x, y, z, AxisX - 2.0, AxisZ, 26.0, 38.0, JointLine - 22.5, JointLine - 2.5);
  const double shaft = Cylinder(x, y, z, AxisX - 2.0, AxisZ, 15.0, 15.0, -1e9, JointLine - 15.0);
  return std::min(plateau, shaft);
}

double Patella(double x, double y, double z)
{
  const double centre[3] = { AxisX + 30.0, JointLine + 22.0, AxisZ };
  const double radii[3] = { 7.0, 18.0, 20.0 };
  return Ellipsoid(x, y, z, centre, radii);
}

/// How much of a point lies inside the surface at signed distance @a distance.
double Coverage(double distance)
{
  return std::clamp(0.5 - distance / EdgeWidth, 0.0, 1.0);
}

double Mix(double below, double above, double weight)
{
  return below + weight * (above - below);
}

/// The tissue value at a physical point, painted from the outside in.
double Tissue(double x, double y, double z)
{
  const double skin = Skin(x, y, z);
  double value = Mix(Air, Fat, Coverage(skin));
  // Muscle is not uniform: a faint, smooth variation keeps the context from
  // looking like a phantom.
  const double texture = 1.0 + 0.04 * std::sin(0.9 * x) * std::sin(0.35 * y) * std::sin(0.6 * z);
  value = Mix(value, Muscle * texture, Coverage(skin + FatThickness));

  const double femur = Femur(x, y, z);
  const double tibia = Tibia(x, y, z);
  const double patella = Patella(x, y, z);
  const double joint = std::abs(y - JointLine);
  const double nearJoint = std::clamp((24.0 - joint) / 4.0, 0.0, 1.0);
  const double fluid =
    std::max(joint - 2.0, Cylinder(x, y, z, AxisX - 2.0, AxisZ, 28.0, 40.0, -1e9, 1e9));
  value = Mix(value, Fluid, Coverage(fluid));

  const double behindPatella = std::clamp((AxisX + 30.0 - x) / 2.0, 0.0, 1.0);
  const double cartilage =
    std::max(nearJoint * Coverage(std::min(femur, tibia) - CartilageThickness),
      behindPatella * Coverage(patella - CartilageThickness));
  value = Mix(value, Cartilage, cartilage);

  const double bone = std::min({ femur, tibia, patella });
  value = Mix(value, Cortex, Coverage(bone));
  return Mix(value, Marrow, Coverage(bone + CortexThickness));
}
}

struct PresetGrid
{
  const char* Name;
  int Dimensions[3];
  double Spacing[3];
};

const PresetGrid Presets[] = { { "knee", { 512, 512, 80 }, { 0.3, 0.3, 2.0 } } };
}

//------------------------------------------------------------------------------
vtkSyntheticAnatomySource::vtkSyntheticAnatomySource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkSyntheticAnatomySource::SetDimensionsOverBox(int nx, int ny, int nz)
{
  const int dimensions[3] = { nx, ny, nz };
  double spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double box = this->Spacing[axis] * (this->Dimensions[axis] - 1);
    spacing[axis] = dimensions[axis] > 1 ? box / (dimensions[axis] - 1) : this->Spacing[axis];
  }
  this->SetDimensions(nx, ny, nz);
  this->SetSpacing(spacing);
}

//------------------------------------------------------------------------------
bool vtkSyntheticAnatomySource::ApplyPreset(const std::string& name)
{
  for (const PresetGrid& preset : Presets)
  {
    if (name == preset.Name)
    {
      this->SetDimensions(preset.Dimensions[0], preset.Dimensions[1], preset.Dimensions[2]);
      this->SetSpacing(preset.Spacing[0], preset.Spacing[1], preset.Spacing[2]);
      this->SetOrigin(0.0, 0.0, 0.0);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkSyntheticAnatomySource::GetPresetNames()
{
  std::vector<std::string> names;
  for (const PresetGrid& preset : Presets)
  {
    names.emplace_back(preset.Name);
  }
  return names;
}

//------------------------------------------------------------------------------
int vtkSyntheticAnatomySource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (std::any_of(this->Dimensions, this->Dimensions + 3, [](int n) { return n < 1; }) ||
    std::any_of(this->Spacing, this->Spacing + 3, [](double h) { return !(h > 0.0); }))
  {
    vtkErrorMacro("Dimensions must be at least 1 and spacing positive, not "
      << this->Dimensions[0] << " x " << this->Dimensions[1] << " x " << this->Dimensions[2]
      << " at " << this->Spacing[0] << " x " << this->Spacing[1] << " x " << this->Spacing[2]);
    return 0;
  }
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSyntheticAnatomySource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->SetDimensions(this->Dimensions);
  output->SetSpacing(this->Spacing);
  output->SetOrigin(this->Origin);
  vtkNew<vtkFloatArray> anatomy;
  anatomy->SetName(AnatomyArrayName());
  anatomy->SetNumberOfTuples(output->GetNumberOfPoints());
  float* values = anatomy->GetPointer(0);
  const int nx = this->Dimensions[0];
  const int ny = this->Dimensions[1];
  const double* spacing = this->Spacing;
  const double* origin = this->Origin;
  vtkSMPTools::For(0, this->Dimensions[2],
    [&](vtkIdType beginSlice, vtkIdType endSlice)
    {
      for (vtkIdType k = beginSlice; k < endSlice; ++k)
      {
        const double z = origin[2] + spacing[2] * k;
        for (int j = 0; j < ny; ++j)
        {
          const double y = origin[1] + spacing[1] * j;
          float* row = values + (k * ny + j) * static_cast<vtkIdType>(nx);
          for (int i = 0; i < nx; ++i)
          {
            row[i] = static_cast<float>(knee::Tissue(origin[0] + spacing[0] * i, y, z));
          }
        }
      }
    });
  output->GetPointData()->SetScalars(anatomy);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSyntheticAnatomySource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
}
