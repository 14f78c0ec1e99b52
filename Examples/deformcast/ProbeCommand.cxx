// deformcast probe: u, J, det J, growth and the fold flag at a physical
// point, the values a researcher quotes, from the CPU reference filter.
#include "CommandLine.h"

#include "TransformInputs.h"

#include <DeformationMath.h>
#include <vtkAbstractTransform.h>
#include <vtkDataArray.h>
#include <vtkDeformationMeasures.h>
#include <vtkDeformationMessageCapture.h>
#include <vtkDeformationTransformSampler.h>
#include <vtkExtractVOI.h>
#include <vtkImageData.h>
#include <vtkMath.h>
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
    { "--field", "FILE",
      "the displacement field: .vti, .mhd, .mha, .nii, .nii.gz (required, unless --transform)" },
    VectorFrameSpec(),
    { "--point", "X,Y,Z", "the physical point (the field's frame, LPS; required)" },
  };
  for (const auto& group : { TransformSpecs(), DerivativeOptions::Specs(true) })
  {
    specs.insert(specs.end(), group.begin(), group.end());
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
/// Where the point lies on @a grid: its continuous index and nearest voxel;
/// UsageError naming @a blame where it lies outside.
void Locate(vtkImageData* grid, const double point[3], const std::string& blame,
  const std::string& gridName, double continuous[3], int nearest[3])
{
  grid->TransformPhysicalPointToContinuousIndex(point, continuous);
  const int* extent = grid->GetExtent();
  for (int axis = 0; axis < 3; ++axis)
  {
    nearest[axis] = static_cast<int>(std::lround(continuous[axis]));
    if (!(continuous[axis] >= extent[2 * axis] - 0.5 &&
          continuous[axis] <= extent[2 * axis + 1] + 0.5))
    {
      std::ostringstream text;
      text << "probe: " << blame << ": the point (" << Join(point, 3) << ") lies outside the "
           << gridName;
      throw UsageError(text.str());
    }
  }
}

/**
 * A voxel's measures depend on its stencil only: the block of @a field (or
 * of the transform's reference grid, sampled) that holds the stencil of the
 * voxels around @a nearest (or the grid's real faces) gives the whole
 * field's values there, at a fraction of the cost.
 */
vtkSmartPointer<vtkImageData> Block(vtkImageData* field, const TransformInput& transform,
  vtkDeformationMeasures* measures, const int nearest[3])
{
  const std::array<int, 3> reach = StencilReach(measures);
  const int* extent = field->GetExtent();
  int block[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    block[2 * axis] = std::max(extent[2 * axis], nearest[axis] - reach[axis] - 2);
    block[2 * axis + 1] = std::min(extent[2 * axis + 1], nearest[axis] + reach[axis] + 2);
  }
  vtkNew<vtkExtractVOI> crop;
  crop->SetInputData(field);
  crop->SetVOI(block);
  crop->Update();
  auto cropped = vtkSmartPointer<vtkImageData>::New();
  if (!transform)
  {
    cropped->ShallowCopy(crop->GetOutput());
    return cropped;
  }
  vtkNew<vtkDeformationTransformSampler> sampler;
  sampler->SetInputConnection(crop->GetOutputPort());
  sampler->SetTransform(transform.Transform());
  sampler->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sampler->Update();
  cropped->ShallowCopy(sampler->GetOutput());
  return cropped;
}

/// "J_at_point" and "det_J_at_point": a transform's own Jacobian at the point itself.
std::string JacobianAtPoint(vtkAbstractTransform* transform, const double point[3])
{
  double moved[3], jacobian[3][3];
  transform->Update();
  transform->InternalTransformDerivative(point, moved, jacobian);
  std::ostringstream text;
  text << std::setprecision(9) << "J_at_point: " << Join(jacobian[0], 3) << "; "
       << Join(jacobian[1], 3) << "; " << Join(jacobian[2], 3) << "\n"
       << "det_J_at_point: " << vtkMath::Determinant3x3(jacobian) << "\n";
  return text.str();
}

/// u at the point itself: the transform's, else trilinear within the cell that holds it.
void DisplacementAtPoint(vtkImageData* field, const TransformInput& transform,
  const double point[3], const double continuous[3], double u[3])
{
  if (transform)
  {
    transform.Transform()->TransformPoint(point, u);
    vtkMath::Subtract(u, point, u);
    return;
  }
  vtkDeformationMeasures::InterpolateDisplacement(
    field, field->GetPointData()->GetVectors(), continuous, u);
}

/// The lines from "point" to "fold": the measures of the voxel nearest the
/// point, @a alsoAtPoint after u at the point itself.
std::string Readout(vtkImageData* result, vtkImageData* field, const double point[3],
  const int nearest[3], const double atPoint[3], const std::string& alsoAtPoint)
{
  vtkPointData* values = result->GetPointData();
  const vtkIdType id = result->ComputePointId(const_cast<int*>(nearest));
  double voxel[3], u[3], jacobian[9];
  result->TransformIndexToPhysicalPoint(nearest[0], nearest[1], nearest[2], voxel);
  // From the field itself: where its displacement array is also its
  // scalars, the cropped copy carries it as scalars only, not as vectors.
  field->GetPointData()->GetVectors()->GetTuple(
    field->ComputePointId(const_cast<int*>(nearest)), u);
  values->GetArray(vtkDeformationMeasures::JacobianArrayName())->GetTuple(id, jacobian);
  const auto value = [&](const char* name) { return values->GetArray(name)->GetTuple1(id); };
  std::ostringstream text;
  text << std::setprecision(9) << "point: " << Join(point, 3) << "\n"
       << "voxel: " << nearest[0] << " " << nearest[1] << " " << nearest[2] << " (at "
       << Join(voxel, 3) << ", "
       << std::hypot(point[0] - voxel[0], point[1] - voxel[1], point[2] - voxel[2]) << " away)\n"
       << "u_at_point: " << Join(atPoint, 3) << "\n"
       << alsoAtPoint << "u: " << Join(u, 3) << "\n"
       << "J: " << Join(jacobian, 3) << "; " << Join(jacobian + 3, 3) << "; "
       << Join(jacobian + 6, 3) << "\n"
       << "det_J: " << value(vtkDeformationMeasures::DeterminantArrayName()) << "\n"
       << "growth: " << value(vtkDeformationMeasures::GrowthArrayName()) << "\n"
       << "fold: " << value(vtkDeformationMeasures::FoldMaskArrayName()) << "\n";
  return text.str();
}

/// The ten stencils at @a index of @a field and the digital fold flag.
std::string DigitalLines(vtkImageData* field, vtkDataArray* displacement, const int index[3])
{
  const int* extent = field->GetExtent();
  double stencils[10];
  vtkDeformationMeasures::ComputeDigitalDeterminants(field, displacement, index[0] - extent[0],
    index[1] - extent[2], index[2] - extent[4], stencils);
  std::ostringstream digital;
  digital << std::setprecision(9) << "digital_det_J: ";
  bool folded = false;
  for (int stencil = 0; stencil < 10; ++stencil)
  {
    digital << (stencil ? ", " : "") << vtkDeformationMeasures::GetDigitalStencilName(stencil)
            << " " << stencils[stencil];
    folded = folded || !(stencils[stencil] > 0.0);
  }
  digital << "\ndigital_fold: " << (folded ? 1 : 0) << "\n";
  return digital.str();
}
}

