// Invariants of the measures on analytic fields: a translation changes no
// volume; growth is antisymmetric between a field and its inverse; an exact
// rotation keeps det J = 1 (to a discretisation error that converges at
// second order), a linearised one has det J = 1 + |w|^2; ReverseSemantics
// negates growth and nothing else.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include "vtkDataArray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
using namespace measures_testing;

const char* const GrowthName = vtkDeformationMeasures::GrowthArrayName();
const char* const DeterminantName = vtkDeformationMeasures::DeterminantArrayName();

const auto Gaussian = [](vtkDeformationMeasures* measures)
{
  measures->SetDerivativeMethodToGaussian();
  measures->SetSigma(1.5, 1.0, 2.0);
};
const auto Central = [](vtkDeformationMeasures*) {};

double MaxAbs(vtkImageData* image, const char* name, double offset = 0.0)
{
  vtkDataArray* array = image->GetPointData()->GetArray(name);
  double worst = 0.0;
  for (vtkIdType point = 0; point < array->GetNumberOfTuples(); ++point)
  {
    worst = std::max(worst, std::abs(array->GetComponent(point, 0) - offset));
  }
  return worst;
}

void TestTranslation()
{
  vtkSmartPointer<vtkImageData> input =
    MakeField(Cube(12), [](const Vec3d&) { return Vec3d(3.25, -1.5, 7.0); });
  for (const auto& method : { std::function<void(vtkDeformationMeasures*)>(Central),
         std::function<void(vtkDeformationMeasures*)>(Gaussian) })
  {
    vtkSmartPointer<vtkImageData> output = Measure(input, method);
    DC_CHECK_NEAR(MaxAbs(output, GrowthName), 0.0, 0.0);
    DC_CHECK_NEAR(MaxAbs(output, DeterminantName, 1.0), 0.0, 0.0);
    DC_CHECK_NEAR(MaxAbs(output, vtkDeformationMeasures::FoldMaskArrayName()), 0.0, 0.0);
  }
}

// u = A r and u' = (inverse(I + A) - I) r have J' = inverse(J), so
// det J' = 1 / det J and g' = -g, at every voxel (linear fields: exact
// derivatives, faces included).
void TestInversePairs()
{
  const Vec3d center(5.5, 5.5, 5.5);
  const Mat3d stretches[] = { Mat3d(0.3), Mat3d(-0.4),
    Mat3d(0.2, 0.05, -0.1, -0.15, -0.3, 0.08, 0.12, 0.02, 0.45) };
  for (const Mat3d& a : stretches)
  {
    const Mat3d inverseMinusIdentity = glm::inverse(Mat3d(1.0) + a) - Mat3d(1.0);
    vtkSmartPointer<vtkImageData> forward =
      Measure(MakeField(Cube(12), [&](const Vec3d& x) { return a * (x - center); }));
    vtkSmartPointer<vtkImageData> backward = Measure(
      MakeField(Cube(12), [&](const Vec3d& x) { return inverseMinusIdentity * (x - center); }));
    vtkDataArray* g = forward->GetPointData()->GetArray(GrowthName);
    vtkDataArray* gInverse = backward->GetPointData()->GetArray(GrowthName);
    double worst = 0.0;
    for (vtkIdType point = 0; point < g->GetNumberOfTuples(); ++point)
    {
      worst =
        std::max(worst, std::abs(g->GetComponent(point, 0) + gInverse->GetComponent(point, 0)));
    }
    DC_CHECK_NEAR(worst, 0.0, 1e-14);
    DC_CHECK_NEAR(
      Value(forward, DeterminantName, 3, 4, 5) * Value(backward, DeterminantName, 3, 4, 5), 1.0,
      1e-14);
    DC_CHECK(std::abs(Value(forward, GrowthName, 3, 4, 5)) > 0.1);
  }
}

/// Rodrigues: cos t I + sin t [a]x + (1 - cos t) a a^T, for a unit axis a.
Mat3d Rotation(const Vec3d& axis, double angle)
{
  const Mat3d cross(0.0, axis.z, -axis.y, -axis.z, 0.0, axis.x, axis.y, -axis.x, 0.0);
  return std::cos(angle) * Mat3d(1.0) + std::sin(angle) * cross +
    (1.0 - std::cos(angle)) * glm::outerProduct(axis, axis);
}

