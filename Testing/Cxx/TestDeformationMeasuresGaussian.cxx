// Gaussian derivatives against the analytic derivative of the smoothed field:
// a plane wave sin(w . x) smoothed by a separable Gaussian is the same wave
// times prod_a exp(-w_a^2 sigma_a^2 / 2). Isotropic and anisotropic sigma,
// sigma 0 along an axis (central differences there), and the kernels'
// normalisation (constant and linear fields exact, edges replicated).
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using namespace measures_testing;

const Vec3d WaveVectors[3] = { Vec3d(0.3, 0.15, -0.2), Vec3d(-0.12, 0.35, 0.18),
  Vec3d(0.22, -0.18, 0.28) };
const double Phases[3] = { 0.3, -0.2, 1.1 };
const double Amplitude = 0.4;

Vec3d Waves(const Vec3d& x)
{
  Vec3d u;
  for (int component = 0; component < 3; ++component)
  {
    u[component] = Amplitude * std::sin(glm::dot(WaveVectors[component], x) + Phases[component]);
  }
  return u;
}

/// I + grad (G_sigma * u); an axis with sigma 0 is not smoothed and its
/// derivative is the central difference at h = 1 (sin(w) instead of w).
Mat3d SmoothedWavesJacobian(const Vec3d& x, const double sigma[3])
{
  Mat3d jacobian(1.0);
  for (int component = 0; component < 3; ++component)
  {
    const Vec3d& w = WaveVectors[component];
    double attenuation = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      attenuation *= std::exp(-0.5 * w[axis] * w[axis] * sigma[axis] * sigma[axis]);
    }
    const double slope = Amplitude * attenuation * std::cos(glm::dot(w, x) + Phases[component]);
    for (int axis = 0; axis < 3; ++axis)
    {
      const double frequency = sigma[axis] == 0.0 ? std::sin(w[axis]) : w[axis];
      jacobian[axis][component] += slope * frequency;
    }
  }
  return jacobian;
}

vtkSmartPointer<vtkImageData> GaussianJacobian(
  vtkImageData* input, const double sigma[3], double radiusFactor = 3.0)
{
  return Measure(input,
    [&](vtkDeformationMeasures* measures)
    {
      measures->SetDerivativeMethodToGaussian();
      measures->SetSigma(sigma[0], sigma[1], sigma[2]);
      measures->SetKernelRadiusFactor(radiusFactor);
      measures->ComputeJacobianOn();
    });
}

// Largest derivative of the unsmoothed waves: the scale of the errors.
const double Slope = Amplitude * 0.35;

void TestAgainstSmoothedWaves()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(32), Waves);
  const double sigmas[][3] = { { 1.0, 1.0, 1.0 }, { 2.0, 2.0, 2.0 }, { 2.0, 1.0, 1.5 },
    { 1.25, 2.0, 0.0 }, { 0.0, 0.0, 1.5 } };
  for (const auto& sigma : sigmas)
  {
    const auto truth = [&](const Vec3d& x) { return SmoothedWavesJacobian(x, sigma); };
    const int margin =
      static_cast<int>(std::ceil(6.0 * std::max({ sigma[0], sigma[1], sigma[2] })));
    // Truncation at 6 sigma leaves only the sampling of the Gaussian
    // (aliasing ~ exp(-2 pi^2 sigma^2), negligible for sigma >= 1).
    DC_CHECK_NEAR(MaxJacobianError(GaussianJacobian(input, sigma, 6.0), input, margin, truth), 0.0,
      1e-6 * Slope);
    // The default truncation at 3 sigma drops 0.3% of the Gaussian's mass and
    // 2.9% of its derivative's first moment: renormalised away for linear
    // fields, not entirely for waves (about 0.8% of the slope here).
    DC_CHECK_NEAR(
      MaxJacobianError(GaussianJacobian(input, sigma), input, margin, truth), 0.0, 1.5e-2 * Slope);
  }
}

