// The filter as a vtkAlgorithm: parameter and input checks, the choice of
// derivative method, the output arrays into the pipeline. The numerics are
// private to the module: a derivative stage (DeformationCentralDifferences,
// DeformationUnitScaleDifferences, DeformationGaussianDerivatives) hands the
// gradients of each grid row to a MeasureWriter (DeformationMeasureWriter),
// which writes the measures into the arrays of DeformationMeasureOutputs.
#include "vtkDeformationMeasures.h"

#include "DeformationCentralDifferences.h"
#include "DeformationDigitalJacobians.h"
#include "DeformationFieldValues.h"
#include "DeformationGaussianDerivatives.h"
#include "DeformationGaussianKernels.h"
#include "DeformationGrid.h"
#include "DeformationMeasureOutputs.h"
#include "DeformationMeasureWriter.h"
#include "DeformationProgress.h"
#include "DeformationTransformDerivatives.h"
#include "DeformationTransformSampling.h"
#include "DeformationUnitScaleDifferences.h"

#include "vtkAbstractTransform.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkDeformationMeasures);

namespace
{
/// Where the input stops short of the whole extent, its outermost
/// GetStencilReach layers had part of their stencils cut off: they go.
void CropUnreachedLayers(
  const vtkDeformationMeasures* filter, vtkInformation* inputInfo, vtkImageData* output)
{
  int reach[3];
  filter->GetStencilReach(reach);
  int whole[6];
  inputInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int extent[6];
  output->GetExtent(extent);
  bool cropped = false;
  for (int side = 0; side < 6; ++side)
  {
    const int inward = side % 2 == 0 ? 1 : -1;
    if (extent[side] != whole[side] && reach[side / 2] > 0)
    {
      extent[side] += inward * reach[side / 2];
      cropped = true;
    }
  }
  if (cropped)
  {
    output->Crop(extent);
  }
}

const char* AxisName(int axis)
{
  static const char* const names[3] = { "x", "y", "z" };
  return names[axis];
}

std::string ListPointArrays(vtkPointData* pointData)
{
  std::ostringstream list;
  for (int index = 0; index < pointData->GetNumberOfArrays(); ++index)
  {
    vtkAbstractArray* array = pointData->GetAbstractArray(index);
    const char* name = array->GetName();
    list << (index ? ", " : "") << "'" << (name ? name : "") << "' ("
         << array->GetNumberOfComponents() << " components)";
  }
  return pointData->GetNumberOfArrays() ? list.str() : std::string("none");
}

/// Magnitude alone needs no derivatives: the displacements, row by row.
void ComputeMagnitudeOnly(vtkDataArray* displacement, const deformcast::Grid& grid,
  const deformcast::MeasureWriter& writer, deformcast::ProgressReporter& progress)
{
  deformcast::RunOnRawValues(displacement,
    [&](const auto* values)
    {
      const int rowsPerSlice = grid.Size[1];
      vtkSMPTools::For(0, static_cast<vtkIdType>(rowsPerSlice) * grid.Size[2], rowsPerSlice,
        [&](vtkIdType first, vtkIdType last)
        {
          std::vector<double> planes(3 * static_cast<size_t>(grid.Size[0]));
          const double* const row[3] = { planes.data(), planes.data() + grid.Size[0],
            planes.data() + 2 * grid.Size[0] };
          for (vtkIdType rowIndex = first; rowIndex < last; ++rowIndex)
          {
            const vtkIdType firstPoint = grid.Tuple(0, static_cast<int>(rowIndex % rowsPerSlice),
              static_cast<int>(rowIndex / rowsPerSlice));
            for (int i = 0; i < grid.Size[0]; ++i)
            {
              const glm::dvec3 u = deformcast::ReadTuple(values, firstPoint + i);
              for (int component = 0; component < 3; ++component)
              {
                planes[component * grid.Size[0] + i] = u[component];
              }
            }
            writer.WriteDisplacementRow(firstPoint, row, grid.Size[0]);
          }
          progress.Advance(last - first);
        });
    });
}

/// Writes the measures into @a outputs with the derivative method the
/// filter's parameters select (none where no output needs one), and with
/// ANALYTIC the transform's u into @a displacement; false when scratch
/// memory ran out.
bool ComputeMeasures(vtkDeformationMeasures* filter, vtkImageData* input,
  vtkDataArray* displacement, const deformcast::MeasureOutputs& outputs)
{
  deformcast::MeasureWriter writer(
    glm::inverse(deformcast::IndexToPhysical(input)), filter->GetReverseSemantics());
  if (filter->GetOutputPrecision() == vtkAlgorithm::DOUBLE_PRECISION)
  {
    writer.SetArrays(outputs.Pointers<double>());
  }
  else
  {
    writer.SetArrays(outputs.Pointers<float>());
  }

  const deformcast::Grid grid = deformcast::MakeGrid(input);
  const double h = filter->GetScale();
  deformcast::ProgressReporter progress(
    filter, static_cast<vtkIdType>(grid.Size[1]) * grid.Size[2]);
  filter->UpdateProgress(0.0);
  try
  {
    if (filter->GetDerivativeMethod() == vtkDeformationMeasures::ANALYTIC)
    {
      deformcast::ComputeTransformDerivatives(
        filter->GetTransform(), input, displacement, writer, filter);
    }
    else if (!writer.NeedsDerivatives())
    {
      ComputeMagnitudeOnly(displacement, grid, writer, progress);
    }
    else if (filter->GetDerivativeMethod() == vtkDeformationMeasures::GAUSSIAN)
    {
      deformcast::ComputeGaussianDerivatives(
        displacement, grid, filter->GetSigma(), filter->GetKernelRadiusFactor(), writer, progress);
    }
    else if (h == 1.0)
    {
      deformcast::ComputeUnitScaleDifferences(displacement, grid, writer, progress);
    }
    else
    {
      deformcast::ComputeCentralDifferences(displacement, grid, h, writer, progress);
    }
  }
  catch (const std::bad_alloc&)
  {
    // Scratch buffers. The TBB and sequential backends of vtkSMPTools hand
    // a worker's exception to this thread; STDThread's pool cannot.
    return false;
  }
  return true;
}

}

