// GPU growth under numerical stress: the Shaders/ code
// (central differences, det J - 1, growth, the fold flag, run at every
// voxel by the GLSL harness in float) against its CPU twin
// (vtkDeformationMeasures in double on the same float field), on linear
// fields u = A (x - c) + t, where central differences are exact, so every
// difference is rounding:
//   |J| - 1 from 1e-6 to 1e3 and down to -0.999; det J near 0 on both sides;
//   folds; spacing 1e4 and 1e-4, and 1e-3 x 1 x 1e3 with a shear; a large
//   translation (1e4); denormal displacements; NaN and Inf in the field.
// Tolerance on det J - 1 and on growth, per voxel:
//   1e-5 S(A) + 16 eps U / (h s) (1 + |A|)^2
// S(A) the sum of the magnitudes of the expansion's terms (DeformationMath.h:
// the formula's own bound is 6 eps S(A); the rest is the GPU's texture
// coordinates, exact only to about 1e-6 of a texel), U the largest |u| and
// s the finest spacing (trilinear weights that miss 0 or 1 by a rounding
// mix in eps U of a neighbour, divided by the difference's length h s),
// |A| the largest entry of A, eps = 2^-24; plus 4 * 2^-126 / (h s), since
// GLSL may flush subnormal floats to zero (llvmpipe does: denormal
// displacements give det J - 1 = 0 there, 3e-39 on the CPU). Fold flags agree exactly where
// |det J| >= 1e-5; with NaN or Inf in the field, every voxel the CPU flags
// is flagged on the GPU too (folds are never hidden; the GPU flags more,
// 44 voxels here, since trilinear filtering spreads a NaN texel to every
// sample that touches it, even with weight 0), and where neither flags,
// growth agrees.
#include "DeformCastGlslHarness.h"
#include "DeformCastTesting.h"
#include "DeformationMath.h"
#include "vtkDeformationMeasures.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 9;
constexpr double FloatEpsilon = 1.0 / 16777216.0;
constexpr double SmallestNormalFloat = 1.1754943508222875e-38;

struct StressCase
{
  std::string Name;
  glm::dmat3 A; // column-major, A[k] = du/dx_k
  glm::dvec3 Translation{ 0.0 };
  glm::dvec3 Spacing{ 1.0 };
  /// Voxels set to NaN and +Inf.
  bool NonFinite = false;
};

vtkSmartPointer<vtkImageData> MakeField(const StressCase& c)
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(Size, Size, Size);
  field->SetSpacing(c.Spacing.x, c.Spacing.y, c.Spacing.z);
  vtkNew<vtkFloatArray> u;
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(field->GetNumberOfPoints());
  const glm::dvec3 centre = 0.5 * (Size - 1) * c.Spacing;
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id)
  {
    double x[3];
    field->GetPoint(id, x);
    const glm::dvec3 value = c.A * (glm::dvec3(x[0], x[1], x[2]) - centre) + c.Translation;
    u->SetTuple3(id, value.x, value.y, value.z);
  }
  if (c.NonFinite)
  {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    u->SetTuple3(field->ComputePointId(std::array<int, 3>{ 4, 4, 4 }.data()), nan, 0.0, 0.0);
    u->SetTuple3(field->ComputePointId(std::array<int, 3>{ 1, 1, 6 }.data()), 0.0, inf, 0.0);
  }
  field->GetPointData()->SetVectors(u);
  return field;
}

/// Sum of the magnitudes of det(I + A) - 1's terms: tr, minors, det.
double TermMagnitudes(const glm::dmat3& a)
{
  double sum = std::abs(a[0][0]) + std::abs(a[1][1]) + std::abs(a[2][2]);
  const int pairs[3][2] = { { 0, 1 }, { 0, 2 }, { 1, 2 } };
  for (const auto& p : pairs)
  {
    sum += std::abs(a[p[0]][p[0]] * a[p[1]][p[1]]) + std::abs(a[p[1]][p[0]] * a[p[0]][p[1]]);
  }
  const int permutations[6][3] = { { 0, 1, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 0, 2, 1 }, { 2, 1, 0 },
    { 1, 0, 2 } };
  for (const auto& p : permutations)
  {
    sum += std::abs(a[0][p[0]] * a[1][p[1]] * a[2][p[2]]);
  }
  return sum;
}

glm::dmat3 Diagonal(double x, double y, double z)
{
  glm::dmat3 a(0.0);
  a[0][0] = x;
  a[1][1] = y;
  a[2][2] = z;
  return a;
}

