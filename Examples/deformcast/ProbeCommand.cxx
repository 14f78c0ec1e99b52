// deformcast probe: u, J, det J, growth and the fold flag at a physical
// point, the values a researcher quotes, from the CPU reference filter.
#include "CommandLine.h"

#include <vtkDataArray.h>
#include <vtkDeformationMeasures.h>
#include <vtkDeformationMessageCapture.h>
#include <vtkExtractVOI.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace deformcast
{
namespace
{
std::vector<OptionSpec> MakeProbeOptions()
{
  std::vector<OptionSpec> specs = {
    { "--field", "FILE", "the displacement field: .vti, .mhd, .mha, .nii, .nii.gz (required)" },
    VectorFrameSpec(),
    { "--point", "X,Y,Z", "the physical point (the field's frame, LPS; required)" },
  };
  for (const OptionSpec& spec : DerivativeOptions::Specs())
  {
    specs.push_back(spec);
  }
  specs.push_back({ "--help", "", "show this help" });
  return specs;
}

const std::vector<OptionSpec> ProbeOptions = MakeProbeOptions();

/// How far the derivative stencil of one voxel reaches, in voxels per axis.
std::array<int, 3> StencilReach(vtkDeformationMeasures* measures)
{
  std::array<int, 3> reach{};
  for (int axis = 0; axis < 3; ++axis)
  {
    reach[axis] = measures->GetDerivativeMethod() == vtkDeformationMeasures::GAUSSIAN
      ? static_cast<int>(std::ceil(measures->GetKernelRadiusFactor() * measures->GetSigma()[axis]))
      : static_cast<int>(std::ceil(measures->GetScale()));
    reach[axis] = std::max(reach[axis], 1);
  }
  return reach;
}

std::string Join(const double* values, int count)
{
  std::ostringstream text;
  text << std::setprecision(9);
  for (int i = 0; i < count; ++i)
  {
    text << (i ? " " : "") << values[i];
  }
  return text.str();
}
}

int RunProbe(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("probe", ProbeOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast probe --field FILE --point X,Y,Z [options]\n\n"
              << "Prints u, J (row by row), det J, growth g and the fold flag at the grid point\n"
              << "nearest to X,Y,Z, as vtkDeformationMeasures computes them over the whole\n"
              << "field, and u interpolated trilinearly at the point itself; then the det J of\n"
              << "Liu et al.'s ten digital stencils there (index units: 1, and 2 for J1* and J2*,\n"
              << "for the identity) and the digital fold flag (any of them <= 0).\n\n"
              << DescribeOptions(ProbeOptions);
    return 0;
  }
  if (!options.Has("--field"))
  {
    throw UsageError("probe: missing --field FILE");
  }
  if (!options.Has("--point"))
  {
    throw UsageError("probe: missing --point X,Y,Z");
  }
  double point[3];
  options.GetTriple("--point", point);
  const std::string path = options.Get("--field");
  vtkNew<vtkDeformationMeasures> measures;
  DerivativeOptions::Parse(options, "probe").ApplyTo(measures.Get());
  measures->ComputeJacobianOn();
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);

  vtkSmartPointer<vtkImageData> field = ReadInput(options, path, "probe");
  vtkDataArray* displacement = FindDisplacement(field, path, "probe");
  field->GetPointData()->SetVectors(displacement);
  double continuous[3];
  field->TransformPhysicalPointToContinuousIndex(point, continuous);
  const int* extent = field->GetExtent();
  int nearest[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    nearest[axis] = static_cast<int>(std::lround(continuous[axis]));
    if (!(continuous[axis] >= extent[2 * axis] - 0.5 &&
          continuous[axis] <= extent[2 * axis + 1] + 0.5))
    {
      std::ostringstream text;
      text << "probe: '" << path << "': the point (" << Join(point, 3)
           << ") lies outside the field's grid";
      throw UsageError(text.str());
    }
  }

  // A voxel's measures depend on its stencil only: a block that holds the
  // stencil of the voxels around the point (or the grid's real faces) gives
  // the whole field's values there, at a fraction of the cost.
  const std::array<int, 3> reach = StencilReach(measures);
  int block[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    block[2 * axis] = std::max(extent[2 * axis], nearest[axis] - reach[axis] - 2);
    block[2 * axis + 1] = std::min(extent[2 * axis + 1], nearest[axis] + reach[axis] + 2);
  }
  vtkNew<vtkExtractVOI> crop;
  crop->SetInputData(field);
  crop->SetVOI(block);
  measures->SetInputConnection(crop->GetOutputPort());
  {
    vtkDeformationMessageCapture capture;
    measures->Update();
    if (capture.HasError())
    {
      throw UsageError("probe: '" + path + "': " + capture.GetFirstMessage());
    }
  }
  vtkImageData* result = measures->GetOutput();
  vtkPointData* values = result->GetPointData();
  const vtkIdType id = result->ComputePointId(nearest);
  double voxel[3];
  result->TransformIndexToPhysicalPoint(nearest[0], nearest[1], nearest[2], voxel);
  double u[3], jacobian[9];
  // From the field itself: where its displacement array is also its
  // scalars, the cropped copy carries it as scalars only, not as vectors.
  displacement->GetTuple(field->ComputePointId(nearest), u);
  values->GetArray(vtkDeformationMeasures::JacobianArrayName())->GetTuple(id, jacobian);
  const double distance = std::hypot(point[0] - voxel[0], point[1] - voxel[1], point[2] - voxel[2]);

  // u at the point itself: trilinear, within the cell that holds it.
  double interpolated[3];
  vtkDeformationMeasures::InterpolateDisplacement(field, displacement, continuous, interpolated);

  double stencils[10];
  vtkDeformationMeasures::ComputeDigitalDeterminants(field, displacement, nearest[0] - extent[0],
    nearest[1] - extent[2], nearest[2] - extent[4], stencils);
  std::ostringstream digital;
  digital << std::setprecision(9);
  bool digitallyFolded = false;
  for (int stencil = 0; stencil < 10; ++stencil)
  {
    digital << (stencil ? ", " : "") << vtkDeformationMeasures::GetDigitalStencilName(stencil)
            << " " << stencils[stencil];
    digitallyFolded = digitallyFolded || !(stencils[stencil] > 0.0);
  }

  std::cout << std::setprecision(9) << "point: " << Join(point, 3) << "\n"
            << "voxel: " << nearest[0] << " " << nearest[1] << " " << nearest[2] << " (at "
            << Join(voxel, 3) << ", " << distance << " away)\n"
            << "u_at_point: " << Join(interpolated, 3) << "\n"
            << "u: " << Join(u, 3) << "\n"
            << "J: " << Join(jacobian, 3) << "; " << Join(jacobian + 3, 3) << "; "
            << Join(jacobian + 6, 3) << "\n"
            << "det_J: "
            << values->GetArray(vtkDeformationMeasures::DeterminantArrayName())->GetTuple1(id)
            << "\n"
            << "growth: "
            << values->GetArray(vtkDeformationMeasures::GrowthArrayName())->GetTuple1(id) << "\n"
            << "fold: "
            << values->GetArray(vtkDeformationMeasures::FoldMaskArrayName())->GetTuple1(id) << "\n"
            << "digital_det_J: " << digital.str() << "\n"
            << "digital_fold: " << (digitallyFolded ? 1 : 0) << "\n";
  return 0;
}
}
