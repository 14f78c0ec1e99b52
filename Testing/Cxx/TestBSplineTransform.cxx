// vtkDeformationBSplineTransform against analytic truth, on a rotated,
// anisotropic, offset grid whose first node is not index 0 (ITK's
// GridIndex), for spline orders 1 to 3:
// - B-splines of every order reproduce a linear function from its samples
//   at the nodes: u(x) = L x + b and J = I + L exactly, which pins the grid's
//   geometry (origin, spacing, direction, first index) and the kernels'
//   partition of unity;
// - the analytic Jacobian equals central differences of the transform's
//   own points (double, h = 1e-5 mm) on random coefficients, which pins
//   the kernels' derivatives;
// - outside the valid region the transform is the identity, and the upper
//   face is inside exactly where InclusiveUpperFace says (ITK's rule).
#include "DeformCastTesting.h"
#include "vtkDeformationBSplineTransform.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <functional>

namespace
{
using Coefficient = std::function<void(const double node[3], double value[3])>;

/// A coefficient grid of 7 x 8 x 6 nodes from index (1, 2, 0), spacing
/// 3 x 4 x 5 mm, rotated 30 degrees about (1, 2, 2), origin (-5, 10, 3);
/// @a plain: spacing 1, origin 0, no rotation, where a node's index and
/// position convert exactly.
vtkSmartPointer<vtkImageData> MakeCoefficients(const Coefficient& coefficient, bool plain = false)
{
  vtkNew<vtkImageData> grid;
  grid->SetExtent(1, 7, 2, 9, 0, 5);
  grid->SetSpacing(plain ? 1.0 : 3.0, plain ? 1.0 : 4.0, plain ? 1.0 : 5.0);
  grid->SetOrigin(plain ? 0.0 : -5.0, plain ? 0.0 : 10.0, plain ? 0.0 : 3.0);
  double axis[3] = { 1.0, 2.0, 2.0 };
  vtkMath::Normalize(axis);
  double quaternion[4] = { std::cos(vtkMath::RadiansFromDegrees(15.0)), 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
  {
    quaternion[i + 1] = std::sin(vtkMath::RadiansFromDegrees(15.0)) * axis[i];
  }
  double rotation[3][3];
  vtkMath::QuaternionToMatrix3x3(quaternion, rotation);
  if (plain)
  {
    vtkMath::Identity3x3(rotation);
  }
  grid->SetDirectionMatrix(&rotation[0][0]);
  vtkNew<vtkDoubleArray> values;
  values->SetNumberOfComponents(3);
  values->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType node = 0; node < grid->GetNumberOfPoints(); ++node)
  {
    double position[3], value[3];
    grid->GetPoint(node, position);
    coefficient(position, value);
    values->SetTypedTuple(node, value);
  }
  grid->GetPointData()->SetVectors(values);
  return grid;
}

vtkSmartPointer<vtkDeformationBSplineTransform> MakeBSpline(
  vtkImageData* coefficients, int order, bool inclusive)
{
  auto bspline = vtkSmartPointer<vtkDeformationBSplineTransform>::New();
  bspline->SetCoefficients(coefficients);
  bspline->SetSplineOrder(order);
  bspline->SetInclusiveUpperFace(inclusive);
  bspline->Update();
  return bspline;
}

/// A physical point at continuous index @a c (from the first node) of the grid.
void PointAt(vtkImageData* grid, const double c[3], double x[3])
{
  const int* extent = grid->GetExtent();
  const double index[3] = { c[0] + extent[0], c[1] + extent[2], c[2] + extent[4] };
  grid->TransformContinuousIndexToPhysicalPoint(index, x);
}

/// A random continuous index in the valid region of @a order on the 7 x 8 x 6 grid.
void RandomInside(vtkMinimalStandardRandomSequence* random, int order, double c[3])
{
  const int size[3] = { 7, 8, 6 };
  for (int axis = 0; axis < 3; ++axis)
  {
    const double lower = 0.5 * (order - 1);
    const double upper = size[axis] - 1 - lower;
    c[axis] = lower + 1e-3 + (upper - lower - 2e-3) * random->GetNextValue();
  }
}

const double Linear[3][3] = { { 0.05, -0.02, 0.01 }, { 0.03, 0.04, -0.06 }, { -0.01, 0.02, 0.07 } };
const double Shift[3] = { 0.4, -1.1, 0.7 };

void LinearFunction(const double x[3], double value[3])
{
  for (int row = 0; row < 3; ++row)
  {
    value[row] = Shift[row];
    for (int column = 0; column < 3; ++column)
    {
      value[row] += Linear[row][column] * x[column];
    }
  }
}

void CheckLinearPrecision(int order)
{
  vtkSmartPointer<vtkImageData> grid = MakeCoefficients(LinearFunction);
  vtkSmartPointer<vtkDeformationBSplineTransform> bspline = MakeBSpline(grid, order, false);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(order);
  for (int sample = 0; sample < 200; ++sample)
  {
    double c[3], x[3], moved[3], jacobian[3][3], expected[3];
    RandomInside(random, order, c);
    PointAt(grid, c, x);
    bspline->InternalTransformDerivative(x, moved, jacobian);
    LinearFunction(x, expected);
    for (int row = 0; row < 3; ++row)
    {
      DC_CHECK_NEAR(moved[row] - x[row], expected[row], 1e-12);
      for (int column = 0; column < 3; ++column)
      {
        DC_CHECK_NEAR(jacobian[row][column], (row == column) + Linear[row][column], 1e-12);
      }
    }
  }
}

void CheckDerivatives(int order)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(10 + order);
  vtkSmartPointer<vtkImageData> grid = MakeCoefficients(
    [&random](const double*, double value[3])
    {
      for (int i = 0; i < 3; ++i)
      {
        value[i] = 4.0 * (random->GetNextValue() - 0.5);
      }
    });
  vtkSmartPointer<vtkDeformationBSplineTransform> bspline = MakeBSpline(grid, order, false);
  const double h = 1e-5;
  for (int sample = 0; sample < 100; ++sample)
  {
    double c[3], x[3], moved[3], jacobian[3][3];
    RandomInside(random, order, c);
    // Order 1 is not differentiable across node planes: stay off them.
    for (int axis = 0; order == 1 && axis < 3; ++axis)
    {
      c[axis] = std::floor(c[axis]) + 0.01 + 0.98 * (c[axis] - std::floor(c[axis]));
    }
    PointAt(grid, c, x);
    bspline->InternalTransformDerivative(x, moved, jacobian);
    for (int column = 0; column < 3; ++column)
    {
      double plus[3] = { x[0], x[1], x[2] }, minus[3] = { x[0], x[1], x[2] };
      plus[column] += h;
      minus[column] -= h;
      double after[3], before[3];
      bspline->TransformPoint(plus, after);
      bspline->TransformPoint(minus, before);
      for (int row = 0; row < 3; ++row)
      {
        DC_CHECK_NEAR(jacobian[row][column], (after[row] - before[row]) / (2 * h), 1e-7);
      }
    }
  }
}