//------------------------------------------------------------------------------
vtkDeformationMeasures::vtkDeformationMeasures()
  : LastOutputs(new deformcast::MeasureOutputs)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
vtkDeformationMeasures::~vtkDeformationMeasures() = default;

//------------------------------------------------------------------------------
void vtkDeformationMeasures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* const methods[] = { "CentralDifferences", "Gaussian", "Analytic" };
  os << indent << "DerivativeMethod: " << methods[this->DerivativeMethod] << "\n";
  os << indent << "Transform: " << this->Transform.Get() << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Sigma: " << this->Sigma[0] << " " << this->Sigma[1] << " " << this->Sigma[2]
     << "\n";
  os << indent << "KernelRadiusFactor: " << this->KernelRadiusFactor << "\n";
  const auto onOff = [](vtkTypeBool on) { return on ? "On" : "Off"; };
  os << indent << "ReverseSemantics: " << onOff(this->ReverseSemantics) << "\n";
  os << indent << "ComputeMagnitude: " << onOff(this->ComputeMagnitude) << "\n";
  os << indent << "ComputeDeterminant: " << onOff(this->ComputeDeterminant) << "\n";
  os << indent << "ComputeGrowth: " << onOff(this->ComputeGrowth) << "\n";
  os << indent << "ComputeFoldMask: " << onOff(this->ComputeFoldMask) << "\n";
  os << indent << "FoldCriterion: " << GetFoldCriterionName(this->FoldCriterion) << "\n";
  os << indent << "ComputeLogDeterminant: " << onOff(this->ComputeLogDeterminant) << "\n";
  os << indent << "ComputeJacobian: " << onOff(this->ComputeJacobian) << "\n";
  os << indent << "ComputeDisplacement: " << onOff(this->ComputeDisplacement) << "\n";
  os << indent
     << "OutputPrecision: " << (this->OutputPrecision == DOUBLE_PRECISION ? "Double" : "Single")
     << "\n";
}

