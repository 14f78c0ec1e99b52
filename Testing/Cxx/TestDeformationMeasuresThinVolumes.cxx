// Volumes one and two voxels thick: an axis one voxel thick has zero
// derivative (both methods); two voxels give the one-sided difference
// (central differences) or, through edge replication, the folded Gaussian
// derivative kernel; a single voxel is identity.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include <cmath>
#include <functional>

namespace
{
using namespace measures_testing;

const double A = 0.2;     // du_x / dx
const double B = -0.3;    // du_y / dy
const double C = 0.25;    // du_z / dz
const double Shear = 0.1; // du_z / dx

Vec3d Linear(const Vec3d& x)
{
  return Vec3d(A * x.x, B * x.y, C * x.z + Shear * x.x);
}

vtkSmartPointer<vtkImageData> Thin(int thickness)
{
  GridSpec grid;
  grid.Size[0] = 14;
  grid.Size[1] = 12;
  grid.Size[2] = thickness;
  grid.Spacing[2] = 2.5;
  return MakeField(grid, Linear);
}

const auto Gaussian = [](vtkDeformationMeasures* measures)
{
  measures->SetDerivativeMethodToGaussian();
  measures->SetSigma(1.0, 1.0, 1.0);
};

/// The Gaussian derivative of sigma 1 (radius 3) on a two-voxel axis: every
/// tap m >= 1 reads u1 - u0 (edge replication), so the slope is
/// sum_m d_m (u1 - u0), d_m = m exp(-m^2 / 2) / (2 sum_m m^2 exp(-m^2 / 2)).
double FoldedDerivativeWeight()
{
  double weights = 0.0;
  double firstMoment = 0.0;
  for (int m = 1; m <= 3; ++m)
  {
    weights += m * std::exp(-0.5 * m * m);
    firstMoment += 2.0 * m * m * std::exp(-0.5 * m * m);
  }
  return weights / firstMoment;
}

void TestOneVoxelThick()
{
  vtkSmartPointer<vtkImageData> input = Thin(1);
  const double expected = (1.0 + A) * (1.0 + B); // dU/dz = 0: the third column is e_z
  for (const auto& configure : { std::function<void(vtkDeformationMeasures*)>(),
         std::function<void(vtkDeformationMeasures*)>(Gaussian) })
  {
    vtkSmartPointer<vtkImageData> output = Measure(input,
      [&](vtkDeformationMeasures* measures)
      {
        measures->ComputeJacobianOn();
        if (configure)
        {
          configure(measures);
        }
      });
    // Interior in x and y: linear fields are exact there for both methods.
    const Mat3d jacobian = JacobianAt(output, 6, 5, 0);
    DC_CHECK_NEAR(jacobian[2][2], 1.0, 0.0);
    DC_CHECK_NEAR(jacobian[2][0], 0.0, 0.0);
    DC_CHECK_NEAR(jacobian[0][2], Shear, 1e-14);
    DC_CHECK_NEAR(
      Value(output, vtkDeformationMeasures::DeterminantArrayName(), 6, 5, 0), expected, 1e-14);
  }
}

void TestTwoVoxelsThick()
{
  vtkSmartPointer<vtkImageData> input = Thin(2);
  vtkSmartPointer<vtkImageData> central =
    Measure(input, [](vtkDeformationMeasures* measures) { measures->ComputeJacobianOn(); });
  for (int k = 0; k < 2; ++k)
  {
    DC_CHECK_NEAR(JacobianAt(central, 6, 5, k)[2][2], 1.0 + C, 1e-14);
    DC_CHECK_NEAR(Value(central, vtkDeformationMeasures::DeterminantArrayName(), 6, 5, k),
      (1.0 + A) * (1.0 + B) * (1.0 + C), 1e-14);
  }
  vtkSmartPointer<vtkImageData> gaussian = Measure(input,
    [](vtkDeformationMeasures* measures)
    {
      Gaussian(measures);
      measures->ComputeJacobianOn();
    });
  DC_CHECK_NEAR(JacobianAt(gaussian, 6, 5, 1)[2][2], 1.0 + FoldedDerivativeWeight() * C, 1e-14);
  DC_CHECK_NEAR(JacobianAt(gaussian, 6, 5, 0)[0][0], 1.0 + A, 1e-14);
}

void TestSingleVoxel()
{
  GridSpec grid;
  grid.Size[0] = grid.Size[1] = grid.Size[2] = 1;
  vtkSmartPointer<vtkImageData> input =
    MakeField(grid, [](const Vec3d&) { return Vec3d(1, 2, 3); });
  for (const auto& configure : { std::function<void(vtkDeformationMeasures*)>(),
         std::function<void(vtkDeformationMeasures*)>(Gaussian) })
  {
    vtkSmartPointer<vtkImageData> output = Measure(input, configure);
    DC_CHECK_NEAR(Value(output, vtkDeformationMeasures::DeterminantArrayName(), 0, 0, 0), 1.0, 0.0);
    DC_CHECK_NEAR(Value(output, vtkDeformationMeasures::GrowthArrayName(), 0, 0, 0), 0.0, 0.0);
    DC_CHECK_NEAR(
      Value(output, vtkDeformationMeasures::MagnitudeArrayName(), 0, 0, 0), std::sqrt(14.0), 1e-15);
  }
}

// A line of voxels along z, and a 2-D image: only the axes with extent
// carry derivatives.
void TestLinesAndPlanes()
{
  GridSpec line;
  line.Size[0] = line.Size[1] = 1;
  line.Size[2] = 9;
  vtkSmartPointer<vtkImageData> output = Measure(MakeField(line, Linear));
  DC_CHECK_NEAR(
    Value(output, vtkDeformationMeasures::DeterminantArrayName(), 0, 0, 4), 1.0 + C, 1e-14);

  GridSpec plane;
  plane.Size[2] = 1;
  output = Measure(MakeField(plane, Linear), Gaussian);
  DC_CHECK_NEAR(Value(output, vtkDeformationMeasures::DeterminantArrayName(), 8, 8, 0),
    (1.0 + A) * (1.0 + B), 1e-14);
}
}

int TestDeformationMeasuresThinVolumes(int, char*[])
{
  TestOneVoxelThick();
  TestTwoVoxelsThick();
  TestSingleVoxel();
  TestLinesAndPlanes();
  return deformcast_testing::Result();
}
