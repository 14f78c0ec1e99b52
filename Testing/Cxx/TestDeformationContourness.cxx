// Contourness (paper eq. 2 as SPEC reads it) of s = |x - c|^2 on a tilted,
// anisotropic grid: central differences of a quadratic are exact inside the
// grid, so the filter must match the closed form there, for a perspective
// and a parallel camera and for several sharpnesses. The CPU function
// matches hand-computed values, and bad input fails without crashing.
#include "DeformCastTesting.h"
#include "DeformationMath.h"
#include "vtkDeformationContourness.h"
#include "vtkDeformationMessageCapture.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace
{
using Vec = std::array<double, 3>;

const Vec SphereCenter = { 1.0, -0.5, 2.0 };
const double Direction[9] = { 0.8, -0.6, 0, 0.6, 0.8, 0, 0, 0, 1 }; // 36.87 degrees about z

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec Minus(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Vec Position(vtkImageData* image, const int index[3])
{
  Vec x;
  for (int row = 0; row < 3; ++row)
  {
    x[row] = image->GetOrigin()[row];
    for (int column = 0; column < 3; ++column)
    {
      x[row] += Direction[3 * row + column] * image->GetSpacing()[column] * index[column];
    }
  }
  return x;
}

/// s = |x - c|^2 in short integers scaled by 10, to exercise a non-float type.
vtkSmartPointer<vtkImageData> MakeSphere()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(13, 11, 9);
  image->SetSpacing(0.5, 0.75, 1.0);
  image->SetOrigin(-2.0, -3.0, -2.0);
  image->SetDirectionMatrix(Direction);
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("sphere");
  scalars->SetNumberOfTuples(image->GetNumberOfPoints());
  int index[3];
  for (index[2] = 0; index[2] < 9; ++index[2])
  {
    for (index[1] = 0; index[1] < 11; ++index[1])
    {
      for (index[0] = 0; index[0] < 13; ++index[0])
      {
        const Vec r = Minus(Position(image, index), SphereCenter);
        scalars->SetValue(image->ComputePointId(index), Dot(r, r));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

/// c from the closed form at an interior grid point, e from @a towardsCamera.
double ExpectedContourness(const Vec& x, const double range[2], double kappa,
  const std::function<Vec(const Vec&)>& towardsCamera)
{
  const Vec r = Minus(x, SphereCenter);
  const double scale = 1.0 / (range[1] - range[0]);
  const double sNormalised = (Dot(r, r) - range[0]) * scale;
  const double gradientLength = 2.0 * std::sqrt(Dot(r, r)) * scale;
  if (gradientLength == 0.0)
  {
    return 0.0;
  }
  const Vec e = towardsCamera(x);
  const double alignment = std::abs(Dot(r, e)) / std::sqrt(Dot(r, r) * Dot(e, e));
  return sNormalised * gradientLength * std::pow(1.0 - std::min(1.0, alignment), kappa);
}

/// Compares the filter with the closed form at every interior point.
void CheckInterior(vtkDeformationContourness* filter, vtkImageData* input,
  const std::function<Vec(const Vec&)>& towardsCamera)
{
  filter->SetInputData(input);
  filter->Update();
  vtkDataArray* contourness = filter->GetOutput()->GetPointData()->GetArray(
    vtkDeformationContourness::ContournessArrayName());
  DC_CHECK(contourness && contourness->GetDataType() == VTK_FLOAT);
  if (!contourness)
  {
    return;
  }
  double range[2];
  input->GetPointData()->GetScalars()->GetRange(range);
  int dimensions[3];
  input->GetDimensions(dimensions);
  int index[3];
  double largest = 0.0;
  for (index[2] = 1; index[2] < dimensions[2] - 1; ++index[2])
  {
    for (index[1] = 1; index[1] < dimensions[1] - 1; ++index[1])
    {
      for (index[0] = 1; index[0] < dimensions[0] - 1; ++index[0])
      {
        const double expected =
          ExpectedContourness(Position(input, index), range, filter->GetSharpness(), towardsCamera);
        const double actual = contourness->GetComponent(input->ComputePointId(index), 0);
        DC_CHECK_NEAR(actual, expected, 1e-6 * (1.0 + expected));
        largest = std::max(largest, expected);
      }
    }
  }
  DC_CHECK(largest > 0.05); // the comparison is not between zeros
}

void TestPerspectiveAndParallel()
{
  vtkSmartPointer<vtkImageData> sphere = MakeSphere();
  vtkNew<vtkDeformationContourness> filter;
  const Vec camera = { 3.0, 20.0, -4.0 };
  filter->SetCameraPosition(camera.data());
  for (double kappa : { 1.0, 2.5, 8.0 })
  {
    filter->SetSharpness(kappa);
    CheckInterior(filter, sphere, [&](const Vec& x) { return Minus(camera, x); });
  }
  const Vec view = { 0.0, -2.0, 1.0 };
  filter->ParallelProjectionOn();
  filter->SetViewDirection(view.data());
  filter->SetSharpness(3.0);
  CheckInterior(filter, sphere, [&](const Vec&) { return Vec{ -view[0], -view[1], -view[2] }; });
  filter->SetSharpness(0.5);
  DC_CHECK(filter->GetSharpness() == 1.0);
}

/// The same volume in short integers (any numeric type) and a larger kappa
/// thins the contours: c(kappa) = c(1) (1 - |n . e|)^(kappa - 1) <= c(1).
void TestSharpnessAndTypes()
{
  vtkSmartPointer<vtkImageData> sphere = MakeSphere();
  vtkNew<vtkShortArray> shorts;
  shorts->SetName("short sphere");
  vtkDataArray* doubles = sphere->GetPointData()->GetScalars();
  shorts->SetNumberOfTuples(doubles->GetNumberOfTuples());
  for (vtkIdType id = 0; id < doubles->GetNumberOfTuples(); ++id)
  {
    shorts->SetValue(id, static_cast<short>(std::lround(doubles->GetComponent(id, 0))));
  }
  vtkNew<vtkImageData> shortImage;
  shortImage->ShallowCopy(sphere);
  shortImage->GetPointData()->SetScalars(shorts);

  vtkNew<vtkDeformationContourness> broad;
  broad->SetInputData(shortImage);
  broad->ParallelProjectionOn();
  broad->Update();
  vtkNew<vtkDeformationContourness> sharp;
  sharp->SetInputData(shortImage);
  sharp->ParallelProjectionOn();
  sharp->SetSharpness(6.0);
  sharp->Update();
  vtkDataArray* broadValues = broad->GetOutput()->GetPointData()->GetArray("Contourness");
  vtkDataArray* sharpValues = sharp->GetOutput()->GetPointData()->GetArray("Contourness");
  double broadSum = 0.0, sharpSum = 0.0;
  for (vtkIdType id = 0; id < broadValues->GetNumberOfTuples(); ++id)
  {
    DC_CHECK(sharpValues->GetComponent(id, 0) <= broadValues->GetComponent(id, 0) + 1e-7);
    broadSum += broadValues->GetComponent(id, 0);
    sharpSum += sharpValues->GetComponent(id, 0);
  }
  DC_CHECK(sharpSum < 0.5 * broadSum);
  DC_CHECK(broad->GetOutput()->GetPointData()->GetScalars() == shorts.Get());
}

/// Zero gradient, zero contourness: a constant volume, and the sphere's centre.
void TestZeroGradient()
{
  vtkNew<vtkImageData> constant;
  constant->SetDimensions(4, 4, 4);
  constant->AllocateScalars(VTK_FLOAT, 1);
  constant->GetPointData()->GetScalars()->Fill(7.0);
  vtkNew<vtkDeformationContourness> filter;
  filter->SetInputData(constant);
  filter->Update();
  double range[2];
  filter->GetOutput()->GetPointData()->GetArray("Contourness")->GetRange(range);
  DC_CHECK(range[0] == 0.0 && range[1] == 0.0);

  const deformcast::Vec3<double> e(0.0, 0.0, 1.0);
  DC_CHECK(deformcast::contourness(0.5, deformcast::Vec3<double>(0.0), e, 2.0) == 0.0);
  DC_CHECK(deformcast::contourness(0.5, deformcast::Vec3<double>(std::nan("")), e, 2.0) == 0.0);
}

/// The CPU function against values computed by hand.
void TestFunction()
{
  using V = deformcast::Vec3<double>;
  // |grad s| = 5, n = (0.6, 0.8, 0).
  const V gradient(3.0, 4.0, 0.0);
  DC_CHECK_NEAR(deformcast::contourness(0.4, gradient, V(0, 0, 1), 1.0), 0.4 * 5.0, 1e-15);
  DC_CHECK_NEAR(deformcast::contourness(0.4, gradient, V(0.6, 0.8, 0), 3.0), 0.0, 1e-15);
  DC_CHECK_NEAR(deformcast::contourness(0.4, gradient, V(-0.6, -0.8, 0), 3.0), 0.0, 1e-15);
  // |n . e| = 0.96: (1 - 0.96)^2 = 0.0016.
  DC_CHECK_NEAR(deformcast::contourness(0.4, gradient, V(0.8, 0.6, 0), 2.0), 2.0 * 0.0016, 1e-15);
  DC_CHECK_NEAR(deformcast::contourness(0.4f, deformcast::Vec3<float>(3.0f, 4.0f, 0.0f),
                  deformcast::Vec3<float>(0.8f, 0.6f, 0.0f), 2.0f),
    2.0 * 0.0016, 1e-6);

  const V towards = deformcast::directionTowardsCamera(V(1, 2, 3), V(1, 2, 7));
  DC_CHECK(towards == V(0, 0, 1));
  DC_CHECK(deformcast::directionTowardsCamera(V(1, 2, 3), V(1, 2, 3)) == V(0.0));
}

/// The filter computes the same numbers as the function it is built on.
void TestFilterMatchesFunction()
{
  vtkSmartPointer<vtkImageData> sphere = MakeSphere();
  vtkNew<vtkDeformationContourness> filter;
  const double camera[3] = { -6.0, 1.0, 9.0 };
  filter->SetCameraPosition(camera);
  filter->SetSharpness(2.0);
  filter->SetInputData(sphere);
  filter->Update();
  vtkDataArray* contourness = filter->GetOutput()->GetPointData()->GetArray("Contourness");
  double range[2];
  sphere->GetPointData()->GetScalars()->GetRange(range);
  const double scale = 1.0 / (range[1] - range[0]);
  int index[3] = { 4, 7, 3 };
  const Vec x = Position(sphere, index);
  const Vec r = Minus(x, SphereCenter);
  using V = deformcast::Vec3<double>;
  const V position(x[0], x[1], x[2]);
  const double expected = deformcast::contourness((Dot(r, r) - range[0]) * scale,
    V(2.0 * r[0], 2.0 * r[1], 2.0 * r[2]) * scale,
    deformcast::directionTowardsCamera(position, V(camera[0], camera[1], camera[2])), 2.0);
  DC_CHECK_NEAR(contourness->GetComponent(sphere->ComputePointId(index), 0), expected, 1e-6);
}

/// Runs the filter on bad input: the request fails with an error, nothing crashes.
void CheckRejected(vtkImageData* input, const char* expectedWords, bool parallelWithoutView = false)
{
  vtkNew<vtkDeformationContourness> filter;
  filter->SetInputData(input);
  if (parallelWithoutView)
  {
    filter->ParallelProjectionOn();
    filter->SetViewDirection(0.0, 0.0, 0.0);
  }
  vtkDeformationMessageCapture capture;
  filter->Update();
  DC_CHECK(capture.HasError());
  DC_CHECK(capture.GetFirstMessage().find(expectedWords) != std::string::npos);
  if (capture.GetFirstMessage().find(expectedWords) == std::string::npos)
  {
    std::cerr << "  message: " << capture.GetFirstMessage() << "\n";
  }
}

void TestBadInput()
{
  vtkNew<vtkImageData> empty;
  CheckRejected(empty, "empty");

  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(3, 3, 3);
  CheckRejected(noScalars, "no point scalars");

  vtkNew<vtkImageData> vectors;
  vectors->SetDimensions(3, 3, 3);
  vectors->AllocateScalars(VTK_FLOAT, 3);
  CheckRejected(vectors, "3 components");

  vtkSmartPointer<vtkImageData> flat = MakeSphere();
  flat->SetSpacing(1.0, 0.0, 1.0);
  CheckRejected(flat, "spacing");

  CheckRejected(MakeSphere(), "view direction", true);
}
}

int TestDeformationContourness(int, char*[])
{
  TestPerspectiveAndParallel();
  TestSharpnessAndTypes();
  TestZeroGradient();
  TestFunction();
  TestFilterMatchesFunction();
  TestBadInput();
  return deformcast_testing::Result();
}
