// Numerical stress: |J| - 1 from 1e-7 to 1e3 in float and double input
// within DeformationMath.h's documented bound (growth and the log
// determinant), det J -> 0, folds always flagged (and without a log
// determinant), displacements of 1e6 voxels, and float against double
// output.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using namespace measures_testing;

const char* const GrowthName = vtkDeformationMeasures::GrowthArrayName();
const char* const DeterminantName = vtkDeformationMeasures::DeterminantArrayName();
const char* const FoldMaskName = vtkDeformationMeasures::FoldMaskArrayName();
const char* const LogDeterminantName = vtkDeformationMeasures::LogDeterminantArrayName();

/// The largest |value - expected| of an output array over every voxel.
double WorstError(vtkImageData* output, const char* name, long double expected)
{
  double worst = 0.0;
  vtkDataArray* array = output->GetPointData()->GetArray(name);
  for (vtkIdType voxel = 0; voxel < array->GetNumberOfTuples(); ++voxel)
  {
    worst =
      std::max(worst, static_cast<double>(std::fabs(array->GetComponent(voxel, 0) - expected)));
  }
  return worst;
}

/// The expansion of det(I + A) - 1 for A = diag(a), its term sum S(A) (the
/// sum of the absolute values of its products), in long double.
struct DiagonalExpansion
{
  explicit DiagonalExpansion(const long double (&a)[3])
  {
    const long double minors = a[0] * a[1] + a[0] * a[2] + a[1] * a[2];
    const long double product = a[0] * a[1] * a[2];
    this->DeterminantMinusOne = a[0] + a[1] + a[2] + minors + product;
    this->TermSum = std::fabs(a[0]) + std::fabs(a[1]) + std::fabs(a[2]) + std::fabs(a[0] * a[1]) +
      std::fabs(a[0] * a[2]) + std::fabs(a[1] * a[2]) + std::fabs(product);
  }

  long double Growth() const
  {
    const long double d = this->DeterminantMinusOne;
    return d < 0 ? d : d / (1 + d);
  }

  long double DeterminantMinusOne;
  long double TermSum;
};

// u = diag(a) x on a 5^3 grid centred on the origin: |x| <= 2, so the input
// type rounds a itself (to a_q) and nothing else: u(2) = 2 a_q exactly, and
// every central difference, one-sided ones included, is exactly a_q. The
// filter's gradient is then exact, and only DeformationMath.h's rounding
// remains: |d - d_exact| <= 6 eps S(A) (double arithmetic), growth adds its
// division (2 eps relative) and float output its rounding (eps_float / 2).
// The log determinant turns the error of d into at most that over det J and
// adds log1p's rounding; its truth is ln(1 + a_q) summed over the axes, in
// long double. ln(1 + d) instead of log1p(d) would lose eps / |d| relative:
// 2e-9 at |J| - 1 = 1e-7, far outside the bound checked in double.
void TestExpansionBound(int inputType, int outputPrecision, double target, const double (&shape)[3])
{
  // (1 + s a)(1 + a)(1 + a / s)-like stretches: pick a so det J - 1 = target.
  double low = target > 0 ? 0.0 : -1.0 / *std::max_element(shape, shape + 3);
  double high = target > 0 ? std::cbrt(1.0 + target) : 0.0;
  const auto determinantMinusOne = [&](double a)
  {
    const long double stretch[3] = { shape[0] * a, shape[1] * a, shape[2] * a };
    return static_cast<double>(DiagonalExpansion(stretch).DeterminantMinusOne);
  };
  for (int step = 0; step < 200; ++step)
  {
    const double middle = 0.5 * (low + high);
    (determinantMinusOne(middle) < target ? low : high) = middle;
  }
  const double a = 0.5 * (low + high);

  GridSpec grid = Cube(5, -2.0);
  vtkSmartPointer<vtkImageData> input = MakeField(
    grid,
    [&](const Vec3d& x)
    { return Vec3d(shape[0] * a * x.x, shape[1] * a * x.y, shape[2] * a * x.z); },
    inputType);
  vtkSmartPointer<vtkImageData> output = Measure(input,
    [&](vtkDeformationMeasures* measures)
    {
      measures->SetOutputPrecision(outputPrecision);
      measures->ComputeLogDeterminantOn();
    });

  // The quantised slope is what the input holds at x = 1.
  vtkDataArray* u = input->GetPointData()->GetVectors();
  int one[3] = { 3, 3, 3 };
  const vtkIdType point = input->ComputePointId(one);
  const long double quantised[3] = { u->GetComponent(point, 0), u->GetComponent(point, 1),
    u->GetComponent(point, 2) };
  const DiagonalExpansion exact(quantised);

  const double eps = std::numeric_limits<double>::epsilon();
  const double outputRounding = outputPrecision == vtkAlgorithm::SINGLE_PRECISION
    ? std::numeric_limits<float>::epsilon() / 2
    : 0.0;
  const double growthBound = 6.0 * eps * static_cast<double>(exact.TermSum) +
    (2.0 * eps + outputRounding) * std::fabs(static_cast<double>(exact.Growth()));
  const double worst = WorstError(output, GrowthName, exact.Growth());
  DC_CHECK_NEAR(worst, 0.0, growthBound);

  const long double logDeterminant =
    std::log1p(quantised[0]) + std::log1p(quantised[1]) + std::log1p(quantised[2]);
  const double logBound =
    6.0 * eps * static_cast<double>(exact.TermSum / (1 + exact.DeterminantMinusOne)) +
    (2.0 * eps + outputRounding) * std::fabs(static_cast<double>(logDeterminant));
  const double worstLog = WorstError(output, LogDeterminantName, logDeterminant);
  DC_CHECK_NEAR(worstLog, 0.0, logBound);
  // Same-sign stretches: S(A) = |det J - 1|, so the bounds are relative
  // (for the log determinant as |d| / (1 + d) <= ln(1 + d)).
  if (target > 0)
  {
    DC_CHECK(
      worst <= (8.0 * eps + outputRounding) * std::fabs(static_cast<double>(exact.Growth())));
    DC_CHECK(
      worstLog <= (8.0 * eps + outputRounding) * std::fabs(static_cast<double>(logDeterminant)));
  }
}

