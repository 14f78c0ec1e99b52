// Empty-space skipping changes no pixel: each scene is rendered with the
// skipping variant and without it, and the two images agree within 1/255
// per channel, in at most 0.1 % of the channels at all (what float round-off
// of the advanced ray position can move),
// on fig. 2's growth at h = 1 and, jittered, at h = 2.5, its Gaussian growth
// and its |u|, the knee's growth, fig. 2 among opaque geometry, with a
// clipping plane, in the coverage of a scalar volume on another grid
// with contours off (the rays then cross both grids), and beside VTK's own
// rendering of a scalar on a rotated grid, whose background its opacity
// hides (the skip grid bounds it, vtkDeformationScalarVisibility), with and
// without VTK's binary mask over part of it, and the focus alone within that
// mask (the blocks the mask closes are skipped). Within the mask a sample
// that round-off moves across the mask's edge is drawn or skipped whole, so
// there the images agree within 4/255 (VTK 9.6 differs by 2 in 3 channels).
// Every image shows features, and the mapper compiled what each render
// asked for.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkActor.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageThreshold.h>
#include <vtkMath.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>

#include <functional>

namespace
{
void AddGeometry(vtkRenderer* renderer)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(18.0, 18.0, 32.0);
  sphere->SetRadius(10.0);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  renderer->AddActor(sphereActor);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(30.0, 30.0, 32.0);
  plane->SetPoint1(62.0, 30.0, 32.0);
  plane->SetPoint2(30.0, 62.0, 32.0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(planeMapper);
  renderer->AddActor(planeActor);
}

/// VTK's binary mask on @a grid's points: 255 on the side x + y < 60 mm of
/// a plane through the field's features, 0 beyond it.
vtkSmartPointer<vtkImageData> HalfSpaceMask(vtkImageData* grid)
{
  vtkNew<vtkImageData> distance;
  distance->CopyStructure(grid);
  distance->AllocateScalars(VTK_FLOAT, 1);
  for (vtkIdType i = 0; i < distance->GetNumberOfPoints(); ++i)
  {
    double x[3];
    distance->GetPoint(i, x);
    distance->GetPointData()->GetScalars()->SetTuple1(i, x[0] + x[1]);
  }
  vtkNew<vtkImageThreshold> inside;
  inside->SetInputData(distance);
  inside->ThresholdByLower(60.0);
  inside->SetInValue(255);
  inside->SetOutValue(0);
  inside->SetOutputScalarTypeToUnsignedChar();
  inside->Update();
  return inside->GetOutput();
}

int CountFeaturePixels(vtkUnsignedCharArray* pixels)
{
  int count = 0;
  for (vtkIdType i = 0; i + 2 < pixels->GetNumberOfValues(); i += 3)
  {
    count +=
      pixels->GetValue(i) < 240 || pixels->GetValue(i + 1) < 240 || pixels->GetValue(i + 2) < 240;
  }
  return count;
}

void Compare(const std::string& name, const std::string& preset,
  const std::function<void(DeformCastTestScene&)>& configure, int tolerance = 1)
{
  vtkSmartPointer<vtkUnsignedCharArray> images[2];
  for (int skipping = 0; skipping < 2; ++skipping)
  {
    DeformCastTestScene scene(preset, 200);
    configure(scene);
    scene.Property()->SetEmptySpaceSkipping(skipping == 1);
    scene.ResetCamera();
    scene.Window->Render();
    DC_CHECK(scene.Mapper->GetShaderVariant().Skipping == (skipping == 1));
    images[skipping] = scene.Pixels();
  }
  int largest = 0;
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < images[0]->GetNumberOfValues(); ++i)
  {
    const int difference = std::abs(int(images[0]->GetValue(i)) - int(images[1]->GetValue(i)));
    largest = std::max(largest, difference);
    differing += difference > 0;
  }
  const int features = CountFeaturePixels(images[0]);
  std::cout << name << ": " << features << " feature pixels, " << differing
            << " channels differ, by at most " << largest << "\n";
  DC_CHECK(features > 500);
  DC_CHECK(largest <= tolerance);
  DC_CHECK(differing * 1000 <= images[0]->GetNumberOfValues());
}
}

