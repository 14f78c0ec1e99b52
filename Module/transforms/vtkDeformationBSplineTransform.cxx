#include "vtkDeformationBSplineTransform.h"

#include "DeformationBSpline.h"
#include "DeformationGrid.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDeformationBSplineTransform);

//------------------------------------------------------------------------------
vtkDeformationBSplineTransform::vtkDeformationBSplineTransform() = default;

//------------------------------------------------------------------------------
vtkDeformationBSplineTransform::~vtkDeformationBSplineTransform() = default;

//------------------------------------------------------------------------------
void vtkDeformationBSplineTransform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Coefficients: " << this->Coefficients.Get() << "\n";
  os << indent << "SplineOrder: " << this->SplineOrder << "\n";
  os << indent << "InclusiveUpperFace: " << (this->InclusiveUpperFace ? "On" : "Off") << "\n";
  os << indent << "BorderMode: " << (this->BorderMode == CLAMP ? "Clamp" : "Zero") << "\n";
}

//------------------------------------------------------------------------------
void vtkDeformationBSplineTransform::SetCoefficients(vtkImageData* coefficients)
{
  if (this->Coefficients != coefficients)
  {
    this->Coefficients = coefficients;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkDeformationBSplineTransform::GetCoefficients()
{
  return this->Coefficients;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkDeformationBSplineTransform::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Coefficients)
  {
    time = std::max(time, this->Coefficients->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
size_t vtkDeformationBSplineTransform::GetMemorySize() const
{
  return this->Values.size() * sizeof(double);
}

//------------------------------------------------------------------------------
void vtkDeformationBSplineTransform::InternalUpdate()
{
  this->Values.clear();
  std::fill(this->Size, this->Size + 3, 0);
  vtkDataArray* array =
    this->Coefficients ? deformcast::FindDisplacement(this->Coefficients->GetPointData()) : nullptr;
  int size[3] = { 0, 0, 0 };
  if (this->Coefficients)
  {
    this->Coefficients->GetDimensions(size);
  }
  // Without clamping, fewer than order + 1 nodes along an axis leave no
  // point inside, and bsplineInside would take the upper face of such a
  // grid for inside.
  if (!array || !deformcast::DescribeGridProblem(this->Coefficients).empty() ||
    array->GetNumberOfTuples() != this->Coefficients->GetNumberOfPoints() ||
    (this->BorderMode == ZERO && *std::min_element(size, size + 3) < this->SplineOrder + 1))
  {
    return;
  }
  this->Values.resize(3 * static_cast<size_t>(array->GetNumberOfTuples()));
  for (vtkIdType node = 0; node < array->GetNumberOfTuples(); ++node)
  {
    array->GetTuple(node, this->Values.data() + 3 * node);
  }
  std::copy(size, size + 3, this->Size);
  this->Coefficients->GetOrigin(this->Origin);
  const glm::dmat3 toIndex = glm::inverse(deformcast::IndexToPhysical(this->Coefficients));
  const int* extent = this->Coefficients->GetExtent();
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
bool vtkDeformationBSplineTransform::Evaluate(
  const double x[3], double u[3], double gradient[3][3]) const
{
  std::fill(u, u + 3, 0.0);
  if (gradient)
  {
    std::fill(&gradient[0][0], &gradient[0][0] + 9, 0.0);
  }
  if (this->Values.empty())
  {
    return false;
  }
  deformcast::AxisWeights weights[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double* row = this->PhysicalToIndex[axis];
    double c = row[0] * (x[0] - this->Origin[0]) + row[1] * (x[1] - this->Origin[1]) +
      row[2] * (x[2] - this->Origin[2]) - this->FirstIndex[axis];
    if (this->BorderMode == CLAMP && std::isfinite(c))
    {
      weights[axis] = deformcast::bsplineClampedAxisWeights(c, this->Size[axis], this->SplineOrder);
      continue;
    }
    if (this->BorderMode == CLAMP ||
      !deformcast::bsplineInside(
        c, this->Size[axis], this->SplineOrder, this->InclusiveUpperFace != 0))
    {
      return false;
    }
    weights[axis] = deformcast::bsplineAxisWeights(c, this->SplineOrder);
  }
  const deformcast::BSplineSample sample =
    deformcast::bsplineSample(this->Values.data(), this->Size, this->SplineOrder, weights);
  for (int component = 0; component < 3; ++component)
  {
    u[component] = sample.Displacement[component];
    if (!gradient)
    {
      continue;
    }
    // du/dx = du/dc dc/dx, dc/dx the rows of PhysicalToIndex.
    for (int column = 0; column < 3; ++column)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        gradient[component][column] +=
          sample.IndexGradient[axis][component] * this->PhysicalToIndex[axis][column];
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkDeformationBSplineTransform::EvaluateDisplacement(
  const double x[3], double u[3], double gradient[3][3])
{
  this->Evaluate(x, u, gradient);
}

//------------------------------------------------------------------------------
bool vtkDeformationBSplineTransform::IsInside(const double x[3])
{
  this->Update();
  double u[3];
  return this->Evaluate(x, u, nullptr);
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationBSplineTransform::MakeTransform()
{
  return vtkDeformationBSplineTransform::New();
}

//------------------------------------------------------------------------------
void vtkDeformationBSplineTransform::InternalDeepCopy(vtkAbstractTransform* transform)
{
  auto* source = static_cast<vtkDeformationBSplineTransform*>(transform);
  this->CopyWarpSettings(source);
  this->SetCoefficients(source->Coefficients);
  this->SplineOrder = source->SplineOrder;
  this->InclusiveUpperFace = source->InclusiveUpperFace;
  this->BorderMode = source->BorderMode;
  this->Modified();
}
