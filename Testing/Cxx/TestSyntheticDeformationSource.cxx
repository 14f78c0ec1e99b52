// The synthetic source's analytic Jacobian is the derivative of the field it
// generates (Richardson-extrapolated central differences on a fine grid, in
// double), its determinants are the closed forms of SPEC and the header, and
// its grid is x = origin + D diag(spacing) index.
#include "DeformCastTesting.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
using Source = vtkSyntheticDeformationSource;

const double TiltedAxis[3] = { 1.0, 2.0, 2.0 }; // normalised by AddPrimitive
// A rotation by 30 degrees about x: a direction matrix that is not the identity.
const double TiltedDirection[9] = { 1, 0, 0, 0, 0.8660254037844387, -0.5, 0, 0.5,
  0.8660254037844387 };

vtkDataArray* Array(vtkImageData* image, const char* name)
{
  return image->GetPointData()->GetArray(name);
}

/// A 5^3 grid of spacing h around @a center with a tilted direction.
void CenterFineGrid(Source* source, const double center[3], const double spacing[3])
{
  source->SetDimensions(5, 5, 5);
  source->SetSpacing(spacing[0], spacing[1], spacing[2]);
  source->SetDirectionMatrix(TiltedDirection);
  double origin[3];
  for (int row = 0; row < 3; ++row)
  {
    origin[row] = center[row];
    for (int column = 0; column < 3; ++column)
    {
      origin[row] -= TiltedDirection[3 * row + column] * spacing[column] * 2.0;
    }
  }
  source->SetOrigin(origin);
}

/**
 * grad u at the centre of the 5^3 grid: per index axis, Richardson
 * extrapolation (4 D(h) - D(2h)) / 3 of central differences (error O(h^4)),
 * then d/dx = d/di (D diag(spacing))^-1.
 */
std::array<double, 9> NumericalGradient(vtkImageData* image)
{
  vtkDataArray* displacement = image->GetPointData()->GetVectors();
  auto at = [&](int axis, int offset, int component)
  {
    int index[3] = { 2, 2, 2 };
    index[axis] += offset;
    return displacement->GetComponent(image->ComputePointId(index), component);
  };
  double indexGradient[3][3]; // [component][axis]
  for (int component = 0; component < 3; ++component)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double near = (at(axis, 1, component) - at(axis, -1, component)) / 2.0;
      const double far = (at(axis, 2, component) - at(axis, -2, component)) / 4.0;
      indexGradient[component][axis] = (4.0 * near - far) / 3.0;
    }
  }
  const double* spacing = image->GetSpacing();
  vtkNew<vtkMatrix3x3> physicalToIndex;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      physicalToIndex->SetElement(row, column, TiltedDirection[3 * row + column] * spacing[column]);
    }
  }
  physicalToIndex->Invert();
  std::array<double, 9> gradient{};
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      for (int k = 0; k < 3; ++k)
      {
        gradient[3 * row + column] +=
          indexGradient[row][k] * physicalToIndex->GetElement(k, column);
      }
    }
  }
  return gradient;
}

void CheckJacobianAgainstNumerical(Source* source, const double center[3])
{
  const double spacing[3] = { 2e-3, 3e-3, 1.5e-3 };
  CenterFineGrid(source, center, spacing);
  source->ComputeJacobianOn();
  source->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  source->Update();
  vtkImageData* image = source->GetOutput();
  const std::array<double, 9> numerical = NumericalGradient(image);
  int centerIndex[3] = { 2, 2, 2 };
  double analytic[9];
  Array(image, Source::JacobianArrayName())->GetTuple(image->ComputePointId(centerIndex), analytic);
  for (int entry = 0; entry < 9; ++entry)
  {
    const double identity = entry % 4 == 0 ? 1.0 : 0.0;
    DC_CHECK_NEAR(analytic[entry] - identity, numerical[entry], 1e-8);
  }
}

