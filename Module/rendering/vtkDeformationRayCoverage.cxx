#include "vtkDeformationRayCoverage.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDeformationRayCoverage);

namespace
{
/// x = Origin + Linear * index, from a pipeline information object.
struct GridInformation
{
  int Extent[6];
  glm::dvec3 Origin;
  glm::dmat3 Linear;

  explicit GridInformation(vtkInformation* info)
  {
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Extent);
    double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
    double direction[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
    if (info->Has(vtkDataObject::ORIGIN()))
    {
      info->Get(vtkDataObject::ORIGIN(), origin);
    }
    if (info->Has(vtkDataObject::SPACING()))
    {
      info->Get(vtkDataObject::SPACING(), spacing);
    }
    if (info->Has(vtkDataObject::DIRECTION()))
    {
      info->Get(vtkDataObject::DIRECTION(), direction);
    }
    this->Origin = glm::dvec3(origin[0], origin[1], origin[2]);
    for (int row = 0; row < 3; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        this->Linear[column][row] = direction[3 * row + column] * spacing[column];
      }
    }
  }

  glm::dvec3 Corner(int corner) const
  {
    return glm::dvec3(this->Extent[(corner & 1) ? 1 : 0], this->Extent[(corner & 2) ? 3 : 2],
      this->Extent[(corner & 4) ? 5 : 4]);
  }

  /// The index-space box of @a other's corners in this grid's index frame.
  void Enclose(const GridInformation& other, glm::dvec3& lowest, glm::dvec3& highest) const
  {
    const glm::dmat3 physicalToIndex = glm::inverse(this->Linear);
    lowest = glm::dvec3(HUGE_VAL);
    highest = glm::dvec3(-HUGE_VAL);
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 index =
        physicalToIndex * (other.Origin + other.Linear * other.Corner(corner) - this->Origin);
      lowest = glm::min(lowest, index);
      highest = glm::max(highest, index);
    }
  }

  /// Whether the box [lowest, highest] lies within this extent, up to round-off.
  bool Contains(const glm::dvec3& lowest, const glm::dvec3& highest) const
  {
    const double slack = 1e-6;
    for (int axis = 0; axis < 3; ++axis)
    {
      if (lowest[axis] < this->Extent[2 * axis] - slack ||
        highest[axis] > this->Extent[2 * axis + 1] + slack)
      {
        return false;
      }
    }
    return true;
  }

  bool Overlaps(const glm::dvec3& lowest, const glm::dvec3& highest) const
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      if (highest[axis] < this->Extent[2 * axis] || lowest[axis] > this->Extent[2 * axis + 1])
      {
        return false;
      }
    }
    return true;
  }
};

/// A field without a grid yet (or an empty one) has no box to cover.
vtkInformation* FieldGrid(vtkInformationVector* fieldVector)
{
  vtkInformation* info = fieldVector->GetInformationObject(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return nullptr;
  }
  const int* extent = info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  return extent[0] <= extent[1] && extent[2] <= extent[3] && extent[4] <= extent[5] ? info
                                                                                    : nullptr;
}

bool Invertible(const GridInformation& grid)
{
  const double determinant = glm::determinant(grid.Linear);
  return std::isfinite(determinant) && determinant != 0.0;
}

/// @a array on @a outputExtent: @a input's tuples where it has them, each
/// component's finite minimum elsewhere.
vtkSmartPointer<vtkDataArray> Pad(
  vtkDataArray* array, const int inputExtent[6], const int outputExtent[6])
{
  auto padded = vtkSmartPointer<vtkDataArray>::Take(array->NewInstance());
  padded->SetName(array->GetName());
  padded->SetNumberOfComponents(array->GetNumberOfComponents());
  const vtkIdType size[3] = { outputExtent[1] - outputExtent[0] + 1,
    outputExtent[3] - outputExtent[2] + 1, outputExtent[5] - outputExtent[4] + 1 };
  padded->SetNumberOfTuples(size[0] * size[1] * size[2]);
  for (int component = 0; component < array->GetNumberOfComponents(); ++component)
  {
    double range[2];
    array->GetFiniteRange(range, component);
    padded->FillComponent(component, std::isfinite(range[0]) ? range[0] : 0.0);
  }
  const vtkIdType row = inputExtent[1] - inputExtent[0] + 1;
  vtkIdType source = 0;
  for (int k = inputExtent[4]; k <= inputExtent[5]; ++k)
  {
    for (int j = inputExtent[2]; j <= inputExtent[3]; ++j, source += row)
    {
      const vtkIdType destination = (inputExtent[0] - outputExtent[0]) +
        size[0] * ((j - outputExtent[2]) + size[1] * (k - outputExtent[4]));
      padded->InsertTuples(destination, row, source, array);
    }
  }
  return padded;
}
}