void CheckOutside(int order)
{
  vtkSmartPointer<vtkImageData> grid = MakeCoefficients(LinearFunction, true);
  for (const bool inclusive : { false, true })
  {
    vtkSmartPointer<vtkDeformationBSplineTransform> bspline = MakeBSpline(grid, order, inclusive);
    const double lower = 0.5 * (order - 1);
    const double below[3] = { lower - 1e-9, 3.0, 2.5 };
    const double face[3] = { 3.0, 7.0 - lower, 2.5 };
    double x[3], moved[3], jacobian[3][3], expected[3];
    PointAt(grid, below, x);
    bspline->InternalTransformDerivative(x, moved, jacobian);
    DC_CHECK(!bspline->IsInside(x));
    for (int row = 0; row < 3; ++row)
    {
      DC_CHECK(moved[row] == x[row]);
      for (int column = 0; column < 3; ++column)
      {
        DC_CHECK(jacobian[row][column] == (row == column ? 1.0 : 0.0));
      }
    }
    PointAt(grid, face, x);
    DC_CHECK(bspline->IsInside(x) == inclusive);
    bspline->TransformPoint(x, moved);
    LinearFunction(x, expected);
    DC_CHECK_NEAR(moved[0] - x[0], inclusive ? expected[0] : 0.0, 1e-9);
  }
}
}

int TestBSplineTransform(int, char*[])
{
  for (int order = 1; order <= 3; ++order)
  {
    CheckLinearPrecision(order);
    CheckDerivatives(order);
    CheckOutside(order);
  }
  // Without coefficients the transform is the identity.
  vtkNew<vtkDeformationBSplineTransform> empty;
  const double x[3] = { 1, 2, 3 };
  double moved[3];
  empty->TransformPoint(x, moved);
  DC_CHECK(moved[0] == 1 && moved[1] == 2 && moved[2] == 3);
  return deformcast_testing::Result();
}