void TestJacobianOfEveryPrimitive()
{
  const double center[3] = { 0.3, -0.2, 0.5 };
  const double strengths[] = { 0.8, 0.6, 0.5, 1.1, 0.7, 0.9, 0.75 };
  const double points[][3] = { { 0.3, -0.2, 0.5 }, { 1.1, 0.4, -0.3 }, { -0.9, 1.6, 1.2 } };
  vtkNew<Source> everything;
  for (int type = Source::TRANSLATION; type <= Source::SHEAR; ++type)
  {
    for (double falloffRadius : { 1.5, 0.0 })
    {
      vtkNew<Source> source;
      source->AddPrimitive(type, center, strengths[type], falloffRadius, TiltedAxis);
      for (const auto& point : points)
      {
        CheckJacobianAgainstNumerical(source, point);
      }
    }
    everything->AddPrimitive(type, points[type % 3], strengths[type], 1.2 + 0.1 * type, TiltedAxis);
  }
  // The sum's Jacobian is the sum of the primitives'.
  for (const auto& point : points)
  {
    CheckJacobianAgainstNumerical(everything, point);
  }
}

/// The extreme values of a one-component array.
std::array<double, 2> Range(vtkImageData* image, const char* name)
{
  std::array<double, 2> range;
  Array(image, name)->GetRange(range.data(), 0);
  return range;
}

vtkImageData* Generate(Source* source, int precision = vtkAlgorithm::DOUBLE_PRECISION)
{
  source->SetDimensions(12, 10, 8);
  source->SetSpacing(0.7, 1.1, 1.3);
  source->SetOrigin(-4.0, -5.0, -3.0);
  source->SetDirectionMatrix(TiltedDirection);
  source->SetOutputPrecision(precision);
  source->Update();
  return source->GetOutput();
}

void TestClosedFormDeterminants()
{
  const double center[3] = { 0.5, -0.5, 1.0 };
  {
    vtkNew<Source> translation;
    translation->AddPrimitive(Source::TRANSLATION, center, 3.0, 0.0, TiltedAxis);
    vtkImageData* image = Generate(translation, vtkAlgorithm::SINGLE_PRECISION);
    const auto determinant = Range(image, Source::DeterminantArrayName());
    const auto growth = Range(image, Source::GrowthArrayName());
    DC_CHECK(determinant[0] == 1.0 && determinant[1] == 1.0);
    DC_CHECK(growth[0] == 0.0 && growth[1] == 0.0);
    DC_CHECK(Array(image, Source::DisplacementArrayName())->GetDataType() == VTK_FLOAT);
  }
  for (double falloffRadius : { 0.0, 3.0 })
  {
    vtkNew<Source> rotation;
    rotation->AddPrimitive(Source::ROTATION, center, 1.2, falloffRadius, TiltedAxis);
    vtkImageData* image = Generate(rotation);
    const auto determinant = Range(image, Source::DeterminantArrayName());
    const auto growth = Range(image, Source::GrowthArrayName());
    DC_CHECK_NEAR(determinant[0], 1.0, 1e-13);
    DC_CHECK_NEAR(determinant[1], 1.0, 1e-13);
    DC_CHECK_NEAR(std::max(-growth[0], growth[1]), 0.0, 1e-13);
  }
  {
    const double strength = 0.7;
    const double longAxis[3] = { 0.0, 0.0, 2.0 };
    vtkNew<Source> linearized;
    linearized->AddPrimitive(Source::LINEARIZED_ROTATION, center, strength, 0.0, longAxis);
    const auto determinant = Range(Generate(linearized), Source::DeterminantArrayName());
    DC_CHECK_NEAR(determinant[0], 1.0 + strength * strength, 1e-13);
    DC_CHECK_NEAR(determinant[1], 1.0 + strength * strength, 1e-13);
  }
}

