// The exact B-spline's skip-grid bounds (vtkDeformationBSplineBounds)
// against brute force: for an affine + cubic B-spline chain on a rotated,
// anisotropic node grid drawn over a field grid of its own, and for a
// B-spline that folds, du/dx and det J - 1 at 200 random positions of
// every box the skip grid asks about (a sub-block and a voxel beyond it)
// must lie within the box's bounds. The skip grid takes the tighter of the
// det J bound and interval arithmetic over du/dx's ranges; together they
// must not be vacuous: where the chain's det J stays well above 0 they
// exclude folds in every box, and the folding B-spline's boxes do not all
// exclude them.
#include "DeformCastTesting.h"
#include "DeformationInterval.h"
#include "vtkDeformationBSplineBounds.h"
#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationBSplineTexture.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationSkipGrid.h"

#include <vtkFloatArray.h>
#include <vtkGeneralTransform.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTransform.h>

#include <cmath>
#include <vector>

namespace
{
/// Nodes 10-12 mm apart on a rotated grid: a smooth field of @a amplitude
/// mm (waves some 90 mm long), or one alternating node by node.
vtkSmartPointer<vtkDeformationBSplineTransform> MakeBSpline(double amplitude, bool alternate)
{
  vtkNew<vtkImageData> nodes;
  nodes->SetDimensions(12, 11, 10);
  nodes->SetSpacing(10.0, 11.0, 12.0);
  nodes->SetOrigin(-30.0, -40.0, -40.0);
  const double direction[9] = { 0.9396926, -0.3420201, 0.0, 0.3420201, 0.9396926, 0.0, 0.0, 0.0,
    1.0 };
  nodes->SetDirectionMatrix(direction);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(3);
  values->SetNumberOfTuples(nodes->GetNumberOfPoints());
  for (vtkIdType node = 0; node < nodes->GetNumberOfPoints(); ++node)
  {
    double x[3];
    nodes->GetPoint(node, x);
    for (int c = 0; c < 3; ++c)
    {
      const double wave =
        std::sin(x[0] / 14.0 + c) * std::cos(x[1] / 16.0) * std::sin(x[2] / 18.0 + 0.5 * c);
      values->SetComponent(node, c, amplitude * (alternate ? (node % 2 ? 1.0 : -1.0) : wave));
    }
  }
  nodes->GetPointData()->SetVectors(values);
  auto bspline = vtkSmartPointer<vtkDeformationBSplineTransform>::New();
  bspline->SetCoefficients(nodes);
  return bspline;
}

struct Counts
{
  int Boxes = 0;
  int FoldsExcluded = 0;
  int FoldsExcludedByEntries = 0;
  int FoldsExcludedByBoth = 0;
};

/// Checks the bounds of @a bspline (after an affine) over a 30 x 26 x 22 field grid.
Counts CheckBounds(vtkDeformationBSplineTransform* bspline)
{
  vtkNew<vtkTransform> affine;
  affine->RotateWXYZ(10.0, 0.2, 0.4, 1.0);
  affine->Scale(1.05, 0.97, 1.0);
  vtkNew<vtkGeneralTransform> transform;
  transform->PostMultiply();
  transform->Concatenate(affine);
  transform->Concatenate(bspline);
  transform->Update();
  vtkNew<vtkDeformationBSplineChain> chain;
  DC_CHECK(chain->SetTransform(transform));
  vtkNew<vtkImageData> field;
  field->SetDimensions(30, 26, 22);
  field->SetSpacing(1.5, 1.8, 2.2);
  field->SetOrigin(4.0, 2.0, 3.0);
  vtkDeformationBSplineTexture::ChainUniforms uniforms;
  vtkDeformationBSplineTexture::ComposeUniforms(chain, field, uniforms);
  vtkImageData* coefficients = bspline->GetCoefficients();
  vtkDataArray* array = coefficients->GetPointData()->GetVectors();
  std::vector<float> values(3 * array->GetNumberOfTuples());
  for (size_t i = 0; i < values.size(); ++i)
  {
    values[i] = static_cast<float>(array->GetComponent(i / 3, i % 3));
  }
  vtkDeformationBSplineBounds bounds;
  const int* dimensions = field->GetDimensions();
  bounds.Compute(chain, dimensions, uniforms.Rows, values, coefficients->GetDimensions(),
    bspline->GetSplineOrder(), false);

  Counts counts;
  vtkNew<vtkMinimalStandardRandomSequence> random;
  constexpr int piece = vtkDeformationSkipGrid::SubBlockSize;
  for (int z = 0; z < dimensions[2]; z += piece)
    for (int y = 0; y < dimensions[1]; y += piece)
      for (int x = 0; x < dimensions[0]; x += piece)
      {
        const int start[3] = { x, y, z };
        int low[3], high[3];
        for (int axis = 0; axis < 3; ++axis)
        {
          low[axis] = std::max(start[axis] - 1, 0);
          high[axis] = std::min(start[axis] + piece, dimensions[axis] - 1);
        }
        double lowest[9], highest[9], determinant[2];
        bounds.BoundGradient(low, high, lowest, highest, determinant);
        deformcast::Interval m[3][3];
        for (int e = 0; e < 9; ++e)
        {
          m[e / 3][e % 3] = { lowest[e], highest[e] };
        }
        ++counts.Boxes;
        counts.FoldsExcluded += determinant[0] > -1.0;
        const double byEntries = deformcast::DeterminantMinusOne(m).Low;
        counts.FoldsExcludedByEntries += byEntries > -1.0;
        counts.FoldsExcludedByBoth += std::max(byEntries, determinant[0]) > -1.0;
        for (int sample = 0; sample < 200; ++sample)
        {
          double index[3], point[3], gradient[3][3];
          for (int axis = 0; axis < 3; ++axis)
          {
            random->Next();
            index[axis] = random->GetRangeValue(low[axis], high[axis]);
          }
          field->TransformContinuousIndexToPhysicalPoint(index, point);
          chain->ChainDisplacementGradient(point, gradient);
          for (int e = 0; e < 9; ++e)
          {
            const double value = gradient[e / 3][e % 3];
            DC_CHECK(value >= lowest[e] - 1e-9 && value <= highest[e] + 1e-9);
          }
          double jacobian[3][3];
          for (int e = 0; e < 9; ++e)
          {
            jacobian[e / 3][e % 3] = gradient[e / 3][e % 3] + (e / 3 == e % 3);
          }
          const double d = vtkMath::Determinant3x3(jacobian) - 1.0;
          DC_CHECK(d >= determinant[0] - 1e-9 && d <= determinant[1] + 1e-9);
        }
      }
  std::cout << counts.Boxes << " boxes: folds excluded by the det J bound in "
            << counts.FoldsExcluded << ", by du/dx's ranges in " << counts.FoldsExcludedByEntries
            << ", by both in " << counts.FoldsExcludedByBoth << "\n";
  return counts;
}
}

int TestBSplineBounds(int, char*[])
{
  // Up to 3 mm, du/dx up to about 0.2: det J well above 0.
  const Counts smooth = CheckBounds(MakeBSpline(3.0, false));
  DC_CHECK(smooth.FoldsExcludedByBoth == smooth.Boxes);
  const Counts folding = CheckBounds(MakeBSpline(8.0, true));
  DC_CHECK(folding.FoldsExcludedByBoth < folding.Boxes);
  return deformcast_testing::Result();
}
