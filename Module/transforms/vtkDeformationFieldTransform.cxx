#include "vtkDeformationFieldTransform.h"

#include "DeformationGrid.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDeformationFieldTransform);

//------------------------------------------------------------------------------
vtkDeformationFieldTransform::vtkDeformationFieldTransform() = default;

//------------------------------------------------------------------------------
vtkDeformationFieldTransform::~vtkDeformationFieldTransform() = default;

//------------------------------------------------------------------------------
void vtkDeformationFieldTransform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DisplacementField: " << this->Field.Get() << "\n";
  os << indent << "Interpolation: " << (this->Interpolation == NEAREST ? "Nearest" : "Linear")
     << "\n";
}

//------------------------------------------------------------------------------
void vtkDeformationFieldTransform::SetDisplacementField(vtkImageData* field)
{
  if (this->Field != field)
  {
    this->Field = field;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkDeformationFieldTransform::GetDisplacementField()
{
  return this->Field;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkDeformationFieldTransform::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Field)
  {
    time = std::max(time, this->Field->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkDeformationFieldTransform::InternalUpdate()
{
  this->Values = nullptr;
  this->FloatValues = nullptr;
  this->DoubleValues = nullptr;
  std::fill(this->Size, this->Size + 3, 0);
  vtkDataArray* array =
    this->Field ? deformcast::FindDisplacement(this->Field->GetPointData()) : nullptr;
  if (!array || !deformcast::DescribeGridProblem(this->Field).empty() ||
    array->GetNumberOfTuples() != this->Field->GetNumberOfPoints())
  {
    return;
  }
  // Float and double fields are read where they are; others once as double.
  if (auto* floats = vtkFloatArray::FastDownCast(array))
  {
    this->FloatValues = floats->GetPointer(0);
    this->Values = array;
  }
  else
  {
    vtkSmartPointer<vtkDoubleArray> doubles = vtkDoubleArray::FastDownCast(array);
    if (!doubles)
    {
      doubles = vtkSmartPointer<vtkDoubleArray>::New();
      doubles->DeepCopy(array);
    }
    this->DoubleValues = doubles->GetPointer(0);
    this->Values = doubles;
  }
  this->Field->GetDimensions(this->Size);
  this->Field->GetOrigin(this->Origin);
  const glm::dmat3 toIndex = glm::inverse(deformcast::IndexToPhysical(this->Field));
  const int* extent = this->Field->GetExtent();
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      this->PhysicalToIndex[row][column] = toIndex[column][row];
    }
    this->FirstIndex[row] = extent[2 * row];
  }
}

//------------------------------------------------------------------------------
void vtkDeformationFieldTransform::AddPointValue(
  const int index[3], double weight, double u[3], double indexGradient[3][3]) const
{
  const auto read = [this](const int at[3], double value[3])
  {
    const vtkIdType id = at[0] +
      static_cast<vtkIdType>(this->Size[0]) *
        (at[1] + static_cast<vtkIdType>(this->Size[1]) * at[2]);
    for (int component = 0; component < 3; ++component)
    {
      value[component] = this->FloatValues ? this->FloatValues[3 * id + component]
                                           : this->DoubleValues[3 * id + component];
    }
  };
  double value[3];
  read(index, value);
  for (int component = 0; component < 3; ++component)
  {
    u[component] += weight * value[component];
  }
  for (int axis = 0; indexGradient && axis < 3; ++axis)
  {
    int plus[3] = { index[0], index[1], index[2] };
    int minus[3] = { index[0], index[1], index[2] };
    plus[axis] = std::min(index[axis] + 1, this->Size[axis] - 1);
    minus[axis] = std::max(index[axis] - 1, 0);
    const int span = plus[axis] - minus[axis];
    if (span == 0)
    {
      continue; // an axis one point thick has no derivative
    }
    double after[3], before[3];
    read(plus, after);
    read(minus, before);
    for (int component = 0; component < 3; ++component)
    {
      indexGradient[component][axis] += weight * (after[component] - before[component]) / span;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkDeformationFieldTransform::Locate(const double x[3], int base[3], double weight[3]) const
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double* row = this->PhysicalToIndex[axis];
    const double c = row[0] * (x[0] - this->Origin[0]) + row[1] * (x[1] - this->Origin[1]) +
      row[2] * (x[2] - this->Origin[2]) - this->FirstIndex[axis];
    // ITK's IsInsideBuffer: half a voxel beyond the outermost points (NaN is outside).
    if (!this->Values || !(c >= -0.5 && c < this->Size[axis] - 0.5))
    {
      return false;
    }
    if (this->Interpolation == NEAREST)
    {
      base[axis] = std::clamp(static_cast<int>(std::floor(c + 0.5)), 0, this->Size[axis] - 1);
      weight[axis] = 0.0;
    }
    else
    {
      base[axis] =
        std::clamp(static_cast<int>(std::floor(c)), 0, std::max(0, this->Size[axis] - 2));
      weight[axis] = std::clamp(c - base[axis], 0.0, 1.0);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkDeformationFieldTransform::EvaluateDisplacement(
  const double x[3], double u[3], double gradient[3][3])
{
  std::fill(u, u + 3, 0.0);
  if (gradient)
  {
    std::fill(&gradient[0][0], &gradient[0][0] + 9, 0.0);
  }
  int base[3];
  double weight[3];
  if (!this->Locate(x, base, weight))
  {
    return;
  }
  double indexGradient[3][3] = { { 0 } };
  for (int corner = 0; corner < 8; ++corner)
  {
    int index[3];
    double w = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const int step = (corner >> axis) & 1;
      index[axis] = std::min(base[axis] + step, this->Size[axis] - 1);
      w *= step ? weight[axis] : 1.0 - weight[axis];
    }
    if (w != 0.0)
    {
      this->AddPointValue(index, w, u, gradient ? indexGradient : nullptr);
    }
  }
  for (int component = 0; gradient && component < 3; ++component)
  {
    for (int column = 0; column < 3; ++column)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        gradient[component][column] +=
          indexGradient[component][axis] * this->PhysicalToIndex[axis][column];
      }
    }
  }
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationFieldTransform::MakeTransform()
{
  return vtkDeformationFieldTransform::New();
}

//------------------------------------------------------------------------------
void vtkDeformationFieldTransform::InternalDeepCopy(vtkAbstractTransform* transform)
{
  auto* source = static_cast<vtkDeformationFieldTransform*>(transform);
  this->CopyWarpSettings(source);
  this->SetDisplacementField(source->Field);
  this->Interpolation = source->Interpolation;
  this->Modified();
}