void TestExpansionBounds()
{
  const double isotropic[3] = { 1.0, 1.0, 1.0 };
  const double anisotropic[3] = { 2.0, 1.0, 0.5 };
  for (int inputType : { VTK_FLOAT, VTK_DOUBLE })
  {
    for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
    {
      for (double target : { 1e-7, 1e-5, 1e-3, 0.1, 1.0, 10.0, 1e3, -1e-7, -1e-4, -0.5, -0.999 })
      {
        TestExpansionBound(inputType, precision, target, isotropic);
        TestExpansionBound(inputType, precision, target, anisotropic);
      }
    }
  }
}

// u_x = (epsilon - 1) x: det J = epsilon, growth = epsilon - 1, ln det J =
// ln epsilon (to the determinant's 1e-15 over epsilon); at epsilon = 0 the
// volume vanishes: a fold, with no logarithm.
void TestVanishingDeterminant()
{
  for (double epsilon : { 1e-3, 1e-8, 1e-12, 0.0 })
  {
    vtkSmartPointer<vtkImageData> output = Measure(
      MakeField(Cube(6), [&](const Vec3d& x) { return Vec3d((epsilon - 1.0) * x.x, 0.0, 0.0); }),
      [](vtkDeformationMeasures* measures) { measures->ComputeLogDeterminantOn(); });
    DC_CHECK_NEAR(Value(output, DeterminantName, 2, 3, 1), epsilon, 1e-15);
    DC_CHECK_NEAR(Value(output, GrowthName, 2, 3, 1), epsilon - 1.0, 1e-15);
    DC_CHECK_NEAR(Value(output, FoldMaskName, 2, 3, 1), epsilon > 0.0 ? 0.0 : 1.0, 0.0);
    const double logDeterminant = Value(output, LogDeterminantName, 2, 3, 1);
    if (epsilon > 0.0)
    {
      DC_CHECK_NEAR(logDeterminant, std::log(epsilon), 1e-15 / epsilon);
    }
    else
    {
      DC_CHECK(std::isnan(logDeterminant));
    }
  }
}

// det J < 0 is flagged wherever it happens, and growth still follows |J|.
void TestFolds()
{
  struct Fold
  {
    Mat3d Gradient;
    double Determinant;
  };
  const Fold folds[] = {
    { Mat3d(-2.0, 0, 0, 0, 0, 0, 0, 0, 0), -1.0 },           // mirror: |J| = 1, g = 0
    { Mat3d(-1.5, 0, 0, 0, 0, 0, 0, 0, 0), -0.5 },           // g = -0.5
    { Mat3d(-5.0, 0, 0, 0, 0, 0, 0, 0, 0), -4.0 },           // g = 0.75
    { Mat3d(-1.0 - 1e-12, 0, 0, 0, 0, 0, 0, 0, 0), -1e-12 }, // barely folded
    { Mat3d(-1, 1, 0, 1, -1, 0, 0, 0, 0), -1.0 },            // axes swapped
  };
  for (const Fold& fold : folds)
  {
    for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
    {
      vtkSmartPointer<vtkImageData> output =
        Measure(MakeField(Cube(6), [&](const Vec3d& x) { return fold.Gradient * x; }),
          [&](vtkDeformationMeasures* measures)
          {
            measures->SetOutputPrecision(precision);
            measures->ComputeLogDeterminantOn();
          });
      const double absolute = std::abs(fold.Determinant);
      const double growth = absolute < 1.0 ? absolute - 1.0 : 1.0 - 1.0 / absolute;
      double worst = 0.0;
      vtkDataArray* mask = output->GetPointData()->GetArray(FoldMaskName);
      vtkDataArray* logDeterminant = output->GetPointData()->GetArray(LogDeterminantName);
      for (vtkIdType point = 0; point < mask->GetNumberOfTuples(); ++point)
      {
        DC_CHECK(mask->GetComponent(point, 0) == 1.0);
        DC_CHECK(std::isnan(logDeterminant->GetComponent(point, 0)));
        worst = std::max(worst,
          std::abs(output->GetPointData()->GetArray(GrowthName)->GetComponent(point, 0) - growth));
      }
      DC_CHECK_NEAR(worst, 0.0, 1e-6);
    }
  }

  // A smooth field that folds where 1 + 2 cos(x / 2) < 0: flagged exactly
  // there (away from the zero crossings, where discretisation decides).
  vtkSmartPointer<vtkImageData> input =
    MakeField(Cube(24), [](const Vec3d& x) { return Vec3d(4.0 * std::sin(0.5 * x.x), 0.0, 0.0); });
  for (double h : { 1.0, 1.5 })
  {
    vtkSmartPointer<vtkImageData> output = Measure(input,
      [h](vtkDeformationMeasures* measures)
      {
        measures->SetScale(h);
        measures->ComputeLogDeterminantOn();
      });
    for (int i = 2; i < 22; ++i)
    {
      const double analytic = 1.0 + 2.0 * std::cos(0.5 * i);
      if (std::abs(analytic) > 0.3)
      {
        DC_CHECK(Value(output, FoldMaskName, i, 5, 5) == (analytic < 0.0 ? 1.0 : 0.0));
        DC_CHECK(std::isnan(Value(output, LogDeterminantName, i, 5, 5)) == (analytic < 0.0));
      }
    }
  }
}

