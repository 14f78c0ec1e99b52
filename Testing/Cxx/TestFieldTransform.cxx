// vtkDeformationFieldTransform reads a dense field as DeformCast's field
// path does, on a rotated, anisotropic, offset grid:
// - at the grid's points, u is the stored vector and J is
//   vtkDeformationMeasures' Jacobian (central differences at h = 1,
//   one-sided at the faces), to round-off;
// - between them, u is vtkDeformationMeasures::InterpolateDisplacement's
//   trilinear value and J the trilinear blend of the points' Jacobians;
// - NEAREST takes the nearest point's u and J;
// - within half a voxel beyond the outermost points the outermost values
//   hold, and farther out the transform is the identity (ITK's rule).
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"
#include "vtkDeformationFieldTransform.h"

#include "vtkMath.h"

#include <cmath>

namespace
{
using namespace measures_testing;

GridSpec RotatedGrid()
{
  GridSpec grid;
  grid.Size[0] = 9;
  grid.Size[1] = 7;
  grid.Size[2] = 6;
  grid.Spacing[0] = 1.5;
  grid.Spacing[1] = 2.0;
  grid.Spacing[2] = 2.5;
  grid.Origin[0] = -3.0;
  grid.Origin[1] = 4.0;
  grid.Origin[2] = 1.0;
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double direction[9] = { c, 0, s, 0, 1, 0, -s, 0, c };
  std::copy(direction, direction + 9, grid.Direction);
  return grid;
}

Vec3d Wave(const Vec3d& x)
{
  return Vec3d(std::sin(0.3 * x.y) + 0.02 * x.x * x.z, std::cos(0.2 * x.z) * 0.5,
    0.1 * x.x - 0.01 * x.y * x.y);
}

void Evaluate(
  vtkDeformationFieldTransform* transform, const double x[3], double u[3], double jacobian[3][3])
{
  double out[3];
  transform->InternalTransformDerivative(x, out, jacobian);
  vtkMath::Subtract(out, x, u);
}
}

int TestFieldTransform(int, char*[])
{
  vtkSmartPointer<vtkImageData> field = MakeField(RotatedGrid(), Wave);
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field);
  measures->ComputeJacobianOn();
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
  measures->Update();
  vtkImageData* measured = measures->GetOutput();
  vtkDataArray* jacobians = measured->GetPointData()->GetArray("Jacobian");
  vtkDataArray* displacement = field->GetPointData()->GetVectors();
  vtkNew<vtkDeformationFieldTransform> transform;
  transform->SetDisplacementField(field);
  transform->Update();

  // At every point, faces included.
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id)
  {
    double x[3], u[3], jacobian[3][3], stored[3], expected[9];
    field->GetPoint(id, x);
    Evaluate(transform, x, u, jacobian);
    displacement->GetTuple(id, stored);
    jacobians->GetTuple(id, expected);
    for (int row = 0; row < 3; ++row)
    {
      DC_CHECK_NEAR(u[row], stored[row], 1e-12);
      for (int column = 0; column < 3; ++column)
      {
        DC_CHECK_NEAR(jacobian[row][column], expected[3 * row + column], 1e-12);
      }
    }
  }

  // Between points: trilinear u; J blended from the cell's eight corners.
  const double index[3] = { 3.25, 2.4, 4.75 };
  double x[3], u[3], jacobian[3][3], interpolated[3];
  field->TransformContinuousIndexToPhysicalPoint(index, x);
  Evaluate(transform, x, u, jacobian);
  vtkDeformationMeasures::InterpolateDisplacement(field, displacement, index, interpolated);
  double blended[9] = { 0 };
  for (int corner = 0; corner < 8; ++corner)
  {
    int at[3];
    double weight = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const int step = (corner >> axis) & 1;
      at[axis] = static_cast<int>(std::floor(index[axis])) + step;
      const double fraction = index[axis] - std::floor(index[axis]);
      weight *= step ? fraction : 1.0 - fraction;
    }
    double cornerJacobian[9];
    jacobians->GetTuple(field->ComputePointId(at), cornerJacobian);
    for (int entry = 0; entry < 9; ++entry)
    {
      blended[entry] += weight * cornerJacobian[entry];
    }
  }
  for (int row = 0; row < 3; ++row)
  {
    DC_CHECK_NEAR(u[row], interpolated[row], 1e-12);
    for (int column = 0; column < 3; ++column)
    {
      DC_CHECK_NEAR(jacobian[row][column], blended[3 * row + column], 1e-12);
    }
  }

  // NEAREST: the nearest point's values.
  transform->SetInterpolation(vtkDeformationFieldTransform::NEAREST);
  transform->Update();
  Evaluate(transform, x, u, jacobian);
  const int nearest[3] = { 3, 2, 5 };
  double stored[3], expected[9];
  displacement->GetTuple(field->ComputePointId(const_cast<int*>(nearest)), stored);
  jacobians->GetTuple(field->ComputePointId(const_cast<int*>(nearest)), expected);
  for (int row = 0; row < 3; ++row)
  {
    DC_CHECK_NEAR(u[row], stored[row], 1e-12);
    DC_CHECK_NEAR(jacobian[row][row], expected[4 * row], 1e-12);
  }

  // Half a voxel beyond the last point along x: its value; beyond that, the identity.
  transform->SetInterpolation(vtkDeformationFieldTransform::LINEAR);
  transform->Update();
  for (const double beyond : { 8.4, 8.6 })
  {
    const double edge[3] = { beyond, 3.0, 2.0 };
    field->TransformContinuousIndexToPhysicalPoint(edge, x);
    Evaluate(transform, x, u, jacobian);
    const int last[3] = { 8, 3, 2 };
    displacement->GetTuple(field->ComputePointId(const_cast<int*>(last)), stored);
    for (int row = 0; row < 3; ++row)
    {
      DC_CHECK_NEAR(u[row], beyond < 8.5 ? stored[row] : 0.0, 1e-12);
      if (beyond > 8.5)
      {
        DC_CHECK(jacobian[row][row] == 1.0);
      }
    }
  }
  return deformcast_testing::Result();
}