//------------------------------------------------------------------------------
int vtkDeformationMeasures::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inputInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outputInfo = outputVector->GetInformationObject(0);
  int reach[3];
  this->GetStencilReach(reach);

  // Pieces are cut at the source (ParaView's ranks): more ghost levels
  // there. A sub-extent request grows here. Serial requests ask for the
  // whole extent and so still get it.
  const int ghostLevels =
    outputInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  inputInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
    ghostLevels + *std::max_element(reach, reach + 3));
  int whole[6];
  inputInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int extent[6];
  outputInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  for (int axis = 0; axis < 3; ++axis)
  {
    extent[2 * axis] = std::max(whole[2 * axis], extent[2 * axis] - reach[axis]);
    extent[2 * axis + 1] = std::min(whole[2 * axis + 1], extent[2 * axis + 1] + reach[axis]);
  }
  inputInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkDeformationMeasures::GetFoldCriterionName(int criterion)
{
  return criterion == FOLD_DIGITAL ? "digital" : "central";
}

//------------------------------------------------------------------------------
const char* vtkDeformationMeasures::GetDerivativeMethodName(int method)
{
  return method == GAUSSIAN ? "gaussian" : method == ANALYTIC ? "analytic" : "central";
}

//------------------------------------------------------------------------------
void vtkDeformationMeasures::SetTransform(vtkAbstractTransform* transform)
{
  if (this->Transform != transform)
  {
    this->Transform = transform;
    this->DerivativeMethod = transform     ? ANALYTIC
      : this->DerivativeMethod == ANALYTIC ? CENTRAL_DIFFERENCES
                                           : this->DerivativeMethod;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationMeasures::GetTransform()
{
  return this->Transform;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkDeformationMeasures::GetMTime()
{
  const vtkMTimeType time = this->Superclass::GetMTime();
  return this->Transform ? std::max(time, this->Transform->GetMTime()) : time;
}

//------------------------------------------------------------------------------
const char* vtkDeformationMeasures::GetDigitalStencilName(int stencil)
{
  return stencil >= 0 && stencil < deformcast::DigitalStencilCount
    ? deformcast::DigitalStencilNames[stencil]
    : nullptr;
}

//------------------------------------------------------------------------------
void vtkDeformationMeasures::InterpolateDisplacement(
  vtkImageData* field, vtkDataArray* displacement, const double continuousIndex[3], double u[3])
{
  const int* extent = field->GetExtent();
  int base[3];
  double weights[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    const int first = extent[2 * axis];
    const int last = extent[2 * axis + 1];
    base[axis] = std::clamp(
      static_cast<int>(std::floor(continuousIndex[axis])), first, std::max(first, last - 1));
    weights[axis] = std::clamp(continuousIndex[axis] - base[axis], 0.0, 1.0);
  }
  std::fill(u, u + 3, 0.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    int index[3];
    double weight = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const int step = (corner >> axis) & 1;
      index[axis] = std::min(base[axis] + step, extent[2 * axis + 1]);
      weight *= step ? weights[axis] : 1.0 - weights[axis];
    }
    double values[3];
    displacement->GetTuple(field->ComputePointId(index), values);
    for (int row = 0; row < 3; ++row)
    {
      u[row] += weight * values[row];
    }
  }
}

bool vtkDeformationMeasures::ComputeDigitalDeterminants(
  vtkImageData* field, vtkDataArray* displacement, int i, int j, int k, double determinants[10])
{
  const int* dimensions = field->GetDimensions();
  if (i < 0 || j < 0 || k < 0 || i >= dimensions[0] || j >= dimensions[1] || k >= dimensions[2])
  {
    return false;
  }
  const deformcast::DigitalDeterminants values =
    deformcast::ComputeDigitalDeterminants(field, displacement, i, j, k);
  std::copy(values.begin(), values.end(), determinants);
  return true;
}

namespace
{
/// ceil(@a voxels), at most the largest kernel radius; 1 where it is not
/// finite (such a parameter is refused by RequestData, but the pipeline
/// asks for the extent first).
int ReachOf(double voxels)
{
  return std::isfinite(voxels)
    ? static_cast<int>(std::ceil(std::min(voxels, double(deformcast::MaximumKernelRadius))))
    : 1;
}
}

//------------------------------------------------------------------------------
void vtkDeformationMeasures::GetStencilReach(int reach[3]) const
{
  const bool derivatives = this->ComputeDeterminant || this->ComputeGrowth ||
    this->ComputeFoldMask || this->ComputeLogDeterminant || this->ComputeJacobian;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!derivatives || this->DerivativeMethod == ANALYTIC)
    {
      reach[axis] = 0;
    }
    else if (this->DerivativeMethod == GAUSSIAN && this->Sigma[axis] > 0.0)
    {
      // As MakeAxisKernels truncates; sigma 0 is central differences at h = 1.
      reach[axis] = ReachOf(this->KernelRadiusFactor * this->Sigma[axis]);
    }
    else
    {
      reach[axis] = this->DerivativeMethod == GAUSSIAN ? 1 : ReachOf(this->Scale);
    }
    if (this->FoldCriterion == FOLD_DIGITAL && this->ComputeFoldMask)
    {
      reach[axis] = std::max(reach[axis], 1);
    }
  }
}