// Rigid: a linear field, so central differences are exact and only the
// cancellation in det J - 1 remains: below 6 eps S(A) (DeformationMath.h),
// S(A) <= 3 |A| + 3 |A|^2 + |A|^3 with |A| <= 2 here.
void TestRigidRotation()
{
  const Vec3d center(6.0, 6.0, 6.0);
  const Mat3d rotation = Rotation(glm::normalize(Vec3d(1.0, 2.0, 3.0)), 0.9);
  vtkSmartPointer<vtkImageData> output = Measure(
    MakeField(Cube(13), [&](const Vec3d& x) { return rotation * (x - center) - (x - center); }));
  const double eps = std::numeric_limits<double>::epsilon();
  const double bound = 6.0 * eps * (3.0 * 2.0 + 3.0 * 4.0 + 8.0);
  DC_CHECK_NEAR(MaxAbs(output, DeterminantName, 1.0), 0.0, bound);
  DC_CHECK_NEAR(MaxAbs(output, GrowthName), 0.0, bound);
}

// A swirl about z, angle a exp(-rho^2 / (2 R^2)) falling off with the distance
// rho from the axis: volume-preserving (det J = 1 exactly), but not linear,
// so central differences carry an O(h^2) error: small at h = 1, and four
// times larger at h = 2.
void TestSwirl()
{
  const Vec3d center(15.5, 15.5, 15.5);
  const auto swirl = [&](const Vec3d& x)
  {
    const Vec3d r = x - center;
    const double angle = 0.8 * std::exp(-(r.x * r.x + r.y * r.y) / (2.0 * 8.0 * 8.0));
    return Rotation(Vec3d(0.0, 0.0, 1.0), angle) * r - r;
  };
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(32), swirl);
  const auto interiorError = [&](double h)
  {
    vtkSmartPointer<vtkImageData> output =
      Measure(input, [h](vtkDeformationMeasures* measures) { measures->SetScale(h); });
    double worst = 0.0;
    ForEachInterior(input->GetDimensions(), 2,
      [&](int i, int j, int k)
      { worst = std::max(worst, std::abs(Value(output, DeterminantName, i, j, k) - 1.0)); });
    return worst;
  };
  const double errorUnit = interiorError(1.0);
  const double errorDouble = interiorError(2.0);
  DC_CHECK(errorUnit < 5e-3);
  DC_CHECK_NEAR(errorDouble / errorUnit, 4.0, 0.4);
}

// u = w x r: J = I + [w]x, det J = 1 + |w|^2 (not 1: the linearisation of a
// rotation is not volume-preserving).
void TestLinearisedRotation()
{
  const Vec3d w(0.1, -0.2, 0.3);
  const Vec3d center(5.0, 6.0, 7.0);
  vtkSmartPointer<vtkImageData> output =
    Measure(MakeField(Cube(12), [&](const Vec3d& x) { return glm::cross(w, x - center); }));
  DC_CHECK_NEAR(MaxAbs(output, DeterminantName, 1.0 + glm::dot(w, w)), 0.0, 1e-15);
  DC_CHECK_NEAR(Value(output, GrowthName, 2, 3, 4), 1.0 - 1.0 / (1.0 + glm::dot(w, w)), 1e-15);
}

void TestReverseSemantics()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(12),
    [](const Vec3d& x)
    { return Vec3d(0.3 * std::sin(0.4 * x.y), 0.02 * x.x * x.y, -0.25 * std::cos(0.3 * x.z)); });
  for (const auto& method : { std::function<void(vtkDeformationMeasures*)>(Central),
         std::function<void(vtkDeformationMeasures*)>(Gaussian) })
  {
    vtkSmartPointer<vtkImageData> forward = Measure(input, method);
    vtkSmartPointer<vtkImageData> reverse = Measure(input,
      [&](vtkDeformationMeasures* measures)
      {
        method(measures);
        measures->ReverseSemanticsOn();
      });
    double growthMismatch = 0.0;
    double determinantMismatch = 0.0;
    for (vtkIdType point = 0; point < input->GetNumberOfPoints(); ++point)
    {
      const auto at = [point](vtkImageData* image, const char* name)
      { return image->GetPointData()->GetArray(name)->GetComponent(point, 0); };
      growthMismatch =
        std::max(growthMismatch, std::abs(at(forward, GrowthName) + at(reverse, GrowthName)));
      determinantMismatch = std::max(
        determinantMismatch, std::abs(at(forward, DeterminantName) - at(reverse, DeterminantName)));
    }
    DC_CHECK_NEAR(growthMismatch, 0.0, 0.0);
    DC_CHECK_NEAR(determinantMismatch, 0.0, 0.0);
    DC_CHECK(MaxAbs(forward, GrowthName) > 0.01);
  }
}
}

int TestDeformationMeasuresInvariants(int, char*[])
{
  TestTranslation();
  TestInversePairs();
  TestRigidRotation();
  TestSwirl();
  TestLinearisedRotation();
  TestReverseSemantics();
  return deformcast_testing::Result();
}