// Displacements of a million voxels: differences of large equal values are
// exact (a translation stays volume-preserving in float and double), and in
// double a stretch on top keeps its growth to 1e6 eps.
void TestHugeDisplacements()
{
  for (int inputType : { VTK_FLOAT, VTK_DOUBLE })
  {
    vtkSmartPointer<vtkImageData> output = Measure(MakeField(
      Cube(8), [](const Vec3d&) { return Vec3d(1e6, -1e6, 5e5); }, inputType));
    DC_CHECK_NEAR(Value(output, GrowthName, 3, 4, 5), 0.0, 0.0);
    DC_CHECK_NEAR(Value(output, vtkDeformationMeasures::MagnitudeArrayName(), 3, 4, 5),
      std::sqrt(2.25e12), 1e-3);
  }
  const double a = 0.05;
  vtkSmartPointer<vtkImageData> output =
    Measure(MakeField(Cube(8), [a](const Vec3d& x) { return Vec3d(1e6, -1e6, 5e5) + a * x; }));
  const double d = std::pow(1.0 + a, 3.0) - 1.0;
  DC_CHECK_NEAR(Value(output, GrowthName, 3, 4, 5), d / (1.0 + d), 1e-8);
}

// Float output is the double output rounded once.
void TestOutputPrecision()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(10),
    [](const Vec3d& x)
    { return Vec3d(0.4 * std::sin(0.3 * x.y), 0.3 * std::cos(0.2 * x.x), 0.01 * x.x * x.z); });
  for (bool gaussian : { false, true })
  {
    vtkSmartPointer<vtkImageData> outputs[2];
    for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
    {
      outputs[precision] = Measure(input,
        [&](vtkDeformationMeasures* measures)
        {
          measures->SetOutputPrecision(precision);
          measures->ComputeJacobianOn();
          measures->ComputeLogDeterminantOn();
          if (gaussian)
          {
            measures->SetDerivativeMethodToGaussian();
          }
        });
    }
    for (const char* name :
      { GrowthName, DeterminantName, vtkDeformationMeasures::MagnitudeArrayName(),
        LogDeterminantName, vtkDeformationMeasures::JacobianArrayName() })
    {
      vtkDataArray* single =
        outputs[vtkAlgorithm::SINGLE_PRECISION]->GetPointData()->GetArray(name);
      vtkDataArray* twice = outputs[vtkAlgorithm::DOUBLE_PRECISION]->GetPointData()->GetArray(name);
      DC_CHECK(single->GetDataType() == VTK_FLOAT);
      DC_CHECK(twice->GetDataType() == VTK_DOUBLE);
      bool rounded = true;
      for (vtkIdType value = 0; value < single->GetNumberOfValues(); ++value)
      {
        const int components = single->GetNumberOfComponents();
        const double d = twice->GetComponent(value / components, value % components);
        rounded = rounded &&
          single->GetComponent(value / components, value % components) ==
            static_cast<double>(static_cast<float>(d));
      }
      DC_CHECK(rounded);
    }
    vtkDataArray* mask = outputs[0]->GetPointData()->GetArray(FoldMaskName);
    DC_CHECK(mask->GetDataType() == VTK_UNSIGNED_CHAR);
  }
}
}

int TestDeformationMeasuresPrecision(int, char*[])
{
  TestExpansionBounds();
  TestVanishingDeterminant();
  TestFolds();
  TestHugeDisplacements();
  TestOutputPrecision();
  return deformcast_testing::Result();
}
