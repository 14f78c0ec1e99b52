// The Jacobian is taken in physical coordinates: anisotropic spacing and a
// rotated (and a sheared) direction matrix give the physical-space Jacobian
// of an analytic field defined in physical space; the origin plays no part
// (1e6 mm gives the same numbers as 0).
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include <algorithm>
#include <cmath>

namespace
{
using namespace measures_testing;

// Linear plus quadratic in physical coordinates: quadratic in index
// coordinates too (the map is affine), so central differences at h = 1 are
// exact in the interior.
const Mat3d Gradient(0.12, -0.05, 0.03, 0.08, -0.1, 0.06, -0.04, 0.02, 0.15);

Vec3d Field(const Vec3d& x, const Vec3d& center)
{
  const Vec3d r = x - center;
  return Gradient * r + Vec3d(0.004 * r.y * r.z, -0.003 * r.x * r.x, 0.002 * r.x * r.y);
}

Mat3d FieldJacobian(const Vec3d& x, const Vec3d& center)
{
  const Vec3d r = x - center;
  Mat3d jacobian = Mat3d(1.0) + Gradient;
  jacobian[1][0] += 0.004 * r.z; // du_x / dy
  jacobian[2][0] += 0.004 * r.y; // du_x / dz
  jacobian[0][1] += -0.006 * r.x;
  jacobian[0][2] += 0.002 * r.y;
  jacobian[1][2] += 0.002 * r.x;
  return jacobian;
}

GridSpec OrientedGrid(const double direction[9], double originOffset)
{
  GridSpec grid;
  grid.Size[0] = 12;
  grid.Size[1] = 10;
  grid.Size[2] = 9;
  grid.Spacing[0] = 0.5;
  grid.Spacing[1] = 1.25;
  grid.Spacing[2] = 2.0;
  grid.Origin[0] = 10.0 + originOffset;
  grid.Origin[1] = -20.0 + originOffset;
  grid.Origin[2] = 5.0 + originOffset;
  std::copy(direction, direction + 9, grid.Direction);
  return grid;
}

double MaxInteriorJacobianError(const double direction[9])
{
  const GridSpec grid = OrientedGrid(direction, 0.0);
  const Vec3d center(14.0, -15.0, 12.0);
  vtkSmartPointer<vtkImageData> input =
    MakeField(grid, [&](const Vec3d& x) { return Field(x, center); });
  vtkSmartPointer<vtkImageData> output =
    Measure(input, [](vtkDeformationMeasures* measures) { measures->ComputeJacobianOn(); });
  double worst = 0.0;
  ForEachInterior(grid.Size, 1,
    [&](int i, int j, int k)
    {
      const Mat3d expected = FieldJacobian(PhysicalPoint(input, i, j, k), center);
      const Mat3d difference = JacobianAt(output, i, j, k) - expected;
      for (int column = 0; column < 3; ++column)
      {
        for (int row = 0; row < 3; ++row)
        {
          worst = std::max(worst, std::abs(difference[column][row]));
        }
      }
      worst = std::max(worst,
        std::abs(Value(output, vtkDeformationMeasures::DeterminantArrayName(), i, j, k) -
          glm::determinant(expected)));
    });
  return worst;
}

void TestOrientations()
{
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  // Rotation by 0.7 rad about (1, 2, 3) / |(1, 2, 3)|, row-major.
  const double c = std::cos(0.7);
  const double s = std::sin(0.7);
  const Vec3d a = glm::normalize(Vec3d(1.0, 2.0, 3.0));
  const double rotated[9] = { c + a.x * a.x * (1 - c), a.x * a.y * (1 - c) - a.z * s,
    a.x * a.z * (1 - c) + a.y * s, a.y * a.x * (1 - c) + a.z * s, c + a.y * a.y * (1 - c),
    a.y * a.z * (1 - c) - a.x * s, a.z * a.x * (1 - c) - a.y * s, a.z * a.y * (1 - c) + a.x * s,
    c + a.z * a.z * (1 - c) };
  // A flip of the y axis and a shear: any invertible matrix is honoured.
  const double flippedSheared[9] = { 1, 0.3, 0, 0, -1, 0, 0.2, 0, 1 };
  for (const double* direction : { identity, rotated, flippedSheared })
  {
    DC_CHECK_NEAR(MaxInteriorJacobianError(direction), 0.0, 1e-12);
  }
}

// Guards the test rather than the filter: had the filter ignored the
// rotation, it would report (J - I) D + I instead of J, which differs from J
// by far more than the tolerance above.
void TestDirectionMatters()
{
  const double c = std::cos(0.7);
  const double s = std::sin(0.7);
  const Mat3d direction(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0); // column-major
  const Mat3d jacobian = FieldJacobian(Vec3d(12.0, -14.0, 9.0), Vec3d(14.0, -15.0, 12.0));
  const Mat3d ignoringDirection = (jacobian - Mat3d(1.0)) * direction + Mat3d(1.0);
  double difference = 0.0;
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      difference =
        std::max(difference, std::abs(ignoringDirection[column][row] - jacobian[column][row]));
    }
  }
  DC_CHECK(difference > 1e-2);
}

// The origin only places the grid: the same field relative to the origin
// gives bit-identical measures with the origin at 0 or at 1e6 mm.
void TestFarOrigin()
{
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  vtkSmartPointer<vtkImageData> outputs[2];
  for (int index = 0; index < 2; ++index)
  {
    const GridSpec grid = OrientedGrid(identity, index == 0 ? 0.0 : 1e6);
    const Vec3d origin(grid.Origin[0], grid.Origin[1], grid.Origin[2]);
    outputs[index] = Measure(
      MakeField(grid, [&](const Vec3d& x) { return Field(x - origin, Vec3d(4.0, 5.0, 7.0)); }));
  }
  for (const char* name :
    { vtkDeformationMeasures::GrowthArrayName(), vtkDeformationMeasures::DeterminantArrayName() })
  {
    vtkDataArray* near = outputs[0]->GetPointData()->GetArray(name);
    vtkDataArray* far = outputs[1]->GetPointData()->GetArray(name);
    double worst = 0.0;
    for (vtkIdType point = 0; point < near->GetNumberOfTuples(); ++point)
    {
      worst = std::max(worst, std::abs(near->GetComponent(point, 0) - far->GetComponent(point, 0)));
    }
    DC_CHECK_NEAR(worst, 0.0, 0.0);
  }
  double origin[3];
  outputs[1]->GetOrigin(origin);
  DC_CHECK_NEAR(origin[0], 10.0 + 1e6, 0.0);
}
}

int TestDeformationMeasuresGeometry(int, char*[])
{
  TestOrientations();
  TestDirectionMatters();
  TestFarOrigin();
  return deformcast_testing::Result();
}