// Sigma 0 everywhere is central differences at h = 1, boundaries included:
// the general stencils (DeformationCentralDifferences) against the h = 1
// fast path (DeformationUnitScaleDifferences), which divides by the distance
// spanned through the physical-to-index map instead, bit for bit, in every
// output, on a cube and on rotated anisotropic grids two and three voxels
// thick along some axes (where every voxel is on a face).
void TestZeroSigmaIsCentralDifference()
{
  GridSpec thin;
  const int sizes[2][3] = { { 2, 7, 5 }, { 9, 3, 2 } };
  const double spacing[3] = { 0.7, 1.3, 2.1 };
  const double direction[9] = { 0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6 };
  std::copy(spacing, spacing + 3, thin.Spacing);
  std::copy(direction, direction + 9, thin.Direction);
  std::vector<GridSpec> grids = { Cube(10) };
  for (const auto& size : sizes)
  {
    std::copy(size, size + 3, thin.Size);
    grids.push_back(thin);
  }
  const double zero[3] = { 0.0, 0.0, 0.0 };
  for (const GridSpec& grid : grids)
  {
    for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
    {
      vtkSmartPointer<vtkImageData> input = MakeField(grid, Waves);
      const auto withPrecision = [precision](vtkDeformationMeasures* measures)
      {
        measures->SetOutputPrecision(precision);
        measures->ComputeJacobianOn();
      };
      vtkSmartPointer<vtkImageData> gaussian = Measure(input,
        [&](vtkDeformationMeasures* measures)
        {
          withPrecision(measures);
          measures->SetDerivativeMethodToGaussian();
          measures->SetSigma(zero[0], zero[1], zero[2]);
        });
      vtkSmartPointer<vtkImageData> central = Measure(input, withPrecision);
      for (const char* name :
        { vtkDeformationMeasures::JacobianArrayName(),
          vtkDeformationMeasures::DeterminantArrayName(), vtkDeformationMeasures::GrowthArrayName(),
          vtkDeformationMeasures::MagnitudeArrayName(),
          vtkDeformationMeasures::FoldMaskArrayName() })
      {
        vtkDataArray* a = gaussian->GetPointData()->GetArray(name);
        vtkDataArray* b = central->GetPointData()->GetArray(name);
        const int components = a->GetNumberOfComponents();
        double worst = 0.0;
        for (vtkIdType value = 0; value < a->GetNumberOfValues(); ++value)
        {
          worst = std::max(worst,
            std::abs(a->GetComponent(value / components, value % components) -
              b->GetComponent(value / components, value % components)));
        }
        DC_CHECK_NEAR(worst, 0.0, 0.0);
      }
    }
  }
}

// The Gaussian sums to 1 and its derivative has first moment -1: constants
// have zero derivative everywhere (edges replicated), linear fields their
// exact one wherever the kernel fits.
void TestNormalisation()
{
  const double sigma[3] = { 1.5, 0.7, 2.0 };
  const Mat3d gradient(0.2, -0.1, 0.05, 0.3, -0.25, 0.15, -0.05, 0.1, 0.4);
  vtkSmartPointer<vtkImageData> constant =
    MakeField(Cube(14), [](const Vec3d&) { return Vec3d(3.0, -1.0, 2.5); });
  vtkSmartPointer<vtkImageData> linear =
    MakeField(Cube(14), [&](const Vec3d& x) { return gradient * x; });
  const auto identity = [](const Vec3d&) { return Mat3d(1.0); };
  const auto linearTruth = [&](const Vec3d&) { return Mat3d(1.0) + gradient; };
  DC_CHECK_NEAR(
    MaxJacobianError(GaussianJacobian(constant, sigma), constant, 0, identity), 0.0, 0.0);
  DC_CHECK_NEAR(
    MaxJacobianError(GaussianJacobian(linear, sigma), linear, 6, linearTruth), 0.0, 1e-13);
}
}

int TestDeformationMeasuresGaussian(int, char*[])
{
  TestAgainstSmoothedWaves();
  TestZeroSigmaIsCentralDifference();
  TestNormalisation();
  return deformcast_testing::Result();
}
