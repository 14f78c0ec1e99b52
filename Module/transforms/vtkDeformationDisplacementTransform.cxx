#include "vtkDeformationDisplacementTransform.h"

//------------------------------------------------------------------------------
vtkDeformationDisplacementTransform::vtkDeformationDisplacementTransform() = default;

//------------------------------------------------------------------------------
vtkDeformationDisplacementTransform::~vtkDeformationDisplacementTransform() = default;

//------------------------------------------------------------------------------
void vtkDeformationDisplacementTransform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkDeformationDisplacementTransform::ForwardTransformPoint(const double in[3], double out[3])
{
  double u[3];
  this->EvaluateDisplacement(in, u, nullptr);
  for (int i = 0; i < 3; ++i)
  {
    out[i] = in[i] + u[i];
  }
}

//------------------------------------------------------------------------------
void vtkDeformationDisplacementTransform::ForwardTransformPoint(const float in[3], float out[3])
{
  const double point[3] = { in[0], in[1], in[2] };
  double moved[3];
  this->ForwardTransformPoint(point, moved);
  for (int i = 0; i < 3; ++i)
  {
    out[i] = static_cast<float>(moved[i]);
  }
}

//------------------------------------------------------------------------------
void vtkDeformationDisplacementTransform::ForwardTransformDerivative(
  const double in[3], double out[3], double derivative[3][3])
{
  double u[3];
  this->EvaluateDisplacement(in, u, derivative);
  for (int i = 0; i < 3; ++i)
  {
    out[i] = in[i] + u[i];
    derivative[i][i] += 1.0;
  }
}

//------------------------------------------------------------------------------
void vtkDeformationDisplacementTransform::ForwardTransformDerivative(
  const float in[3], float out[3], float derivative[3][3])
{
  const double point[3] = { in[0], in[1], in[2] };
  double moved[3], jacobian[3][3];
  this->ForwardTransformDerivative(point, moved, jacobian);
  for (int i = 0; i < 3; ++i)
  {
    out[i] = static_cast<float>(moved[i]);
    for (int j = 0; j < 3; ++j)
    {
      derivative[i][j] = static_cast<float>(jacobian[i][j]);
    }
  }
}

//------------------------------------------------------------------------------
void vtkDeformationDisplacementTransform::CopyWarpSettings(vtkWarpTransform* source)
{
  this->SetInverseTolerance(source->GetInverseTolerance());
  this->SetInverseIterations(source->GetInverseIterations());
  if (this->InverseFlag != source->GetInverseFlag())
  {
    this->Inverse();
  }
}