int TestSkippingAgreement(int, char*[])
{
  Compare("fig2 growth h=1", "fig2", [](DeformCastTestScene&) {});
  Compare("fig2 growth h=2.5 jittered", "fig2",
    [](DeformCastTestScene& scene)
    {
      scene.Property()->SetScale(2.5);
      scene.Mapper->UseJitteringOn();
    });
  Compare("fig2 growth gaussian", "fig2",
    [](DeformCastTestScene& scene)
    { scene.Property()->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN); });
  Compare("fig2 magnitude", "fig2",
    [](DeformCastTestScene& scene) { scene.Property()->SetFocusMeasureToMagnitude(); });
  Compare("knee growth", "knee", [](DeformCastTestScene&) {});
  Compare(
    "fig2 with geometry", "fig2", [](DeformCastTestScene& scene) { AddGeometry(scene.Renderer); });
  Compare("fig2 clipped", "fig2",
    [](DeformCastTestScene& scene)
    {
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(32.0, 32.0, 30.0);
      plane->SetNormal(0.3, 0.2, 1.0);
      vtkNew<vtkPlaneCollection> planes;
      planes->AddItem(plane);
      scene.Mapper->SetClippingPlanes(planes);
    });
  Compare("fig2 over a scalar on another grid", "fig2",
    [](DeformCastTestScene& scene)
    {
      vtkSmartPointer<vtkImageData> ball = DeformCastBall(20.0, 2.0);
      ball->SetSpacing(1.1, 1.1, 1.1);
      ball->SetOrigin(-3.0, -2.0, -4.0);
      scene.Mapper->SetInputData(ball);
      scene.Property()->StaticContextOff();
    });
  // Beside VTK's own rendering of a scalar on a rotated, shifted grid,
  // which hides its background: the rays skip where neither may show.
  auto besideScalar = [](DeformCastTestScene& scene, double hiddenBelow)
  {
    vtkSmartPointer<vtkImageData> ball = DeformCastBall(20.0, 2.0);
    ball->SetSpacing(1.1, 1.1, 1.1);
    ball->SetOrigin(-3.0, -2.0, -4.0);
    const double angle = vtkMath::RadiansFromDegrees(20.0);
    ball->SetDirectionMatrix(
      std::cos(angle), -std::sin(angle), 0.0, std::sin(angle), std::cos(angle), 0.0, 0.0, 0.0, 1.0);
    scene.Mapper->SetInputData(ball);
    scene.Property()->StaticContextOff();
    scene.Property()->ScalarTransferFunctionOn();
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(hiddenBelow, 0.0);
    opacity->AddPoint(1.0, 0.05);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, 0.2, 0.2, 0.2);
    color->AddRGBPoint(1.0, 0.6, 0.6, 0.6);
    scene.Volume->GetProperty()->SetScalarOpacity(opacity);
    scene.Volume->GetProperty()->SetColor(color);
  };
  Compare("fig2 beside VTK's scalar on a rotated grid", "fig2",
    [&](DeformCastTestScene& scene) { besideScalar(scene, 0.5); });
  // VTK's mask lies on the volume VTK samples: the scalar's own grid where
  // it covers the field.
  auto masked = [](DeformCastTestScene& scene)
  {
    vtkSmartPointer<vtkImageData> ball = DeformCastBall(20.0, 2.0);
    scene.Mapper->SetInputData(ball);
    scene.Mapper->SetMaskInput(HalfSpaceMask(ball));
    scene.Mapper->SetMaskTypeToBinary();
  };
  // One sample at the mask's edge: drawn or skipped whole.
  const int maskEdge = 4;
  Compare(
    "fig2 beside VTK's scalar, within a binary mask", "fig2",
    [&](DeformCastTestScene& scene)
    {
      besideScalar(scene, 0.5);
      masked(scene);
    },
    maskEdge);
  Compare(
    "fig2 within a binary mask, the scalar not drawn", "fig2",
    [&](DeformCastTestScene& scene)
    {
      besideScalar(scene, 0.5);
      scene.Property()->ScalarTransferFunctionOff();
      masked(scene);
    },
    maskEdge);
  int maskCounts[2][3];
  for (int withMask = 0; withMask < 2; ++withMask)
  {
    DeformCastTestScene scene("fig2", 64);
    besideScalar(scene, 0.5);
    if (withMask)
    {
      masked(scene);
    }
    scene.ResetCamera();
    DC_CHECK(scene.RenderErrors().empty());
    scene.Mapper->GetSkipGridCounts(
      maskCounts[withMask][0], maskCounts[withMask][1], maskCounts[withMask][2]);
  }
  std::cout << "blocks beside the scalar: " << maskCounts[0][1] << " may show, " << maskCounts[1][1]
            << " within the mask\n";
  DC_CHECK(maskCounts[1][1] < maskCounts[0][1] && maskCounts[1][1] > 0);
  int counts[2][3];
  for (int hidden = 0; hidden < 2; ++hidden)
  {
    DeformCastTestScene scene("fig2", 64);
    besideScalar(scene, hidden ? 0.5 : 0.0);
    scene.ResetCamera();
    DC_CHECK(scene.RenderErrors().empty());
    DC_CHECK(scene.Mapper->GetShaderVariant().Skipping);
    scene.Mapper->GetSkipGridCounts(counts[hidden][0], counts[hidden][1], counts[hidden][2]);
  }
  std::cout << "blocks beside the scalar: " << counts[0][1] << " of " << counts[0][0]
            << " may show with its background shown, " << counts[1][1] << " with it hidden\n";
  // Opacity above zero from 0 up shows every block the ball's grid reaches;
  // hidden below 0.5, the blocks outside the ball stay skipped.
  DC_CHECK(counts[1][1] < counts[0][1] && counts[1][1] > 0);
  return deformcast_testing::Result();
}
