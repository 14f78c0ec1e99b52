// Central differences at scale h: second-order convergence on a smooth field,
// exactness where the stencil is exact (linear fields everywhere, quadratic
// ones in the interior, also at fractional h), the documented one-sided
// differences at the boundary, and the log determinant against ln of the
// analytic det J (the waves, vtkSyntheticDeformationSource's fields).
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"
#include "vtkSyntheticDeformationSource.h"

#include <algorithm>
#include <cmath>

namespace
{
using namespace measures_testing;

// Three plane waves, one per component, so all nine derivatives differ.
const Vec3d WaveVectors[3] = { Vec3d(0.09, 0.05, -0.07), Vec3d(-0.04, 0.1, 0.06),
  Vec3d(0.07, -0.06, 0.08) };
const double Amplitude = 1.5;

Vec3d Waves(const Vec3d& x)
{
  return Amplitude *
    Vec3d(std::sin(glm::dot(WaveVectors[0], x) + 0.3), std::sin(glm::dot(WaveVectors[1], x) - 0.2),
      std::sin(glm::dot(WaveVectors[2], x) + 1.1));
}

Mat3d WavesJacobian(const Vec3d& x)
{
  const double phases[3] = { 0.3, -0.2, 1.1 };
  Mat3d jacobian(1.0);
  for (int component = 0; component < 3; ++component)
  {
    const double slope =
      Amplitude * std::cos(glm::dot(WaveVectors[component], x) + phases[component]);
    for (int axis = 0; axis < 3; ++axis)
    {
      jacobian[axis][component] += slope * WaveVectors[component][axis];
    }
  }
  return jacobian;
}

vtkSmartPointer<vtkImageData> CentralJacobian(vtkImageData* input, double h)
{
  return Measure(input,
    [h](vtkDeformationMeasures* measures)
    {
      measures->SetScale(h);
      measures->ComputeJacobianOn();
    });
}

void TestSecondOrderConvergence()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(24), Waves);
  const int margin = 8; // the largest h below, so every voxel measured is interior
  double errors[4];
  const double scales[4] = { 1.0, 2.0, 4.0, 8.0 };
  for (int index = 0; index < 4; ++index)
  {
    errors[index] =
      MaxJacobianError(CentralJacobian(input, scales[index]), input, margin, WavesJacobian);
  }
  // Error = k^3 h^2 / 6 + O(h^4): the ratio tends to 4 as k h -> 0.
  for (int index = 0; index + 1 < 4; ++index)
  {
    DC_CHECK_NEAR(errors[index + 1] / errors[index], 4.0, 0.25);
  }
  DC_CHECK(errors[0] < 2e-3);
}

void TestExactStencils()
{
  const Mat3d gradient(0.2, -0.1, 0.05, 0.3, -0.25, 0.15, -0.05, 0.1, 0.4);
  const Field linear = [&](const Vec3d& x) { return gradient * x + Vec3d(1.0, -2.0, 0.5); };
  // dU/dx is exact for quadratics in the interior: also at fractional h, where
  // the interpolation errors of the two samples are equal and cancel.
  const Field quadratic = [&](const Vec3d& x)
  {
    return linear(x) +
      Vec3d(0.01 * x.x * x.x, 0.02 * x.x * x.y, -0.015 * x.z * x.z + 0.01 * x.y * x.z);
  };
  const auto quadraticJacobian = [&](const Vec3d& x)
  {
    Mat3d jacobian = Mat3d(1.0) + gradient;
    jacobian[0][0] += 0.02 * x.x;
    jacobian[0][1] += 0.02 * x.y;
    jacobian[1][1] += 0.02 * x.x;
    jacobian[1][2] += 0.01 * x.z;
    jacobian[2][2] += -0.03 * x.z + 0.01 * x.y;
    return jacobian;
  };
  const auto linearJacobian = [&](const Vec3d&) { return Mat3d(1.0) + gradient; };

  vtkSmartPointer<vtkImageData> linearInput = MakeField(Cube(12), linear);
  vtkSmartPointer<vtkImageData> quadraticInput = MakeField(Cube(12), quadratic);
  for (double h : { 1.0, 1.5, 2.0, 2.5, 3.7 })
  {
    DC_CHECK_NEAR(MaxJacobianError(CentralJacobian(linearInput, h), linearInput, 0, linearJacobian),
      0.0, 1e-13);
    DC_CHECK_NEAR(MaxJacobianError(CentralJacobian(quadraticInput, h), quadraticInput,
                    static_cast<int>(std::ceil(h)), quadraticJacobian),
      0.0, 1e-13);
  }
}

// u = (x^2, 0, 0) on 0..9: at the faces the samples are clamped into the grid
// and the difference is divided by the distance actually spanned.
void TestBoundary()
{
  vtkSmartPointer<vtkImageData> input =
    MakeField(Cube(10), [](const Vec3d& x) { return Vec3d(x.x * x.x, 0.0, 0.0); });
  const auto dudx = [](vtkImageData* output, int i)
  { return JacobianAt(output, i, 4, 4)[0][0] - 1.0; };

  vtkSmartPointer<vtkImageData> unit = CentralJacobian(input, 1.0);
  DC_CHECK_NEAR(dudx(unit, 0), (1.0 - 0.0) / 1.0, 1e-14);
  DC_CHECK_NEAR(dudx(unit, 9), (81.0 - 64.0) / 1.0, 1e-14);
  DC_CHECK_NEAR(dudx(unit, 5), (36.0 - 16.0) / 2.0, 1e-14);

  // h = 1.5 at i = 0: plus at 1.5 interpolates 1 and 4 to 2.5, minus clamps to 0.
  vtkSmartPointer<vtkImageData> fractional = CentralJacobian(input, 1.5);
  DC_CHECK_NEAR(dudx(fractional, 0), 2.5 / 1.5, 1e-14);
  // i = 1: plus at 2.5 (6.5), minus at 0 (clamped from -0.5): distance 2.5.
  DC_CHECK_NEAR(dudx(fractional, 1), 6.5 / 2.5, 1e-14);
  // i = 9: plus clamps to 9 (81), minus at 7.5 (56.5).
  DC_CHECK_NEAR(dudx(fractional, 9), (81.0 - 56.5) / 1.5, 1e-14);

  // h larger than the grid: both samples clamp to the faces.
  vtkSmartPointer<vtkImageData> wide = CentralJacobian(input, 100.0);
  DC_CHECK_NEAR(dudx(wide, 3), 81.0 / 9.0, 1e-14);
}
}

