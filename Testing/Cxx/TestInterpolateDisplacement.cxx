// vtkDeformationMeasures::InterpolateDisplacement, which probe and
// Explore's hover readout share: a field linear in physical coordinates, on
// a rotated, anisotropic grid whose extent does not start at 0, is read
// back exactly (1e-12) at random points inside; half a voxel beyond the
// outermost points it reads the outermost face, clamped along that axis
// alone.
#include "DeformCastTesting.h"
#include "vtkDeformationMeasures.h"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
void Linear(const double x[3], double u[3])
{
  u[0] = 0.3 * x[0] - 0.2 * x[1] + 0.1 * x[2] + 1.0;
  u[1] = -0.1 * x[0] + 0.4 * x[2] - 2.0;
  u[2] = 0.05 * x[1] + 0.25 * x[2] + 0.5;
}
}

int TestInterpolateDisplacement(int, char*[])
{
  vtkNew<vtkImageData> field;
  field->SetExtent(2, 9, -1, 5, 0, 4);
  field->SetSpacing(1.5, 0.8, 2.5);
  field->SetOrigin(10.0, -4.0, 7.0);
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double direction[9] = { c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0 };
  field->SetDirectionMatrix(direction);
  vtkNew<vtkDoubleArray> u;
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(field->GetNumberOfPoints());
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id)
  {
    double x[3], value[3];
    field->GetPoint(id, x);
    Linear(x, value);
    u->SetTuple(id, value);
  }
  field->GetPointData()->SetVectors(u);
  const int* extent = field->GetExtent();

  std::mt19937 random(20);
  double worst = 0.0;
  for (int sample = 0; sample < 500; ++sample)
  {
    double continuous[3], x[3], expected[3], got[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      std::uniform_real_distribution<double> along(extent[2 * axis], extent[2 * axis + 1]);
      continuous[axis] = along(random);
    }
    field->TransformContinuousIndexToPhysicalPoint(continuous, x);
    Linear(x, expected);
    vtkDeformationMeasures::InterpolateDisplacement(field, u, continuous, got);
    for (int row = 0; row < 3; ++row)
    {
      worst = std::max(worst, std::abs(got[row] - expected[row]));
    }
  }
  std::cout << "max |interpolated - linear| " << worst << "\n";
  DC_CHECK(worst < 1e-12);

  // Half a voxel beyond the last i (and before the first k): the face.
  const double beyond[3] = { extent[1] + 0.5, 2.25, extent[4] - 0.5 };
  const double face[3] = { double(extent[1]), 2.25, double(extent[4]) };
  double x[3], expected[3], got[3];
  field->TransformContinuousIndexToPhysicalPoint(face, x);
  Linear(x, expected);
  vtkDeformationMeasures::InterpolateDisplacement(field, u, beyond, got);
  for (int row = 0; row < 3; ++row)
  {
    DC_CHECK(std::abs(got[row] - expected[row]) < 1e-12);
  }
  return deformcast_testing::Result();
}