/// Source and sink at a grid point: det (1 +- s)^3 there, growth of their sign.
/// A shear without falloff is a simple shear: det J = 1, u = s (e1 . r) a.
void TestShearIsVolumePreserving()
{
  vtkNew<Source> shear;
  const double center[3] = { 1.0, -2.0, 0.5 };
  const double alongX[3] = { 1.0, 0.0, 0.0 };
  shear->AddPrimitive(Source::SHEAR, center, 0.4, 0.0, alongX);
  vtkImageData* image = Generate(shear);
  const auto determinant = Range(image, Source::DeterminantArrayName());
  DC_CHECK_NEAR(determinant[0], 1.0, 1e-12);
  DC_CHECK_NEAR(determinant[1], 1.0, 1e-12);
  double u[3], x[3];
  const int index[3] = { 7, 2, 5 };
  Array(image, Source::DisplacementArrayName())
    ->GetTuple(image->ComputePointId(const_cast<int*>(index)), u);
  image->TransformIndexToPhysicalPoint(index[0], index[1], index[2], x);
  // For a = x, e1 = y: u = 0.4 (y - c_y) x-hat.
  DC_CHECK_NEAR(u[0], 0.4 * (x[1] - center[1]), 1e-12);
  DC_CHECK_NEAR(u[1], 0.0, 1e-15);
  DC_CHECK_NEAR(u[2], 0.0, 1e-15);
}

void TestSourceAndSinkSigns()
{
  const double strength = 0.25;
  for (int type : { Source::SOURCE, Source::SINK })
  {
    vtkNew<Source> source;
    source->SetDimensions(9, 9, 9);
    const double center[3] = { 4.0, 4.0, 4.0 };
    source->AddPrimitive(type, center, strength, 3.0, nullptr);
    source->Update();
    vtkImageData* image = source->GetOutput();
    int centerIndex[3] = { 4, 4, 4 };
    const vtkIdType id = image->ComputePointId(centerIndex);
    const double sign = type == Source::SOURCE ? 1.0 : -1.0;
    const double determinant = std::pow(1.0 + sign * strength, 3);
    DC_CHECK_NEAR(
      Array(image, Source::DeterminantArrayName())->GetComponent(id, 0), determinant, 1e-6);
    const double growth = Array(image, Source::GrowthArrayName())->GetComponent(id, 0);
    DC_CHECK(sign * growth > 0.0);
    DC_CHECK_NEAR(growth, sign > 0 ? 1.0 - 1.0 / determinant : determinant - 1.0, 1e-6);
  }
}

/// With u = x (a source of strength 1 at 0, no falloff) the field is the grid itself.
void TestGridGeometry()
{
  vtkNew<Source> identityField;
  const double zero[3] = { 0.0, 0.0, 0.0 };
  identityField->AddPrimitive(Source::SOURCE, zero, 1.0, 0.0, nullptr);
  vtkImageData* image = Generate(identityField);
  int dimensions[3];
  image->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 12 && dimensions[1] == 10 && dimensions[2] == 8);
  DC_CHECK(image->GetSpacing()[2] == 1.3 && image->GetOrigin()[1] == -5.0);
  for (int entry = 0; entry < 9; ++entry)
  {
    DC_CHECK(image->GetDirectionMatrix()->GetData()[entry] == TiltedDirection[entry]);
  }
  int probes[][3] = { { 0, 0, 0 }, { 11, 0, 0 }, { 3, 9, 7 }, { 11, 9, 7 } };
  for (auto& index : probes)
  {
    double displacement[3];
    image->GetPointData()->GetVectors()->GetTuple(image->ComputePointId(index), displacement);
    for (int row = 0; row < 3; ++row)
    {
      double expected = image->GetOrigin()[row];
      for (int column = 0; column < 3; ++column)
      {
        expected += TiltedDirection[3 * row + column] * image->GetSpacing()[column] * index[column];
      }
      DC_CHECK_NEAR(displacement[row], expected, 1e-12);
    }
  }
}

