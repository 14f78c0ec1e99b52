// The filter is DeformationMath.h applied per voxel: on a field whose values
// at the grid points are small integers and whose index-space gradient is
// therefore exact (a quadratic polynomial with integer coefficients, central
// differences at h = 1 in the interior), every output array equals the math
// functions applied to the analytic gradient, bit for bit; and every numeric
// input type, and a non-AOS array, gives the same result.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include "vtkSOADataArrayTemplate.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using namespace measures_testing;

// Values stay in 0..100, so that every VTK value type holds them exactly.
Vec3d IntegerField(const Vec3d& x)
{
  return Vec3d(
    3 * x.x - x.x * x.x + x.y + 40, x.x * x.z + x.y + 30, 2 * x.y + x.z + x.x * x.y + 50);
}

/// grad u at (x, y, z), column k = dU/dx_k: det(I + grad u) is negative,
/// zero and positive in the interior.
Mat3d IntegerFieldGradient(double x, double y, double z)
{
  return Mat3d(3 - 2 * x, z, y, 1, 1, 2 + x, 0, x, 1);
}

const int Size[3] = { 6, 5, 5 };

GridSpec SmallGrid()
{
  GridSpec grid;
  std::copy(Size, Size + 3, grid.Size);
  return grid;
}

void TestAgainstMath(int precision)
{
  vtkSmartPointer<vtkImageData> output = Measure(MakeField(SmallGrid(), IntegerField),
    [&](vtkDeformationMeasures* measures)
    {
      measures->SetOutputPrecision(precision);
      measures->ComputeJacobianOn();
    });
  const auto asOutput = [precision](double value)
  {
    return precision == vtkAlgorithm::DOUBLE_PRECISION
      ? value
      : static_cast<double>(static_cast<float>(value));
  };
  int folded = 0;
  int mismatches = 0;
  ForEachInterior(Size, 1,
    [&](int i, int j, int k)
    {
      const Mat3d gradient = IntegerFieldGradient(i, j, k);
      const double d = deformcast::determinantMinusOne(gradient);
      const Vec3d u = IntegerField(Vec3d(i, j, k));
      const auto same = [&](const char* name, double expected, int component = 0)
      { mismatches += Value(output, name, i, j, k, component) == asOutput(expected) ? 0 : 1; };
      same(vtkDeformationMeasures::GrowthArrayName(), deformcast::growth(gradient));
      same(vtkDeformationMeasures::DeterminantArrayName(), 1.0 + d);
      same(vtkDeformationMeasures::MagnitudeArrayName(), glm::length(u));
      same(vtkDeformationMeasures::FoldMaskArrayName(), deformcast::isFolded(d) ? 1.0 : 0.0);
      for (int row = 0; row < 3; ++row)
      {
        for (int column = 0; column < 3; ++column)
        {
          same(vtkDeformationMeasures::JacobianArrayName(),
            (row == column ? 1.0 : 0.0) + gradient[column][row], 3 * row + column);
        }
      }
      folded += deformcast::isFolded(d) ? 1 : 0;
    });
  DC_CHECK(mismatches == 0);
  DC_CHECK(folded > 0); // the field exercises folds and non-folds alike
  DC_CHECK(folded < (Size[0] - 2) * (Size[1] - 2) * (Size[2] - 2));
}

template <typename ArrayT>
vtkSmartPointer<vtkDataArray> Copy(vtkDataArray* source)
{
  vtkNew<ArrayT> copy;
  copy->SetNumberOfComponents(3);
  copy->SetNumberOfTuples(source->GetNumberOfTuples());
  for (vtkIdType tuple = 0; tuple < source->GetNumberOfTuples(); ++tuple)
  {
    for (int component = 0; component < 3; ++component)
    {
      copy->SetComponent(tuple, component, source->GetComponent(tuple, component));
    }
  }
  copy->SetName("Displacement");
  return copy.Get();
}

void TestValueTypes()
{
  vtkSmartPointer<vtkImageData> reference = MakeField(SmallGrid(), IntegerField);
  vtkDataArray* values = reference->GetPointData()->GetVectors();
  std::vector<vtkSmartPointer<vtkDataArray>> displacements;
  for (int type : { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT,
         VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG,
         VTK_UNSIGNED_LONG_LONG, VTK_ID_TYPE, VTK_FLOAT, VTK_DOUBLE })
  {
    auto copy = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
    copy->DeepCopy(values);
    copy->SetName("Displacement");
    displacements.push_back(copy);
  }
  // Not an AOS array: reaches the filter's copy into double.
  displacements.push_back(Copy<vtkSOADataArrayTemplate<float>>(values));

  for (bool gaussian : { false, true })
  {
    const auto configure = [gaussian](vtkDeformationMeasures* measures)
    {
      if (gaussian)
      {
        measures->SetDerivativeMethodToGaussian();
      }
    };
    vtkSmartPointer<vtkImageData> expected = Measure(reference, configure);
    vtkDataArray* expectedGrowth = expected->GetPointData()->GetArray("Growth");
    for (vtkDataArray* displacement : displacements)
    {
      vtkSmartPointer<vtkImageData> input = MakeImage(SmallGrid());
      input->GetPointData()->SetVectors(displacement);
      vtkSmartPointer<vtkImageData> output = Measure(input, configure);
      vtkDataArray* growth = output->GetPointData()->GetArray("Growth");
      bool identical = growth != nullptr;
      for (vtkIdType point = 0; identical && point < growth->GetNumberOfTuples(); ++point)
      {
        identical = growth->GetComponent(point, 0) == expectedGrowth->GetComponent(point, 0);
      }
      if (!identical)
      {
        std::cerr << "different growth from a " << displacement->GetClassName() << "\n";
      }
      DC_CHECK(identical);
    }
  }
}
}

int TestDeformationMeasuresMathAgreement(int, char*[])
{
  TestAgainstMath(vtkAlgorithm::DOUBLE_PRECISION);
  TestAgainstMath(vtkAlgorithm::SINGLE_PRECISION);
  TestValueTypes();
  return deformcast_testing::Result();
}
