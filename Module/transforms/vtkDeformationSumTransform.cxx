#include "vtkDeformationSumTransform.h"

#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkDeformationSumTransform);

//------------------------------------------------------------------------------
vtkDeformationSumTransform::vtkDeformationSumTransform() = default;

//------------------------------------------------------------------------------
vtkDeformationSumTransform::~vtkDeformationSumTransform() = default;

//------------------------------------------------------------------------------
void vtkDeformationSumTransform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Transforms: " << this->Terms.size() << "\n";
  for (const auto& term : this->Terms)
  {
    term->PrintSelf(os, indent.GetNextIndent());
  }
}

//------------------------------------------------------------------------------
void vtkDeformationSumTransform::AddTransform(vtkAbstractTransform* transform)
{
  if (transform)
  {
    this->Terms.emplace_back(transform);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDeformationSumTransform::RemoveAllTransforms()
{
  this->Terms.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationSumTransform::GetTransform(int index)
{
  return index >= 0 && index < this->GetNumberOfTransforms() ? this->Terms[index].Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkDeformationSumTransform::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  for (const auto& term : this->Terms)
  {
    time = std::max(time, term->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
void vtkDeformationSumTransform::InternalUpdate()
{
  for (const auto& term : this->Terms)
  {
    term->Update();
  }
}

//------------------------------------------------------------------------------
void vtkDeformationSumTransform::EvaluateDisplacement(
  const double x[3], double u[3], double gradient[3][3])
{
  std::fill(u, u + 3, 0.0);
  if (gradient)
  {
    std::fill(&gradient[0][0], &gradient[0][0] + 9, 0.0);
  }
  for (const auto& term : this->Terms)
  {
    double moved[3], jacobian[3][3];
    term->InternalTransformDerivative(x, moved, jacobian);
    for (int i = 0; i < 3; ++i)
    {
      u[i] += moved[i] - x[i];
      for (int j = 0; gradient && j < 3; ++j)
      {
        gradient[i][j] += jacobian[i][j] - (i == j ? 1.0 : 0.0);
      }
    }
  }
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationSumTransform::MakeTransform()
{
  return vtkDeformationSumTransform::New();
}

//------------------------------------------------------------------------------
void vtkDeformationSumTransform::InternalDeepCopy(vtkAbstractTransform* transform)
{
  auto* source = static_cast<vtkDeformationSumTransform*>(transform);
  this->CopyWarpSettings(source);
  this->Terms.clear();
  for (const auto& term : source->Terms)
  {
    vtkSmartPointer<vtkAbstractTransform> copy =
      vtkSmartPointer<vtkAbstractTransform>::Take(term->MakeTransform());
    copy->DeepCopy(term);
    this->Terms.push_back(copy);
  }
  this->Modified();
}
