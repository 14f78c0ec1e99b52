#include "vtkDeformationBSplineChain.h"

#include "vtkDeformationBSplineTransform.h"
#include "vtkGeneralTransform.h"
#include "vtkLinearTransform.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkDeformationBSplineChain);

namespace
{
/// @a point through the row-major 4x4 @a matrix.
void Apply(vtkMatrix4x4* matrix, const double point[3], double result[3])
{
  const double in[4] = { point[0], point[1], point[2], 1.0 };
  double out[4];
  matrix->MultiplyPoint(in, out);
  std::copy(out, out + 3, result);
}
}

//------------------------------------------------------------------------------
vtkDeformationBSplineChain::vtkDeformationBSplineChain()
  : Pre(vtkSmartPointer<vtkMatrix4x4>::New())
  , Post(vtkSmartPointer<vtkMatrix4x4>::New())
{
}

//------------------------------------------------------------------------------
vtkDeformationBSplineChain::~vtkDeformationBSplineChain() = default;

//------------------------------------------------------------------------------
void vtkDeformationBSplineChain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BSpline: " << this->BSpline.Get() << "\n";
  os << indent << "Reason: " << this->Reason << "\n";
  os << indent << "PreMatrix:\n";
  this->Pre->PrintSelf(os, indent.GetNextIndent());
  os << indent << "PostMatrix:\n";
  this->Post->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
vtkDeformationBSplineTransform* vtkDeformationBSplineChain::GetBSpline()
{
  return this->BSpline;
}

//------------------------------------------------------------------------------
vtkMatrix4x4* vtkDeformationBSplineChain::GetPreMatrix()
{
  return this->Pre;
}

//------------------------------------------------------------------------------
vtkMatrix4x4* vtkDeformationBSplineChain::GetPostMatrix()
{
  return this->Post;
}

//------------------------------------------------------------------------------
bool vtkDeformationBSplineChain::SetTransform(vtkAbstractTransform* transform)
{
  this->BSpline = nullptr;
  this->Pre->Identity();
  this->Post->Identity();
  this->Reason.clear();
  if (!transform)
  {
    this->Reason = "there is no transform";
  }
  else
  {
    transform->Update();
    if (this->AddPiece(transform) && !this->BSpline)
    {
      this->Reason = "it holds no B-spline (linear pieces alone, whose sampled field is exact)";
    }
  }
  if (!this->Reason.empty())
  {
    this->BSpline = nullptr;
    this->Pre->Identity();
    this->Post->Identity();
  }
  this->Modified();
  return this->Reason.empty();
}

//------------------------------------------------------------------------------
bool vtkDeformationBSplineChain::AddPiece(vtkAbstractTransform* transform)
{
  if (auto* general = vtkGeneralTransform::SafeDownCast(transform))
  {
    for (int i = 0; i < general->GetNumberOfConcatenatedTransforms(); ++i)
    {
      if (!this->AddPiece(general->GetConcatenatedTransform(i)))
      {
        return false;
      }
    }
    return true;
  }
  if (auto* linear = vtkLinearTransform::SafeDownCast(transform))
  {
    linear->Update();
    vtkMatrix4x4* side = this->BSpline ? this->Post : this->Pre;
    vtkMatrix4x4::Multiply4x4(linear->GetMatrix(), side, side);
    return true;
  }
  auto* bspline = vtkDeformationBSplineTransform::SafeDownCast(transform);
  if (bspline && this->BSpline)
  {
    this->Reason = "it holds more than one B-spline";
  }
  else if (bspline && bspline->GetInverseFlag())
  {
    this->Reason = "its B-spline is inverted (an iteration, not a polynomial)";
  }
  else if (bspline)
  {
    bspline->Update();
    this->BSpline = bspline;
    return true;
  }
  else
  {
    this->Reason = std::string("it holds a ") + transform->GetClassName() +
      ", which is not linear nor a B-spline";
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkDeformationBSplineChain::ChainDisplacement(const double x[3], double u[3])
{
  double y[3], b[3], unused[3][3], moved[3];
  Apply(this->Pre, x, y);
  this->BSpline->EvaluateDisplacement(y, b, unused);
  for (int i = 0; i < 3; ++i)
  {
    y[i] += b[i];
  }
  Apply(this->Post, y, moved);
  for (int i = 0; i < 3; ++i)
  {
    u[i] = moved[i] - x[i];
  }
}

//------------------------------------------------------------------------------
void vtkDeformationBSplineChain::ChainDisplacementGradient(const double x[3], double gradient[3][3])
{
  double y[3], b[3], db[3][3];
  Apply(this->Pre, x, y);
  this->BSpline->EvaluateDisplacement(y, b, db);
  // M_post (I + db/dy) M_pre - I, row by row.
  double inner[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      inner[i][j] = this->Pre->GetElement(i, j);
      for (int k = 0; k < 3; ++k)
      {
        inner[i][j] += db[i][k] * this->Pre->GetElement(k, j);
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      gradient[i][j] = i == j ? -1.0 : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        gradient[i][j] += this->Post->GetElement(i, k) * inner[k][j];
      }
    }
  }
}
