// Bad input fails the request with an error that says what is wrong, and
// never crashes: no input, a non-image input, no vector array, wrong
// component or tuple counts, spacing that is not positive, an empty extent,
// a singular direction matrix, a bad Sigma. Afterwards the same filter still
// works on good input.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkPolyData.h"
#include "vtkTrivialProducer.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace
{
using namespace measures_testing;

/// Runs @a measures and checks that the request failed with an error that
/// contains @a expected.
void CheckFails(vtkDeformationMeasures* measures, const std::string& expected)
{
  vtkNew<MessageRecorder> recorder;
  recorder->Watch(measures);
  recorder->Watch(measures->GetExecutive());
  const int status = measures->GetExecutive()->Update();
  DC_CHECK(status == 0);
  if (recorder->Errors.find(expected) == std::string::npos)
  {
    std::cerr << "expected an error containing '" << expected << "', got: " << recorder->Errors
              << "\n";
    DC_CHECK(recorder->Errors.find(expected) != std::string::npos);
  }
  recorder->Unwatch(measures);
  recorder->Unwatch(measures->GetExecutive());
}

void CheckFailsOn(vtkImageData* input, const std::string& expected,
  const std::function<void(vtkDeformationMeasures*)>& configure = nullptr)
{
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(input);
  if (configure)
  {
    configure(measures);
  }
  CheckFails(measures, expected);
}

vtkSmartPointer<vtkImageData> Good()
{
  return MakeField(Cube(6), [](const Vec3d& x) { return 0.1 * x; });
}

vtkSmartPointer<vtkImageData> WithOnlyArray(int components)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(Cube(6));
  vtkNew<vtkDoubleArray> array;
  array->SetName("Field");
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  array->Fill(0.5);
  image->GetPointData()->AddArray(array);
  return image;
}

void TestNoInput()
{
  vtkNew<vtkDeformationMeasures> measures;
  CheckFails(measures, "connections");
}

void TestNonImageInput()
{
  vtkNew<vtkPolyData> polyData;
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(polyData);
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputConnection(producer->GetOutputPort());
  CheckFails(measures, "vtkImageData");
}

void TestArrays()
{
  CheckFailsOn(MakeImage(Cube(6)), "no 3-component point array");
  for (int components : { 1, 2, 4, 9 })
  {
    // Found by no rule: the error lists what there is.
    CheckFailsOn(
      WithOnlyArray(components), "'Field' (" + std::to_string(components) + " components)");
    // Named: the error says why it cannot be used.
    CheckFailsOn(WithOnlyArray(components),
      "has " + std::to_string(components) + " components; it needs 3",
      [](vtkDeformationMeasures* measures) {
        measures->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
      });
  }
  CheckFailsOn(Good(), "no point array named 'Missing'",
    [](vtkDeformationMeasures* measures) {
      measures->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Missing");
    });

  vtkSmartPointer<vtkImageData> cellArray = MakeImage(Cube(6));
  vtkNew<vtkDoubleArray> cellVectors;
  cellVectors->SetName("CellField");
  cellVectors->SetNumberOfComponents(3);
  cellVectors->SetNumberOfTuples(cellArray->GetNumberOfCells());
  cellVectors->Fill(0.0);
  cellArray->GetCellData()->AddArray(cellVectors);
  CheckFailsOn(cellArray, "is not a point array",
    [](vtkDeformationMeasures* measures)
    {
      measures->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "CellField");
    });

  vtkSmartPointer<vtkImageData> shortArray = Good();
  shortArray->GetPointData()->GetVectors()->SetNumberOfTuples(10);
  CheckFailsOn(shortArray, "has 10 tuples for 216 points");
}

void TestGrids()
{
  for (double spacing : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    vtkSmartPointer<vtkImageData> input = Good();
    input->SetSpacing(1.0, spacing, 1.0);
    CheckFailsOn(input, "spacing along y");
  }

  vtkNew<vtkImageData> empty;
  empty->SetExtent(0, -1, 0, -1, 0, -1);
  CheckFailsOn(empty, "empty");

  vtkSmartPointer<vtkImageData> singular = Good();
  singular->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 1, 0, 0);
  CheckFailsOn(singular, "direction matrix is singular");
}

void TestParameters()
{
  for (double sigma : { -1.0, std::numeric_limits<double>::quiet_NaN(), 1e9 })
  {
    CheckFailsOn(Good(), "Sigma along z",
      [sigma](vtkDeformationMeasures* measures)
      {
        measures->SetDerivativeMethodToGaussian();
        measures->SetSigma(1.0, 1.0, sigma);
      });
  }
  // NaN passes the setters' clamps; a NaN Scale crashed the central differences.
  CheckFailsOn(Good(), "Scale is nan",
    [](vtkDeformationMeasures* measures)
    { measures->SetScale(std::numeric_limits<double>::quiet_NaN()); });
  CheckFailsOn(Good(), "KernelRadiusFactor is nan",
    [](vtkDeformationMeasures* measures)
    {
      measures->SetDerivativeMethodToGaussian();
      measures->SetKernelRadiusFactor(std::numeric_limits<double>::quiet_NaN());
    });
}

// A failure leaves nothing behind: the same filter works on good input.
void TestRecovery()
{
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(WithOnlyArray(4));
  CheckFails(measures, "components");
  measures->SetInputData(Good());
  DC_CHECK(measures->GetExecutive()->Update() == 1);
  DC_CHECK_NEAR(measures->GetOutput()->GetPointData()->GetArray("Growth")->GetComponent(0, 0),
    1.0 - 1.0 / std::pow(1.1, 3.0), 1e-6);
}
}

int TestDeformationMeasuresBadInput(int, char*[])
{
  TestNoInput();
  TestNonImageInput();
  TestArrays();
  TestGrids();
  TestParameters();
  TestRecovery();
  return deformcast_testing::Result();
}
