#include "vtkDeformationContourness.h"

#include "DeformationGrid.h"
#include "DeformationMath.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDeformationContourness);

namespace
{
using glm::dmat3;
using glm::dvec3;

/// What every sample needs besides the scalars.
struct ContournessSettings
{
  int Extent[6];
  deformcast::AffineMap IndexToPhysical;
  dmat3 PhysicalToIndex;
  double Minimum;
  double InverseRange; // 0 for a constant volume
  bool Parallel;
  dvec3 CameraPosition;
  dvec3 TowardsParallelCamera;
  double Sharpness;
};

struct ContournessWorker
{
  template <typename ScalarArray>
  void operator()(
    ScalarArray* scalars, const ContournessSettings& settings, float* contourness) const
  {
    const auto values = vtk::DataArrayValueRange<1>(scalars);
    const int* extent = settings.Extent;
    const int dimensions[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
      extent[5] - extent[4] + 1 };
    const long long strides[3] = { 1, dimensions[0],
      static_cast<long long>(dimensions[0]) * dimensions[1] };
    auto normalised = [&](long long id)
    { return (static_cast<double>(values[id]) - settings.Minimum) * settings.InverseRange; };

    vtkSMPTools::For(0, static_cast<vtkIdType>(values.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType id = begin; id < end; ++id)
        {
          const std::array<int, 3> index = deformcast::PointIndex(id, dimensions);
          const dvec3 gradient = deformcast::scalarGradient(
            normalised, id, index.data(), dimensions, strides, settings.PhysicalToIndex);
          const dvec3 position = settings.IndexToPhysical(
            dvec3(index[0] + extent[0], index[1] + extent[2], index[2] + extent[4]));
          const dvec3 towardsCamera = settings.Parallel
            ? settings.TowardsParallelCamera
            : deformcast::directionTowardsCamera(position, settings.CameraPosition);
          contourness[id] = static_cast<float>(
            deformcast::contourness(normalised(id), gradient, towardsCamera, settings.Sharpness));
        }
      });
  }
};

bool AllFinite(const double* values, int count)
{
  return std::all_of(values, values + count, [](double value) { return std::isfinite(value); });
}
}

//------------------------------------------------------------------------------
vtkDeformationContourness::vtkDeformationContourness()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
std::string vtkDeformationContourness::CheckInput(
  vtkImageData* input, vtkDataArray* scalars, int association) const
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the input image is empty";
  }
  if (!scalars || association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "the input has no point scalars";
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return std::string("the scalar array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components; contourness needs one";
  }
  const std::string gridProblem = deformcast::DescribeGridProblem(input);
  if (!gridProblem.empty())
  {
    return gridProblem;
  }
  if (this->ParallelProjection &&
    !(glm::length(dvec3(this->ViewDirection[0], this->ViewDirection[1], this->ViewDirection[2])) >
      0.0))
  {
    return "parallel projection needs a nonzero view direction";
  }
  if (!AllFinite(this->CameraPosition, 3) || !AllFinite(this->ViewDirection, 3))
  {
    return "the camera position and view direction must be finite";
  }
  return "";
}

//------------------------------------------------------------------------------
int vtkDeformationContourness::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  vtkInformation* selection = this->GetInputArrayInformation(0);
  if (!scalars && input && selection->Has(vtkDataObject::FIELD_NAME()) &&
    selection->Get(vtkDataObject::FIELD_NAME())[0] == '\0')
  {
    // An empty name is no choice (ParaView passes one until it knows the
    // arrays): the active scalars.
    scalars = input->GetPointData()->GetScalars();
  }
  const std::string problem = this->CheckInput(input, scalars, association);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  output->ShallowCopy(input);

  ContournessSettings settings;
  input->GetExtent(settings.Extent);
  settings.IndexToPhysical =
    deformcast::AffineMapFromRowMajor(input->GetIndexToPhysicalMatrix()->GetData());
  settings.PhysicalToIndex =
    deformcast::AffineMapFromRowMajor(input->GetPhysicalToIndexMatrix()->GetData()).Linear;
  double range[2];
  scalars->GetRange(range, 0);
  settings.Minimum = range[0];
  settings.InverseRange = range[1] > range[0] ? 1.0 / (range[1] - range[0]) : 0.0;
  settings.Parallel = this->ParallelProjection;
  settings.CameraPosition =
    dvec3(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
  settings.TowardsParallelCamera =
    -glm::normalize(dvec3(this->ViewDirection[0], this->ViewDirection[1], this->ViewDirection[2]));
  settings.Sharpness = this->Sharpness;

  auto contourness = vtkSmartPointer<vtkFloatArray>::New();
  contourness->SetName(ContournessArrayName());
  contourness->SetNumberOfTuples(scalars->GetNumberOfTuples());
  ContournessWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, settings, contourness->GetPointer(0)))
  {
    worker(scalars, settings, contourness->GetPointer(0));
  }
  output->GetPointData()->AddArray(contourness);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDeformationContourness::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
     << " " << this->CameraPosition[2] << "\n";
  os << indent << "ViewDirection: " << this->ViewDirection[0] << " " << this->ViewDirection[1]
     << " " << this->ViewDirection[2] << "\n";
  os << indent << "ParallelProjection: " << (this->ParallelProjection ? "On" : "Off") << "\n";
  os << indent << "Sharpness: " << this->Sharpness << "\n";
}
