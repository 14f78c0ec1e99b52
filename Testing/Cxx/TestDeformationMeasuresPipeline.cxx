// The filter as a pipeline citizen: which array it reads, what it passes
// through, the outputs its switches select, progress events, PrintSelf, the
// whole extent it asks for, and re-execution.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"

#include "vtkDoubleArray.h"
#include "vtkImageAppendComponents.h"
#include "vtkRTAnalyticSource.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <vector>

namespace
{
using namespace measures_testing;

vtkSmartPointer<vtkDataArray> SampledArray(vtkImageData* image, const char* name, int components,
  const std::function<Vec3d(const Vec3d&)>& field)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType point = 0; point < image->GetNumberOfPoints(); ++point)
  {
    double x[3];
    image->GetPoint(point, x);
    const Vec3d u = field(Vec3d(x[0], x[1], x[2]));
    for (int component = 0; component < components; ++component)
    {
      array->SetComponent(point, component, u[component % 3]);
    }
  }
  return array.Get();
}

const auto Translation = [](const Vec3d&) { return Vec3d(1.0, 2.0, 3.0); };
const auto Stretch = [](const Vec3d& x) { return 0.1 * x; };
const double StretchGrowth = 1.0 - 1.0 / (1.1 * 1.1 * 1.1);

double CentreGrowth(vtkImageData* output)
{
  return Value(output, vtkDeformationMeasures::GrowthArrayName(), 3, 3, 3);
}

void TestArraySelection()
{
  vtkSmartPointer<vtkImageData> image = MakeImage(Cube(8));
  vtkSmartPointer<vtkDataArray> scalar = SampledArray(image, "Scalar", 1, Stretch);
  vtkSmartPointer<vtkDataArray> translation = SampledArray(image, "Translation", 3, Translation);
  vtkSmartPointer<vtkDataArray> stretch = SampledArray(image, "Stretch", 3, Stretch);
  image->GetPointData()->AddArray(scalar);
  image->GetPointData()->AddArray(translation);
  image->GetPointData()->AddArray(stretch);

  // No active vectors: the first 3-component point array.
  DC_CHECK_NEAR(CentreGrowth(Measure(image)), 0.0, 0.0);
  // The active vectors win over array order.
  image->GetPointData()->SetVectors(stretch);
  vtkSmartPointer<vtkImageData> output = Measure(image);
  DC_CHECK_NEAR(CentreGrowth(output), StretchGrowth, 1e-15);
  // A named array wins over the active vectors.
  DC_CHECK_NEAR(CentreGrowth(Measure(image,
                  [](vtkDeformationMeasures* measures)
                  {
                    measures->SetInputArrayToProcess(
                      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Translation");
                  })),
    0.0, 0.0);

  // Input arrays pass through (shallow: the same arrays), measures are added,
  // and the active attributes stay the input's.
  DC_CHECK(output->GetPointData()->GetArray("Translation") == translation.Get());
  DC_CHECK(output->GetPointData()->GetArray("Scalar") == scalar.Get());
  DC_CHECK(output->GetPointData()->GetVectors() == stretch.Get());
  for (const char* name :
    { vtkDeformationMeasures::MagnitudeArrayName(), vtkDeformationMeasures::DeterminantArrayName(),
      vtkDeformationMeasures::GrowthArrayName(), vtkDeformationMeasures::FoldMaskArrayName() })
  {
    DC_CHECK(output->GetPointData()->GetArray(name) != nullptr);
  }
  for (const char* name : { vtkDeformationMeasures::LogDeterminantArrayName(),
         vtkDeformationMeasures::JacobianArrayName() })
  {
    DC_CHECK(output->GetPointData()->GetArray(name) == nullptr);
  }
  DC_CHECK(output->GetNumberOfPoints() == image->GetNumberOfPoints());
}

/// Each output's name and switch.
struct Switch
{
  const char* Name;
  void (vtkDeformationMeasures::*Set)(vtkTypeBool);
};
const Switch Switches[] = {
  { vtkDeformationMeasures::MagnitudeArrayName(), &vtkDeformationMeasures::SetComputeMagnitude },
  { vtkDeformationMeasures::DeterminantArrayName(),
    &vtkDeformationMeasures::SetComputeDeterminant },
  { vtkDeformationMeasures::GrowthArrayName(), &vtkDeformationMeasures::SetComputeGrowth },
  { vtkDeformationMeasures::FoldMaskArrayName(), &vtkDeformationMeasures::SetComputeFoldMask },
  { vtkDeformationMeasures::LogDeterminantArrayName(),
    &vtkDeformationMeasures::SetComputeLogDeterminant },
  { vtkDeformationMeasures::JacobianArrayName(), &vtkDeformationMeasures::SetComputeJacobian },
};
const int SwitchCount = static_cast<int>(sizeof(Switches) / sizeof(Switches[0]));

/// Switch s on where bit s of @a on is set, off elsewhere.
void SetSwitches(vtkDeformationMeasures* measures, int on)
{
  for (int index = 0; index < SwitchCount; ++index)
  {
    (measures->*Switches[index].Set)((on >> index) & 1);
  }
}

bool SameBytes(vtkDataArray* a, vtkDataArray* b)
{
  return a->GetDataType() == b->GetDataType() && a->GetNumberOfValues() == b->GetNumberOfValues() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      static_cast<size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize()) == 0;
}