std::vector<StressCase> Cases()
{
  std::vector<StressCase> cases;
  // Isotropic stretches and shrinks with |J| - 1 = t exactly: (1 + a)^3 = 1 + t.
  for (double t :
    { 1e-6, -1e-6, 1e-4, -1e-4, 1e-2, -1e-2, 0.5, -0.5, 1.0, 10.0, 100.0, 1e3, -0.9, -0.999 })
  {
    const double a = std::cbrt(1.0 + t) - 1.0;
    cases.push_back({ "|J|-1 = " + std::to_string(t), Diagonal(a, a, a) });
  }
  // det J = s along one axis: near zero from both sides, and a plain fold.
  for (double s : { 1e-3, 1e-5, -1e-5, -1e-3, -1.0 })
  {
    cases.push_back({ "det J = " + std::to_string(s), Diagonal(s - 1.0, 0.0, 0.0) });
  }
  cases.push_back({ "spacing 1e4", Diagonal(0.2, 0.2, 0.2), glm::dvec3(0.0), glm::dvec3(1e4) });
  cases.push_back({ "spacing 1e-4", Diagonal(0.2, 0.2, 0.2), glm::dvec3(0.0), glm::dvec3(1e-4) });
  glm::dmat3 shear = Diagonal(0.1, -0.1, 0.05);
  shear[1][0] = 0.05;
  shear[2][1] = 0.02;
  shear[0][2] = 0.03;
  cases.push_back(
    { "spacing 1e-3 x 1 x 1e3, shear", shear, glm::dvec3(0.0), glm::dvec3(1e-3, 1.0, 1e3) });
  cases.push_back(
    { "translation 1e4", Diagonal(0.1, 0.1, 0.1), glm::dvec3(1e4, -1e4, 5e3), glm::dvec3(1.0) });
  cases.push_back({ "denormal displacements", Diagonal(1e-39, 1e-39, 1e-39) });
  cases.push_back(
    { "NaN and Inf voxels", Diagonal(0.1, 0.1, 0.1), glm::dvec3(0.0), glm::dvec3(1.0), true });
  return cases;
}
}

int TestGLSLStress(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestGLSLStress HARNESS KERNEL WORKDIR\n";
    return 1;
  }
  const double scale = 1.0;
  for (const StressCase& c : Cases())
  {
    vtkSmartPointer<vtkImageData> field = MakeField(c);
    std::vector<float> gpu;
    DC_CHECK(RunGlslHarness(argv[1], argv[2], argv[3], "stress", field, scale, gpu));
    vtkSmartPointer<vtkImageData> reference = CpuReferenceMeasures(field, scale);
    vtkPointData* measures = reference->GetPointData();
    vtkDataArray* growth = measures->GetArray(vtkDeformationMeasures::GrowthArrayName());
    vtkDataArray* determinant = measures->GetArray(vtkDeformationMeasures::DeterminantArrayName());
    vtkDataArray* folds = measures->GetArray(vtkDeformationMeasures::FoldMaskArrayName());

    double largestU = 0.0, largestA = 0.0;
    vtkDataArray* u = field->GetPointData()->GetVectors();
    for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
    {
      const double* value = u->GetTuple3(i);
      const double length =
        std::sqrt(value[0] * value[0] + value[1] * value[1] + value[2] * value[2]);
      largestU = std::isfinite(length) ? std::max(largestU, length) : largestU;
    }
    for (int k = 0; k < 3; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        largestA = std::max(largestA, std::abs(c.A[j][k]));
      }
    }
    const double finest = std::min(c.Spacing.x, std::min(c.Spacing.y, c.Spacing.z));
    const double tolerance = 1e-5 * TermMagnitudes(c.A) +
      16.0 * FloatEpsilon * largestU / (scale * finest) * (1.0 + largestA) * (1.0 + largestA) +
      4.0 * SmallestNormalFloat / (scale * finest);

    double worst = 0.0;
    int foldMismatches = 0, gpuOnlyFolds = 0;
    const double analyticDeterminant = 1.0 + deformcast::determinantMinusOne(c.A);
    for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
    {
      const float* sample = &gpu[4 * i];
      const bool cpuFolded = folds->GetComponent(i, 0) != 0.0;
      const bool gpuFolded = sample[2] != 0.0f;
      if (c.NonFinite)
      {
        foldMismatches += cpuFolded && !gpuFolded;
        gpuOnlyFolds += gpuFolded && !cpuFolded;
      }
      else if (std::abs(analyticDeterminant) >= 1e-5)
      {
        foldMismatches += cpuFolded != gpuFolded;
      }
      const double d = determinant->GetComponent(i, 0) - 1.0;
      if ((c.NonFinite && (cpuFolded || gpuFolded)) || !std::isfinite(d))
      {
        continue;
      }
      const double error =
        std::max(std::abs(sample[1] - d), std::abs(sample[0] - growth->GetComponent(i, 0)));
      worst = std::max(worst, std::isfinite(error) ? error : std::numeric_limits<double>::max());
    }
    std::cout << c.Name << ": det J = " << analyticDeterminant << ", worst " << worst
              << " (tolerance " << tolerance << "), fold mismatches " << foldMismatches
              << (c.NonFinite ? ", flagged on the GPU only " + std::to_string(gpuOnlyFolds) : "")
              << "\n";
    DC_CHECK(worst <= tolerance);
    DC_CHECK(foldMismatches == 0);
  }
  return deformcast_testing::Result();
}