/// Largest |LogDeterminant - @a truth| (ln det J) at the voxels at least
/// @a margin from every face.
double MaxLogDeterminantError(vtkImageData* output, vtkImageData* input, int margin,
  const std::function<double(int, int, int)>& truth)
{
  double worst = 0.0;
  ForEachInterior(input->GetDimensions(), margin,
    [&](int i, int j, int k)
    {
      worst = std::max(worst,
        std::abs(Value(output, vtkDeformationMeasures::LogDeterminantArrayName(), i, j, k) -
          truth(i, j, k)));
    });
  return worst;
}

vtkSmartPointer<vtkImageData> CentralLogDeterminant(vtkImageData* input, double h)
{
  return Measure(input,
    [h](vtkDeformationMeasures* measures)
    {
      measures->SetScale(h);
      measures->ComputeLogDeterminantOn();
    });
}

void TestLogDeterminantConvergence()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(24), Waves);
  const auto truth = [&](int i, int j, int k)
  { return std::log(glm::determinant(WavesJacobian(PhysicalPoint(input, i, j, k)))); };
  const int margin = 8;
  double errors[4];
  const double scales[4] = { 1.0, 2.0, 4.0, 8.0 };
  for (int index = 0; index < 4; ++index)
  {
    errors[index] =
      MaxLogDeterminantError(CentralLogDeterminant(input, scales[index]), input, margin, truth);
  }
  for (int index = 0; index + 1 < 4; ++index)
  {
    DC_CHECK_NEAR(errors[index + 1] / errors[index], 4.0, 0.5);
  }
  DC_CHECK(errors[0] < 2e-3);
}

// A source without falloff is linear, u = s r: det J = (1 + s)^3 at every
// voxel, faces included, and the stencils are exact, so ln det J is
// 3 log1p(s) to round-off (ln of the source's det J would lose s's digits
// below 1e-16 / s). A sum of primitives
// converges at second order: on a grid of half the spacing the error is a
// quarter.
void TestLogDeterminantOfSyntheticFields()
{
  using Source = vtkSyntheticDeformationSource;
  const auto analytic = [](vtkImageData* field)
  {
    return [field](int i, int j, int k)
    { return std::log(Value(field, Source::DeterminantArrayName(), i, j, k)); };
  };
  for (double strength : { 0.25, -0.2, 1e-6 })
  {
    vtkNew<Source> source;
    source->SetDimensions(9, 10, 11);
    source->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    const double center[3] = { 4.0, 4.5, 5.0 };
    source->AddPrimitive(Source::SOURCE, center, strength, 0.0, nullptr);
    source->Update();
    vtkImageData* field = source->GetOutput();
    DC_CHECK_NEAR(
      Value(field, Source::DeterminantArrayName(), 0, 0, 0), std::pow(1.0 + strength, 3.0), 1e-15);
    const double logDeterminant = 3.0 * std::log1p(strength);
    const double error = MaxLogDeterminantError(CentralLogDeterminant(field, 1.0), field, 0,
      [logDeterminant](int, int, int) { return logDeterminant; });
    DC_CHECK_NEAR(error, 0.0, 1e-14 * std::abs(logDeterminant));
  }

  // A source and an exact rotation beside it, each with a falloff, on a grid
  // and on one of half the spacing (the interior margin the same in space).
  double errors[2];
  for (int refinement = 0; refinement < 2; ++refinement)
  {
    vtkNew<Source> source;
    source->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    const int size = refinement ? 47 : 24;
    const double spacing = refinement ? 0.5 : 1.0;
    source->SetDimensions(size, size, size);
    source->SetSpacing(spacing, spacing, spacing);
    const double sourceCenter[3] = { 10.0, 11.5, 12.0 };
    const double rotationCenter[3] = { 14.0, 12.0, 11.0 };
    const double axis[3] = { 0.0, 0.3, 1.0 };
    source->AddPrimitive(Source::SOURCE, sourceCenter, 0.3, 3.0, nullptr);
    source->AddPrimitive(Source::ROTATION, rotationCenter, 0.5, 4.0, axis);
    source->Update();
    vtkImageData* field = source->GetOutput();
    errors[refinement] = MaxLogDeterminantError(
      CentralLogDeterminant(field, 1.0), field, 2 << refinement, analytic(field));
  }
  DC_CHECK_NEAR(errors[0] / errors[1], 4.0, 0.5);
}

int TestDeformationMeasuresCentralDifferences(int, char*[])
{
  TestSecondOrderConvergence();
  TestExactStencils();
  TestBoundary();
  TestLogDeterminantConvergence();
  TestLogDeterminantOfSyntheticFields();
  return deformcast_testing::Result();
}
