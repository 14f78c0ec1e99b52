// Growth, determinant, fold flag and magnitude evaluated by the GPU code
// path (Shaders/ functions, run by the GLSL harness at every voxel) equal
// vtkDeformationMeasures to 1e-4, for integer and fractional scales, on an
// anisotropic, rotated grid where boundaries, spacing and direction matter.
#include "DeformCastGlslHarness.h"
#include "DeformCastTesting.h"
#include "vtkDeformationMeasures.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cmath>

namespace
{
// A source, a sink and a twist with Gaussian falloffs, in physical units.
vtkSmartPointer<vtkImageData> MakeField()
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(24, 20, 16);
  field->SetSpacing(1.2, 0.9, 2.0);
  field->SetOrigin(5.0, -3.0, 10.0);
  const double c = std::cos(0.5), s = std::sin(0.5), cx = std::cos(0.3), sx = std::sin(0.3);
  const double direction[9] = { c, -s * cx, s * sx, s, c * cx, -c * sx, 0.0, sx, cx };
  field->SetDirectionMatrix(direction);
  vtkNew<vtkFloatArray> u;
  u->SetName("u");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(field->GetNumberOfPoints());
  double center[3];
  field->TransformContinuousIndexToPhysicalPoint(11.5, 9.5, 7.5, center);
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id)
  {
    double x[3];
    field->GetPoint(id, x);
    double value[3] = { 0.0, 0.0, 0.0 };
    const double offsets[2][3] = { { -6.0, 2.0, 1.0 }, { 6.0, -2.0, -1.0 } };
    for (int blob = 0; blob < 2; ++blob)
    {
      double r[3], r2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        r[k] = x[k] - center[k] - offsets[blob][k];
        r2 += r[k] * r[k];
      }
      const double strength = (blob == 0 ? 0.35 : -0.3) * std::exp(-r2 / (2.0 * 16.0));
      for (int k = 0; k < 3; ++k)
      {
        value[k] += strength * r[k];
      }
    }
    const double twist = 0.2 *
      std::exp(
        -((x[0] - center[0]) * (x[0] - center[0]) + (x[1] - center[1]) * (x[1] - center[1])) /
        50.0);
    value[0] += -twist * (x[1] - center[1]);
    value[1] += twist * (x[0] - center[0]);
    u->SetTuple(id, value);
  }
  field->GetPointData()->SetVectors(u);
  return field;
}

}

int TestGLSLAgreement(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestGLSLAgreement HARNESS KERNEL WORKDIR\n";
    return 1;
  }
  vtkSmartPointer<vtkImageData> field = MakeField();
  double largestGrowth = 0.0;
  for (double scale : { 1.0, 1.5, 2.0 })
  {
    std::vector<float> gpu;
    DC_CHECK(RunGlslHarness(argv[1], argv[2], argv[3], "agreement", field, scale, gpu));
    vtkSmartPointer<vtkImageData> reference = CpuReferenceMeasures(field, scale);
    vtkPointData* measures = reference->GetPointData();
    vtkDataArray* growth = measures->GetArray(vtkDeformationMeasures::GrowthArrayName());
    vtkDataArray* determinant = measures->GetArray(vtkDeformationMeasures::DeterminantArrayName());
    vtkDataArray* folds = measures->GetArray(vtkDeformationMeasures::FoldMaskArrayName());
    vtkDataArray* magnitude = measures->GetArray(vtkDeformationMeasures::MagnitudeArrayName());
    double worstGrowth = 0.0, worstDeterminant = 0.0, worstMagnitude = 0.0;
    for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
    {
      const float* sample = &gpu[4 * i];
      worstGrowth = std::max(worstGrowth, std::abs(sample[0] - growth->GetComponent(i, 0)));
      worstDeterminant =
        std::max(worstDeterminant, std::abs(1.0 + sample[1] - determinant->GetComponent(i, 0)));
      worstMagnitude =
        std::max(worstMagnitude, std::abs(sample[3] - magnitude->GetComponent(i, 0)));
      largestGrowth = std::max(largestGrowth, std::abs(growth->GetComponent(i, 0)));
      DC_CHECK(sample[2] == folds->GetComponent(i, 0));
    }
    std::cout << "h = " << scale << ": max |g_gpu - g_cpu| = " << worstGrowth
              << ", max |det_gpu - det_cpu| = " << worstDeterminant
              << ", max ||u|_gpu - |u|_cpu| = " << worstMagnitude << "\n";
    DC_CHECK_NEAR(worstGrowth, 0.0, 1e-4);
    DC_CHECK_NEAR(worstDeterminant, 0.0, 1e-4);
    DC_CHECK_NEAR(worstMagnitude, 0.0, 1e-4);
  }
  // The field must exercise the measure, not agree on zeros.
  DC_CHECK(largestGrowth > 0.2);
  return deformcast_testing::Result();
}