// Every subset of outputs, on every derivative path (the vectorised rows at
// h = 1, the general stencils with and without interpolation, the Gaussian
// passes with and without a sigma-0 axis), in both precisions: the outputs
// that are off are absent, those that are on are, byte for byte, those of a
// filter with every output on. The field folds in part of the grid, so the
// fold mask and the log determinant's NaN are both exercised.
void TestSwitches()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(12),
    [](const Vec3d& x)
    {
      return Vec3d(4.0 * std::sin(0.5 * x.x) + 0.1 * x.y, 0.3 * std::cos(0.4 * x.y) + 0.05 * x.z,
        0.02 * x.x * x.z);
    });
  const std::function<void(vtkDeformationMeasures*)> paths[] = {
    [](vtkDeformationMeasures*) {},
    [](vtkDeformationMeasures* measures) { measures->SetScale(2.0); },
    [](vtkDeformationMeasures* measures) { measures->SetScale(1.5); },
    [](vtkDeformationMeasures* measures) { measures->SetDerivativeMethodToGaussian(); },
    [](vtkDeformationMeasures* measures)
    {
      measures->SetDerivativeMethodToGaussian();
      measures->SetSigma(0.0, 1.0, 2.0);
    },
  };
  const int all = (1 << SwitchCount) - 1;
  for (const auto& path : paths)
  {
    for (int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
    {
      const auto measure = [&](int on)
      {
        return Measure(input,
          [&](vtkDeformationMeasures* measures)
          {
            path(measures);
            measures->SetOutputPrecision(precision);
            SetSwitches(measures, on);
          });
      };
      vtkSmartPointer<vtkImageData> reference = measure(all);
      vtkDataArray* folds =
        reference->GetPointData()->GetArray(vtkDeformationMeasures::FoldMaskArrayName());
      DC_CHECK(folds->GetRange()[0] == 0.0 && folds->GetRange()[1] == 1.0);
      for (int on = 0; on < all; ++on)
      {
        vtkSmartPointer<vtkImageData> output = measure(on);
        // Only the input's displacement besides the outputs that are on.
        int expected = 1;
        for (int index = 0; index < SwitchCount; ++index)
        {
          vtkDataArray* array = output->GetPointData()->GetArray(Switches[index].Name);
          if ((on >> index) & 1)
          {
            ++expected;
            DC_CHECK(
              array && SameBytes(array, reference->GetPointData()->GetArray(Switches[index].Name)));
          }
          else
          {
            DC_CHECK(array == nullptr);
          }
        }
        DC_CHECK(output->GetPointData()->GetNumberOfArrays() == expected);
      }
    }
  }
}