//------------------------------------------------------------------------------
vtkDeformationRayCoverage::vtkDeformationRayCoverage()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkDeformationRayCoverage::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkDeformationRayCoverage::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* scalarInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outputInfo = outputVector->GetInformationObject(0);
  const GridInformation scalar(scalarInfo);
  int extent[6];
  std::copy(scalar.Extent, scalar.Extent + 6, extent);
  this->Padded = false;
  vtkInformation* fieldInfo = FieldGrid(inputVector[1]);
  if (fieldInfo && Invertible(scalar))
  {
    const GridInformation field(fieldInfo);
    glm::dvec3 lowest, highest;
    scalar.Enclose(field, lowest, highest);
    if (std::isfinite(lowest.x + lowest.y + lowest.z + highest.x + highest.y + highest.z) &&
      !scalar.Contains(lowest, highest))
    {
      this->Padded = true;
      for (int axis = 0; axis < 3; ++axis)
      {
        // The slack keeps round-off from adding a layer of voxels.
        extent[2 * axis] =
          std::min(extent[2 * axis], static_cast<int>(std::floor(lowest[axis] + 1e-6)));
        extent[2 * axis + 1] =
          std::max(extent[2 * axis + 1], static_cast<int>(std::ceil(highest[axis] - 1e-6)));
      }
    }
  }
  outputInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDeformationRayCoverage::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int port = 0; port < 2; ++port)
  {
    if (vtkInformation* info = inputVector[port]->GetInformationObject(0))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkDeformationRayCoverage::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* scalar = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* fieldInfo = FieldGrid(inputVector[1]);
  if (fieldInfo)
  {
    const GridInformation scalarGrid(inputVector[0]->GetInformationObject(0));
    const GridInformation fieldGrid(fieldInfo);
    if (Invertible(scalarGrid) && Invertible(fieldGrid))
    {
      glm::dvec3 lowest, highest;
      scalarGrid.Enclose(fieldGrid, lowest, highest);
      glm::dvec3 scalarLowest, scalarHighest;
      fieldGrid.Enclose(scalarGrid, scalarLowest, scalarHighest);
      if (!scalarGrid.Overlaps(lowest, highest))
      {
        vtkWarningMacro("The scalar volume and the displacement field do not overlap: the rays "
                        "cover both boxes, and no feature has any anatomy around it.");
      }
      else if (!scalarGrid.Contains(lowest, highest) &&
        !fieldGrid.Contains(scalarLowest, scalarHighest))
      {
        vtkWarningMacro("The scalar volume and the displacement field overlap only partly: the "
                        "rays cover both boxes, but features outside the scalar's box have no "
                        "anatomy around them.");
      }
    }
  }

  vtkPointData* points = scalar->GetPointData();
  if (!this->Padded || points->GetNumberOfArrays() == 0)
  {
    output->ShallowCopy(scalar);
    return 1;
  }
  int extent[6];
  outputVector->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetOrigin(scalar->GetOrigin());
  output->SetSpacing(scalar->GetSpacing());
  output->SetDirectionMatrix(scalar->GetDirectionMatrix());
  vtkPointData* paddedPoints = output->GetPointData();
  for (int i = 0; i < points->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = points->GetArray(i);
    if (!array)
    {
      continue;
    }
    const int index = paddedPoints->AddArray(Pad(array, scalar->GetExtent(), extent));
    const int attribute = points->IsArrayAnAttribute(i);
    if (attribute >= 0)
    {
      paddedPoints->SetActiveAttribute(index, attribute);
    }
  }
  return 1;
}
