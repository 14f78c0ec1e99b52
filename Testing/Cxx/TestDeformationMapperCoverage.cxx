// With a scalar volume and a field on partly overlapping grids, the rays
// cover the union of both boxes: a transparent scalar whose box cuts
// through the sink changes nothing in the picture of the field alone (the
// sink was cut by a straight edge when rays covered the scalar only), and
// the mapper warns about the partial overlap. A scalar that contains the
// field is neither padded nor warned about, nor is one beside an empty
// field; padding keeps the scalar range.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"
#include "vtkDeformationMessageCapture.h"

#include <vtkFloatArray.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

namespace
{
/// A scalar on its own grid, 1 + x / 100 at physical x.
vtkSmartPointer<vtkImageData> Scalar(
  const int dimensions[3], const double spacing[3], const double origin[3])
{
  auto scalar = vtkSmartPointer<vtkImageData>::New();
  scalar->SetDimensions(dimensions[0], dimensions[1], dimensions[2]);
  scalar->SetSpacing(spacing[0], spacing[1], spacing[2]);
  scalar->SetOrigin(origin[0], origin[1], origin[2]);
  vtkNew<vtkFloatArray> values;
  values->SetName("anatomy");
  values->SetNumberOfTuples(scalar->GetNumberOfPoints());
  for (vtkIdType id = 0; id < scalar->GetNumberOfPoints(); ++id)
  {
    double x[3];
    scalar->GetPoint(id, x);
    values->SetValue(id, static_cast<float>(1.0 + x[0] / 100.0));
  }
  scalar->GetPointData()->SetScalars(values);
  return scalar;
}

bool Yellowish(const std::array<double, 3>& rgb)
{
  return rgb[0] > rgb[2] + 0.2 && rgb[1] > rgb[2] + 0.2;
}
}

int TestDeformationMapperCoverage(int, char*[])
{
  DeformCastTestScene scene("fig2", 150);
  scene.Renderer->ResetCamera(0.0, 63.0, 0.0, 63.0, 0.0, 63.0);
  scene.Renderer->GetActiveCamera()->Zoom(1.5);
  scene.Window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> reference = scene.Pixels();
  const double sinkEdge[3] = { 50.0, 46.0, 32.0 };
  DC_CHECK(Yellowish(scene.ColorAt(sinkEdge)));

  // x from -5 to 40: the box ends inside the sink at x = 46 (and reaches
  // beyond the field on the other sides).
  const int dimensions[3] = { 31, 48, 48 };
  const double spacing[3] = { 1.5, 1.5, 1.5 }, origin[3] = { -5.0, -3.0, -4.0 };
  vtkSmartPointer<vtkImageData> scalar = Scalar(dimensions, spacing, origin);
  scene.Mapper->SetInputData(scalar);
  // The ramp's contours would show; VTK's own (transparent) rendering of it
  // is what must leave the picture alone.
  scene.Property()->StaticContextOff();
  scene.Property()->ScalarTransferFunctionOn();
  vtkNew<vtkPiecewiseFunction> none;
  none->AddPoint(0.0, 0.0);
  none->AddPoint(2.0, 0.0);
  scene.Volume->GetProperty()->SetScalarOpacity(none);
  std::string warning;
  {
    vtkDeformationMessageCapture capture;
    scene.Window->Render();
    DC_CHECK(!capture.HasError());
    warning = capture.GetFirstMessage();
  }
  std::cout << "warning: " << warning << "\n";
  DC_CHECK(warning.find("overlap only partly") != std::string::npos);
  const double difference = FractionDiffering(scene.Pixels(), reference, 24);
  std::cout << "partly overlapping scalar: " << difference << " of channels differ by > 24\n";
  DC_CHECK(difference < 0.01);
  DC_CHECK(Yellowish(scene.ColorAt(sinkEdge)));

  // The padded volume keeps the scalar's grid and range.
  auto padded = vtkImageData::SafeDownCast(scene.Mapper->GetInput());
  DC_CHECK(padded != nullptr);
  if (padded)
  {
    const int* extent = padded->GetExtent();
    std::cout << "padded extent: " << extent[0] << " " << extent[1] << " " << extent[2] << " "
              << extent[3] << " " << extent[4] << " " << extent[5] << "\n";
    // The field's x = 63 is scalar index (63 + 5) / 1.5 = 45.3: 46 voxels.
    DC_CHECK(extent[0] == 0 && extent[1] == 46 && extent[2] == 0 && extent[3] == 47);
    DC_CHECK_NEAR(padded->GetSpacing()[0], 1.5, 0.0);
    DC_CHECK_NEAR(padded->GetOrigin()[0], -5.0, 0.0);
    double range[2], paddedRange[2];
    scalar->GetPointData()->GetScalars()->GetRange(range);
    padded->GetPointData()->GetScalars()->GetRange(paddedRange);
    DC_CHECK_NEAR(paddedRange[0], range[0], 0.0);
    DC_CHECK_NEAR(paddedRange[1], range[1], 0.0);
    DC_CHECK_NEAR(padded->GetScalarComponentAsDouble(40, 10, 10, 0), range[0], 0.0);
    DC_CHECK_NEAR(padded->GetScalarComponentAsDouble(20, 10, 10, 0),
      scalar->GetScalarComponentAsDouble(20, 10, 10, 0), 0.0);
  }

  // A scalar around the whole field: no padding, no warning.
  const int around[3] = { 50, 50, 50 };
  scene.Mapper->SetInputData(Scalar(around, spacing, origin));
  {
    vtkDeformationMessageCapture capture;
    scene.Window->Render();
    DC_CHECK(capture.GetFirstMessage().empty());
  }
  padded = vtkImageData::SafeDownCast(scene.Mapper->GetInput());
  DC_CHECK(padded && padded->GetExtent()[1] == 49 && padded->GetExtent()[0] == 0);
  DC_CHECK(FractionDiffering(scene.Pixels(), reference, 24) < 0.01);

  // A field without a grid: the mapper reports it, nothing is padded.
  vtkNew<vtkImageData> empty;
  scene.Mapper->SetFieldInputData(empty);
  {
    vtkDeformationMessageCapture capture;
    scene.Window->Render();
    DC_CHECK(capture.HasError());
  }
  padded = vtkImageData::SafeDownCast(scene.Mapper->GetInput());
  DC_CHECK(padded && padded->GetExtent()[1] == 49 && padded->GetExtent()[0] == 0);
  return deformcast_testing::Result();
}