void TestPresets()
{
  const std::vector<std::string> names = Source::GetPresetNames();
  DC_CHECK(std::find(names.begin(), names.end(), "fig2") != names.end());
  DC_CHECK(std::find(names.begin(), names.end(), "fig6") != names.end());
  vtkNew<Source> source;
  DC_CHECK(!source->ApplyPreset("no-such-preset"));

  DC_CHECK(source->ApplyPreset("fig2"));
  DC_CHECK(source->GetNumberOfPrimitives() == 4);
  source->Update();
  vtkImageData* fig2 = source->GetOutput();
  int dimensions[3];
  fig2->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 64 && dimensions[1] == 64 && dimensions[2] == 64);
  const auto growth = Range(fig2, Source::GrowthArrayName());
  DC_CHECK(growth[0] < -0.3 && growth[0] > -0.65);
  DC_CHECK(growth[1] > 0.3 && growth[1] < 0.65);
  DC_CHECK(Range(fig2, Source::DeterminantArrayName())[0] > 0.0); // no folding

  DC_CHECK(source->ApplyPreset("fig6"));
  source->Update();
  source->GetOutput()->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 128 && dimensions[1] == 128 && dimensions[2] == 128);
  const auto fig6Growth = Range(source->GetOutput(), Source::GrowthArrayName());
  DC_CHECK(fig6Growth[0] < -0.1 && fig6Growth[1] > 0.1);
  DC_CHECK(Range(source->GetOutput(), Source::DeterminantArrayName())[0] > 0.0);

  // knee: on vtkSyntheticKneeSource's box, origin (0.6, 0.6, 2) mm; the
  // blob's centre reaches g = 1 - 1/1.3^3 (the broad translation adds a
  // little), the translation moves up to 4 mm (the blob adds up to 0.4 mm).
  DC_CHECK(source->ApplyPreset("knee"));
  DC_CHECK(source->GetNumberOfPrimitives() == 2);
  source->Update();
  vtkImageData* knee = source->GetOutput();
  knee->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 49 && dimensions[1] == 49 && dimensions[2] == 40);
  DC_CHECK(knee->GetSpacing()[0] == 3.175 && knee->GetSpacing()[2] == 4.0);
  DC_CHECK(knee->GetOrigin()[0] == 0.6 && knee->GetOrigin()[2] == 2.0);
  const auto kneeGrowth = Range(knee, Source::GrowthArrayName());
  DC_CHECK_NEAR(kneeGrowth[1], 1.0 - 1.0 / (1.3 * 1.3 * 1.3), 0.03);
  // The translation's falloff compresses ahead of it: du_x/dx down to
  // -(4 / 18) exp(-1/2), det J about 1 - 0.135.
  DC_CHECK_NEAR(kneeGrowth[0], -(4.0 / 18.0) * std::exp(-0.5), 0.02);
  double magnitude = 0.0;
  vtkDataArray* displacement = Array(knee, Source::DisplacementArrayName());
  for (vtkIdType id = 0; id < displacement->GetNumberOfTuples(); ++id)
  {
    double u[3];
    displacement->GetTuple(id, u);
    magnitude = std::max(magnitude, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
  }
  DC_CHECK(magnitude > 3.5 && magnitude < 4.5);
}

void TestRejectedPrimitives()
{
  vtkNew<Source> source;
  const double center[3] = { 0.0, 0.0, 0.0 };
  const double zeroAxis[3] = { 0.0, 0.0, 0.0 };
  const bool display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  DC_CHECK(source->AddPrimitive(Source::SHEAR + 1, center, 1.0, 1.0, TiltedAxis) == -1);
  DC_CHECK(source->AddPrimitive(Source::ROTATION, center, 1.0, 1.0, zeroAxis) == -1);
  DC_CHECK(source->AddPrimitive(Source::TRANSLATION, center, 1.0, 1.0, nullptr) == -1);
  DC_CHECK(source->AddPrimitive(Source::SOURCE, center, std::nan(""), 1.0, nullptr) == -1);
  vtkObject::SetGlobalWarningDisplay(display);
  DC_CHECK(source->GetNumberOfPrimitives() == 0);
  DC_CHECK(source->AddPrimitive(Source::SINK, center, 1.0, 1.0, nullptr) == 0);
  const double axis[3] = { 0.0, 3.0, 4.0 };
  DC_CHECK(source->AddPrimitive(Source::SADDLE, center, 1.0, 1.0, axis) == 1);
  DC_CHECK_NEAR(source->GetPrimitives()[1].Axis[2], 0.8, 1e-15);
}
}

int TestSyntheticDeformationSource(int, char*[])
{
  TestJacobianOfEveryPrimitive();
  TestClosedFormDeterminants();
  TestSourceAndSinkSigns();
  TestGridGeometry();
  TestPresets();
  TestRejectedPrimitives();
  TestShearIsVolumePreserving();
  return deformcast_testing::Result();
}