//------------------------------------------------------------------------------
std::string vtkDeformationMeasures::DescribeParameterProblem() const
{
  // The clamps of SetScale and SetKernelRadiusFactor let NaN through.
  for (const auto& [name, value] : { std::make_pair("Scale", this->Scale),
         std::make_pair("KernelRadiusFactor", this->KernelRadiusFactor) })
  {
    if (!std::isfinite(value))
    {
      std::ostringstream problem;
      problem << name << " is " << value << "; it must be a finite number";
      return problem.str();
    }
  }
  if (this->DerivativeMethod == ANALYTIC && !this->Transform)
  {
    return "the ANALYTIC derivative method needs a transform (SetTransform)";
  }
  if (this->DerivativeMethod != GAUSSIAN)
  {
    return std::string();
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const double sigma = this->Sigma[axis];
    if (!(sigma >= 0.0 && this->KernelRadiusFactor * sigma <= deformcast::MaximumKernelRadius))
    {
      std::ostringstream problem;
      problem << "Sigma along " << AxisName(axis) << " is " << sigma
              << "; it must be at least 0 and KernelRadiusFactor * Sigma at most "
              << static_cast<long long>(deformcast::MaximumKernelRadius) << " voxels";
      return problem.str();
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkDataArray* vtkDeformationMeasures::SelectDisplacement(
  vtkInformationVector** inputVector, vtkImageData* input, std::string& problem)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
  // An empty name is no choice: ParaView passes one until it knows the arrays.
  vtkInformation* selection = this->GetInputArrayInformation(0);
  const bool named = selection->Has(vtkDataObject::FIELD_NAME()) &&
    selection->Get(vtkDataObject::FIELD_NAME())[0] != '\0';
  if (!array && !named)
  {
    array = deformcast::FindDisplacement(input->GetPointData());
  }

  std::ostringstream message;
  const auto describe = [&message](vtkDataArray* displacement) -> std::ostringstream&
  {
    const char* name = displacement->GetName();
    message << "the displacement array '" << (name ? name : "") << "'";
    return message;
  };
  if (!array)
  {
    message << "no displacement: ";
    if (named)
    {
      message << "no point array named '"
              << this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME()) << "'";
    }
    else
    {
      message << "the input has no 3-component point array (point arrays: "
              << ListPointArrays(input->GetPointData()) << ")";
    }
  }
  else if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    describe(array) << " is not a point array";
  }
  else if (array->GetNumberOfComponents() != 3)
  {
    describe(array) << " has " << array->GetNumberOfComponents() << " components; it needs 3";
  }
  else if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    describe(array) << " has " << array->GetNumberOfTuples() << " tuples for "
                    << input->GetNumberOfPoints() << " points";
  }
  problem = message.str();
  return problem.empty() ? array : nullptr;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> vtkDeformationMeasures::DisplacementToMeasure(
  vtkInformationVector** inputVector, vtkImageData* input, std::string& problem)
{
  if (!this->Transform)
  {
    return this->SelectDisplacement(inputVector, input, problem);
  }
  const bool asDouble = this->OutputPrecision == DOUBLE_PRECISION;
  vtkSmartPointer<vtkDataArray> displacement;
  const bool digital = this->FoldCriterion == FOLD_DIGITAL && this->ComputeFoldMask;
  if (this->DerivativeMethod == ANALYTIC && !this->ComputeDisplacement && !digital)
  {
    return nullptr; // the derivative stage needs no array
  }
  if (this->DerivativeMethod == ANALYTIC)
  {
    // Filled as the derivatives are taken.
    displacement = vtkSmartPointer<vtkDataArray>::Take(
      vtkDataArray::CreateDataArray(asDouble ? VTK_DOUBLE : VTK_FLOAT));
    displacement->SetName("Displacement");
    displacement->SetNumberOfComponents(3);
    displacement = displacement->Allocate(3 * input->GetNumberOfPoints()) ? displacement : nullptr;
    if (displacement)
    {
      displacement->SetNumberOfTuples(input->GetNumberOfPoints());
    }
  }
  else
  {
    displacement = deformcast::SampleDisplacement(this->Transform, input, asDouble, this);
  }
  if (!displacement)
  {
    problem = "cannot allocate the displacement of " + std::to_string(input->GetNumberOfPoints()) +
      " points";
  }
  return displacement;
}