// Switching an output off lets its array go; the arrays of the outputs that
// stay on are written again; an output switched back on gets a new array
// with a fresh filter's values.
void TestSwitchesAcrossExecutions()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(10),
    [](const Vec3d& x) { return Vec3d(0.3 * std::sin(0.5 * x.x), 0.2 * x.y, 0.01 * x.x * x.z); });
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(input);
  measures->ComputeLogDeterminantOn();
  const auto array = [&measures](const char* name)
  { return measures->GetOutput()->GetPointData()->GetArray(name); };
  const char* const growthName = vtkDeformationMeasures::GrowthArrayName();
  const char* const logName = vtkDeformationMeasures::LogDeterminantArrayName();
  measures->Update();
  vtkSmartPointer<vtkDataArray> growth = array(growthName);
  vtkDataArray* logDeterminant = array(logName);
  const void* logValues = logDeterminant->GetVoidPointer(0);

  measures->ComputeGrowthOff();
  measures->SetScale(2.0);
  measures->Update();
  DC_CHECK(array(growthName) == nullptr);
  DC_CHECK(growth->GetReferenceCount() == 1); // only this test holds it
  DC_CHECK(array(logName) == logDeterminant && logDeterminant->GetVoidPointer(0) == logValues);

  measures->ComputeGrowthOn();
  measures->Update();
  vtkSmartPointer<vtkImageData> fresh = Measure(input,
    [](vtkDeformationMeasures* other)
    {
      other->SetScale(2.0);
      other->SetOutputPrecision(vtkAlgorithm::SINGLE_PRECISION);
      other->ComputeLogDeterminantOn();
    });
  for (const char* name : { growthName, logName })
  {
    DC_CHECK(array(name) && SameBytes(array(name), fresh->GetPointData()->GetArray(name)));
  }
  DC_CHECK(array(growthName) != growth.Get());
}

class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    this->Values.push_back(*static_cast<double*>(callData));
  }
  std::vector<double> Values;
};

void TestProgress()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(20), Stretch);
  for (int method :
    { vtkDeformationMeasures::CENTRAL_DIFFERENCES, vtkDeformationMeasures::GAUSSIAN })
  {
    for (double h : { 1.0, 2.5 })
    {
      vtkNew<vtkDeformationMeasures> measures;
      measures->SetInputData(input);
      measures->SetDerivativeMethod(method);
      measures->SetScale(h);
      vtkNew<ProgressRecorder> progress;
      measures->AddObserver(vtkCommand::ProgressEvent, progress);
      measures->Update();
      DC_CHECK(progress->Values.size() >= 2);
      DC_CHECK(std::is_sorted(progress->Values.begin(), progress->Values.end()));
      DC_CHECK_NEAR(progress->Values.front(), 0.0, 0.0);
      DC_CHECK_NEAR(progress->Values.back(), 1.0, 0.0);
    }
  }
}

void TestPrintSelf()
{
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetDerivativeMethodToGaussian();
  measures->SetSigma(4.0, 4.0, 0.6);
  measures->ReverseSemanticsOn();
  measures->ComputeGrowthOff();
  measures->ComputeLogDeterminantOn();
  std::ostringstream text;
  measures->Print(text);
  for (const char* expected : { "DerivativeMethod: Gaussian", "Scale: 1", "Sigma: 4 4 0.6",
         "KernelRadiusFactor: 3", "ReverseSemantics: On", "ComputeMagnitude: On",
         "ComputeDeterminant: On", "ComputeGrowth: Off", "ComputeFoldMask: On",
         "ComputeLogDeterminant: On", "ComputeJacobian: Off", "OutputPrecision: Single" })
  {
    DC_CHECK(text.str().find(expected) != std::string::npos);
  }
}