int RunProbe(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("probe", ProbeOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast probe (--field FILE | --transform FILE...) --point X,Y,Z "
                 "[options]\n\n"
              << "Prints u, J (row by row), det J, growth g and the fold flag at the grid point\n"
              << "nearest to X,Y,Z, as vtkDeformationMeasures computes them over the whole\n"
              << "field, and u interpolated trilinearly at the point itself; then the det J of\n"
              << "Liu et al.'s ten digital stencils there (index units: 1, and 2 for J1* and J2*,\n"
              << "for the identity) and the digital fold flag (any of them <= 0). With\n"
              << "--transform, the grid is the reference grid, u and J are the transform's own\n"
              << "(at the point itself too: J_at_point, det_J_at_point), and the stencils read\n"
              << "u sampled on the grid.\n\n"
              << DescribeOptions(ProbeOptions);
    return 0;
  }
  if (!options.Has("--field") && !options.Has("--transform"))
  {
    throw UsageError("probe: missing --field FILE (or --transform FILE)");
  }
  if (!options.Has("--point"))
  {
    throw UsageError("probe: missing --point X,Y,Z");
  }
  double point[3];
  options.GetTriple("--point", point);
  const TransformInput transform = ReadTransformInput(options, "probe");
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetTransform(transform.Transform());
  DerivativeOptions::Parse(options, "probe", static_cast<bool>(transform)).ApplyTo(measures.Get());
  measures->ComputeJacobianOn();
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);

  const std::string blame = transform ? transform.Files : "'" + options.Get("--field") + "'";
  vtkSmartPointer<vtkImageData> field =
    transform ? transform.Grid : ReadInput(options, options.Get("--field"), "probe");
  if (!transform)
  {
    field->GetPointData()->SetVectors(FindDisplacement(field, options.Get("--field"), "probe"));
  }
  double continuous[3];
  int nearest[3];
  Locate(field, point, blame, transform ? "reference grid" : "field's grid", continuous, nearest);
  // With a transform, the block sampled around the voxel stands for the field.
  vtkSmartPointer<vtkImageData> block = Block(field, transform, measures, nearest);
  field = transform ? block : field;
  measures->SetInputData(block);
  {
    vtkDeformationMessageCapture capture;
    measures->Update();
    if (capture.HasError())
    {
      throw UsageError("probe: " + blame + ": " + capture.GetFirstMessage());
    }
  }
  double atPoint[3];
  DisplacementAtPoint(field, transform, point, continuous, atPoint);
  std::cout << Readout(measures->GetOutput(), field, point, nearest, atPoint,
                 transform ? JacobianAtPoint(transform.Transform(), point) : std::string())
            << DigitalLines(field, field->GetPointData()->GetVectors(), nearest);
  transform.NoteGrid("probe");
  return 0;
}
}