//------------------------------------------------------------------------------
int vtkDeformationMeasures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro(<< "the input must be a vtkImageData");
    return 0;
  }
  std::string problem = this->DescribeParameterProblem();
  if (problem.empty())
  {
    problem = deformcast::DescribeGridProblem(input);
  }
  vtkSmartPointer<vtkDataArray> displacement =
    problem.empty() ? this->DisplacementToMeasure(inputVector, input, problem) : nullptr;
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }

  deformcast::MeasureSelection selection;
  selection.Magnitude = this->ComputeMagnitude;
  selection.Determinant = this->ComputeDeterminant;
  selection.Growth = this->ComputeGrowth;
  selection.LogDeterminant = this->ComputeLogDeterminant;
  selection.FoldMask = this->ComputeFoldMask;
  selection.Jacobian = this->ComputeJacobian;
  const bool digital = this->FoldCriterion == FOLD_DIGITAL && this->ComputeFoldMask;
  selection.NonDiffeomorphicVolume = digital;
  const vtkIdType points = input->GetNumberOfPoints();
  deformcast::MeasureOutputs& outputs = *this->LastOutputs;
  if (!outputs.Allocate(this->OutputPrecision, selection, points) ||
    !ComputeMeasures(this, input, displacement, outputs))
  {
    outputs = deformcast::MeasureOutputs();
    vtkErrorMacro(<< "cannot allocate the memory for the measures of " << points << " points");
    return 0;
  }

  if (digital)
  {
    auto* folded = static_cast<unsigned char*>(outputs.FoldMask->GetVoidPointer(0));
    void* volume = outputs.NonDiffeomorphicVolume->GetVoidPointer(0);
    if (this->OutputPrecision == DOUBLE_PRECISION)
    {
      deformcast::ComputeDigitalFolds(input, displacement, folded, static_cast<double*>(volume));
    }
    else
    {
      deformcast::ComputeDigitalFolds(input, displacement, folded, static_cast<float*>(volume));
    }
  }
  output->ShallowCopy(input);
  outputs.AddTo(output->GetPointData());
  if (this->Transform && this->ComputeDisplacement)
  {
    output->GetPointData()->SetVectors(displacement);
  }
  CropUnreachedLayers(this, inputVector[0]->GetInformationObject(0), output);
  if (this->GetReleaseDataFlag())
  {
    outputs = deformcast::MeasureOutputs();
  }
  return 1;
}