// Each voxel's stencil may reach across the grid, so the filter asks its
// input for the whole extent: a downstream request for a piece yields the
// same values there as computing everything (a streaming source would
// otherwise hand over only the piece, with new faces inside the grid).
vtkSmartPointer<vtkImageData> WaveletMeasures(const int* updateExtent)
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(0, 15, 0, 15, 0, 15);
  vtkNew<vtkImageAppendComponents> vectors;
  for (int component = 0; component < 3; ++component)
  {
    vectors->AddInputConnection(wavelet->GetOutputPort());
  }
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputConnection(vectors->GetOutputPort());
  measures->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  measures->SetScale(2.0);
  if (updateExtent)
  {
    measures->UpdateExtent(updateExtent);
  }
  else
  {
    measures->Update();
  }
  vtkSmartPointer<vtkImageData> output = vtkSmartPointer<vtkImageData>::New();
  output->ShallowCopy(measures->GetOutput());
  return output;
}

void TestWholeExtentRequest()
{
  const int piece[6] = { 4, 9, 4, 9, 4, 9 };
  vtkSmartPointer<vtkImageData> pieceOutput = WaveletMeasures(piece);
  vtkSmartPointer<vtkImageData> wholeOutput = WaveletMeasures(nullptr);
  const int voxel[3] = { 4, 6, 9 }; // on the piece's faces
  const char* growth = vtkDeformationMeasures::GrowthArrayName();
  DC_CHECK_NEAR(Value(pieceOutput, growth, voxel[0], voxel[1], voxel[2]),
    Value(wholeOutput, growth, voxel[0], voxel[1], voxel[2]), 0.0);
}

// Re-execution never writes into arrays a caller still holds; arrays nobody
// holds any more are written again (vtkImageData::AllocateScalars' rule),
// unless ReleaseDataFlag is on; and each execution's values are those of a
// fresh filter.
void TestReexecution()
{
  vtkSmartPointer<vtkImageData> input = MakeField(Cube(10),
    [](const Vec3d& x)
    { return Vec3d(0.3 * std::sin(0.5 * x.x), 0.2 * std::cos(0.4 * x.y), 0.01 * x.x * x.z); });
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(input);
  const auto growthArray = [&measures]()
  {
    return measures->GetOutput()->GetPointData()->GetArray(
      vtkDeformationMeasures::GrowthArrayName());
  };
  measures->Update();
  vtkSmartPointer<vtkDataArray> held = growthArray();
  const double before = held->GetComponent(123, 0);

  measures->SetScale(2.0);
  measures->Update();
  DC_CHECK(growthArray() != held.Get());
  DC_CHECK_NEAR(held->GetComponent(123, 0), before, 0.0);

  // Not held: written again, and each execution's values are those of a
  // fresh filter.
  held = nullptr;
  vtkDataArray* reused = growthArray();
  const void* reusedValues = reused->GetVoidPointer(0);
  for (double h : { 1.0, 3.0, 1.0 })
  {
    measures->SetScale(h);
    measures->Update();
    DC_CHECK(growthArray() == reused && growthArray()->GetVoidPointer(0) == reusedValues);
    vtkSmartPointer<vtkImageData> fresh = Measure(input,
      [h](vtkDeformationMeasures* other)
      {
        other->SetScale(h);
        other->SetOutputPrecision(vtkAlgorithm::SINGLE_PRECISION);
      });
    DC_CHECK_NEAR(growthArray()->GetComponent(123, 0),
      fresh->GetPointData()->GetArray("Growth")->GetComponent(123, 0), 0.0);
  }

  // Another layout gets new arrays.
  measures->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  measures->Update();
  DC_CHECK(growthArray()->GetDataType() == VTK_DOUBLE);

  // The filter holds the output arrays besides the output, with
  // ReleaseDataFlag not.
  DC_CHECK(growthArray()->GetReferenceCount() == 2);
  measures->ReleaseDataFlagOn();
  measures->Modified();
  measures->Update();
  DC_CHECK(growthArray()->GetReferenceCount() == 1);
}
}

int TestDeformationMeasuresPipeline(int, char*[])
{
  TestArraySelection();
  TestSwitches();
  TestSwitchesAcrossExecutions();
  TestProgress();
  TestPrintSelf();
  TestWholeExtentRequest();
  TestReexecution();
  return deformcast_testing::Result();
}
