// Helpers of the vtkDeformationMeasures tests: analytic fields sampled on a
// grid, one filter run, and read-back of the output arrays.
#ifndef MeasuresTesting_h
#define MeasuresTesting_h

#include "DeformationMath.h"
#include "vtkDeformationMeasures.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace measures_testing
{
using Vec3d = deformcast::Vec3<double>;
using Mat3d = deformcast::Mat3<double>;

/// Displacement at a physical position.
using Field = std::function<Vec3d(const Vec3d& position)>;

struct GridSpec
{
  int Size[3] = { 16, 16, 16 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // row-major
};

inline GridSpec Cube(int size, double origin = 0.0)
{
  GridSpec grid;
  for (int axis = 0; axis < 3; ++axis)
  {
    grid.Size[axis] = size;
    grid.Origin[axis] = origin;
  }
  return grid;
}

inline vtkSmartPointer<vtkImageData> MakeImage(const GridSpec& grid)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(grid.Size[0], grid.Size[1], grid.Size[2]);
  image->SetSpacing(grid.Spacing[0], grid.Spacing[1], grid.Spacing[2]);
  image->SetOrigin(grid.Origin[0], grid.Origin[1], grid.Origin[2]);
  image->SetDirectionMatrix(grid.Direction);
  return image;
}

inline Vec3d PhysicalPoint(vtkImageData* image, int i, int j, int k)
{
  double position[3];
  image->TransformIndexToPhysicalPoint(i, j, k, position);
  return Vec3d(position[0], position[1], position[2]);
}

/// The field sampled at every point, as the active vectors "Displacement"
/// of the given VTK data type (values rounded to it as SetTuple does).
inline vtkSmartPointer<vtkImageData> MakeField(
  const GridSpec& grid, const Field& field, int dataType = VTK_DOUBLE)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(grid);
  auto displacement = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(dataType));
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(image->GetNumberOfPoints());
  for (int k = 0; k < grid.Size[2]; ++k)
  {
    for (int j = 0; j < grid.Size[1]; ++j)
    {
      for (int i = 0; i < grid.Size[0]; ++i)
      {
        const Vec3d u = field(PhysicalPoint(image, i, j, k));
        const double tuple[3] = { u.x, u.y, u.z };
        int ijk[3] = { i, j, k };
        displacement->SetTuple(image->ComputePointId(ijk), tuple);
      }
    }
  }
  image->GetPointData()->SetVectors(displacement);
  return image;
}

/// Runs the filter once and returns its output: double output, so tests see
/// the arithmetic rather than the output rounding, unless @a configure says
/// otherwise.
inline vtkSmartPointer<vtkImageData> Measure(
  vtkImageData* input, const std::function<void(vtkDeformationMeasures*)>& configure = nullptr)
{
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(input);
  measures->SetOutputPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  if (configure)
  {
    configure(measures);
  }
  measures->Update();
  vtkSmartPointer<vtkImageData> output = vtkSmartPointer<vtkImageData>::New();
  output->ShallowCopy(measures->GetOutput());
  return output;
}

inline double Value(
  vtkImageData* image, const char* arrayName, int i, int j, int k, int component = 0)
{
  int ijk[3] = { i, j, k };
  vtkDataArray* array = image->GetPointData()->GetArray(arrayName);
  return array ? array->GetComponent(image->ComputePointId(ijk), component) : std::nan("");
}

/// The output's Jacobian array at (i, j, k) as a GLM matrix (column-major).
inline Mat3d JacobianAt(vtkImageData* image, int i, int j, int k)
{
  Mat3d jacobian;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      jacobian[column][row] =
        Value(image, vtkDeformationMeasures::JacobianArrayName(), i, j, k, 3 * row + column);
    }
  }
  return jacobian;
}

/// Calls @a visit(i, j, k) for every point at least @a margin voxels from
/// the faces of a grid of @a size.
inline void ForEachInterior(
  const int size[3], int margin, const std::function<void(int, int, int)>& visit)
{
  for (int k = margin; k < size[2] - margin; ++k)
  {
    for (int j = margin; j < size[1] - margin; ++j)
    {
      for (int i = margin; i < size[0] - margin; ++i)
      {
        visit(i, j, k);
      }
    }
  }
}

/// Largest entry of output Jacobian minus @a truth at the voxels at least
/// @a margin from every face.
inline double MaxJacobianError(vtkImageData* output, vtkImageData* input, int margin,
  const std::function<Mat3d(const Vec3d&)>& truth)
{
  double worst = 0.0;
  ForEachInterior(input->GetDimensions(), margin,
    [&](int i, int j, int k)
    {
      const Mat3d difference = JacobianAt(output, i, j, k) - truth(PhysicalPoint(input, i, j, k));
      for (int column = 0; column < 3; ++column)
      {
        for (int row = 0; row < 3; ++row)
        {
          worst = std::max(worst, std::abs(difference[column][row]));
        }
      }
    });
  return worst;
}

/// Collects error and warning texts, so a test can check them and nothing
/// reaches the output window.
class MessageRecorder : public vtkCommand
{
public:
  static MessageRecorder* New() { return new MessageRecorder; }

  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) += text + "\n";
  }

  /// Observe @a object's errors and warnings.
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  void Unwatch(vtkObject* object) { object->RemoveObserver(this); }

  std::string Errors;
  std::string Warnings;
};
}

#endif
