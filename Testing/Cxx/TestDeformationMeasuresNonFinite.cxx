// NaN and Inf components: determinant and growth are NaN, and FoldMask 1,
// exactly at the voxels whose derivative stencil reads a bad sample; every
// other voxel is untouched, and nothing aborts.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace
{
using namespace measures_testing;

const int Size = 12;

struct BadSample
{
  int Index[3];
  int Component;
  double Value;
};

vtkSmartPointer<vtkImageData> FieldWith(const std::vector<BadSample>& bad)
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(Size),
    [](const Vec3d& x) { return Vec3d(0.05 * x.y, -0.03 * x.z + 0.01 * x.x * x.x, 0.02 * x.x); });
  for (const BadSample& sample : bad)
  {
    int index[3] = { sample.Index[0], sample.Index[1], sample.Index[2] };
    input->GetPointData()->GetVectors()->SetComponent(
      input->ComputePointId(index), sample.Component, sample.Value);
  }
  return input;
}

int Clamp(int index)
{
  return std::min(std::max(index, 0), Size - 1);
}

/// Whether voxel q's stencil reads p: central differences at h = 1 sample
/// q +- 1 along each axis, clamped into the grid.
bool CentralStencilReads(const int q[3], const int p[3])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const int other1 = (axis + 1) % 3;
    const int other2 = (axis + 2) % 3;
    if (q[other1] == p[other1] && q[other2] == p[other2] &&
      (Clamp(q[axis] + 1) == p[axis] || Clamp(q[axis] - 1) == p[axis]))
    {
      return true;
    }
  }
  return false;
}

/// Gaussian derivatives at radius r read every sample of the box q +- r
/// (clamped) except q itself: each derivative skips the centre tap along its
/// own axis.
bool GaussianStencilReads(const int q[3], const int p[3], int radius)
{
  bool centre = true;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (std::abs(q[axis] - p[axis]) > radius)
    {
      return false;
    }
    centre = centre && q[axis] == p[axis];
  }
  return !centre;
}

void CheckAffected(vtkImageData* output, const std::vector<BadSample>& bad,
  const std::function<bool(const int*, const int*)>& reads)
{
  int wrong = 0;
  int affected = 0;
  for (int k = 0; k < Size; ++k)
  {
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        const int q[3] = { i, j, k };
        bool expected = false;
        for (const BadSample& sample : bad)
        {
          expected = expected || reads(q, sample.Index);
        }
        const double determinant =
          Value(output, vtkDeformationMeasures::DeterminantArrayName(), i, j, k);
        const double growth = Value(output, vtkDeformationMeasures::GrowthArrayName(), i, j, k);
        const double fold = Value(output, vtkDeformationMeasures::FoldMaskArrayName(), i, j, k);
        const bool asExpected = expected
          ? (std::isnan(determinant) && std::isnan(growth) && fold == 1.0)
          : (std::isfinite(determinant) && std::isfinite(growth) && fold == 0.0);
        wrong += asExpected ? 0 : 1;
        affected += expected ? 1 : 0;
      }
    }
  }
  DC_CHECK(wrong == 0);
  DC_CHECK(affected > 0);
}

void TestCentralDifferences()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Interior NaN, +Inf, -Inf, and one on a face (its own stencil reads it:
  // the one-sided difference there).
  const std::vector<BadSample> bad = { { { 5, 5, 5 }, 1, nan }, { { 2, 8, 3 }, 0, inf },
    { { 8, 2, 9 }, 2, -inf }, { { 0, 6, 6 }, 0, nan } };
  vtkSmartPointer<vtkImageData> input = FieldWith(bad);
  for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
  {
    vtkSmartPointer<vtkImageData> output = Measure(
      input, [&](vtkDeformationMeasures* measures) { measures->SetOutputPrecision(precision); });
    CheckAffected(output, bad, CentralStencilReads);
    DC_CHECK(std::isnan(Value(output, vtkDeformationMeasures::MagnitudeArrayName(), 5, 5, 5)));
    DC_CHECK(std::isinf(Value(output, vtkDeformationMeasures::MagnitudeArrayName(), 2, 8, 3)));
  }
  // Fractional h and float input: no crash, the bad samples still poison
  // their neighbours.
  vtkSmartPointer<vtkImageData> output =
    Measure(input, [](vtkDeformationMeasures* measures) { measures->SetScale(1.5); });
  DC_CHECK(std::isnan(Value(output, vtkDeformationMeasures::GrowthArrayName(), 4, 5, 5)));
  DC_CHECK(std::isfinite(Value(output, vtkDeformationMeasures::GrowthArrayName(), 10, 10, 1)));
}

void TestGaussian()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Far enough apart that each centre is read only by the other voxels.
  const std::vector<BadSample> bad = { { { 5, 6, 5 }, 2, nan }, { { 9, 10, 1 }, 1, inf } };
  vtkSmartPointer<vtkImageData> output = Measure(FieldWith(bad),
    [](vtkDeformationMeasures* measures)
    {
      measures->SetDerivativeMethodToGaussian();
      measures->SetSigma(0.6, 0.6, 0.6); // radius ceil(1.8) = 2
    });
  CheckAffected(
    output, bad, [](const int* q, const int* p) { return GaussianStencilReads(q, p, 2); });
  DC_CHECK(std::isfinite(Value(output, vtkDeformationMeasures::GrowthArrayName(), 5, 6, 5)));
}
}

int TestDeformationMeasuresNonFinite(int, char*[])
{
  TestCentralDifferences();
  TestGaussian();
  return deformcast_testing::Result();
}
