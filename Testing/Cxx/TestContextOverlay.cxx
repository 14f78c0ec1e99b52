// Deformed-contour overlay (paper 3.2): the contours at t = 0 and at t = t1
// in the same frame, each in its own colour, the deformed ones as dynamic
// context (interest on |u|, below static context). Under a broad
// translation along x a ball's left rim shows dark at its place and green
// where p + t1 u(p) reaches it (u read from the field itself), each within
// half a voxel. The image: the knee with its shear's contours overlaid at
// t1 = 3, where the shear moves them.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkRegressionTestImage.h>

namespace
{
/// Along y = z = 32, the x where @a score of the colour peaks.
template <typename Score>
double Peak(DeformCastTestScene& scene, Score score)
{
  double best = -HUGE_VAL, bestX = 0.0;
  for (double x = 2.0; x < 32.0; x += 0.25)
  {
    const double point[3] = { x, 32.0, 32.0 };
    const double value = score(scene.ColorAt(point));
    if (value > best)
    {
      best = value;
      bestX = x;
    }
  }
  return bestX;
}
}

int TestContextOverlay(int argc, char* argv[])
{
  {
    DeformCastTestScene scene("fig2", 200);
    scene.Source->RemoveAllPrimitives();
    const double centre[3] = { 32.0, 32.0, 32.0 }, along[3] = { 1.0, 0.0, 0.0 };
    scene.Source->AddPrimitive(
      vtkSyntheticDeformationSource::TRANSLATION, centre, 4.0, 60.0, along);
    scene.Mapper->SetInputData(DeformCastBall(14.0, 0.8));
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(32.0, 32.0, 250.0);
    camera->SetFocalPoint(32.0, 32.0, 32.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(20.0);
    scene.Renderer->ResetCameraClippingRange();
    scene.Window->Render();
    auto darkness = [](const std::array<double, 3>& rgb) { return -rgb[1]; };
    const double still = Peak(scene, darkness);

    const double t1 = 2.0;
    scene.Property()->OverlayOn();
    scene.Property()->SetOverlayMorph(t1);
    scene.Property()->SetOverlayColor(0.0, 0.8, 0.0);
    scene.Window->Render();
    DC_CHECK(scene.Mapper->GetShaderVariant().Overlay);
    auto greenness = [](const std::array<double, 3>& rgb) { return rgb[1] - rgb[0]; };
    auto greyDarkness = [](const std::array<double, 3>& rgb)
    { return std::abs(rgb[1] - rgb[0]) < 0.05 ? 1.0 - rgb[0] : -1.0; };
    const double deformed = Peak(scene, greenness);
    const double undeformed = Peak(scene, greyDarkness);
    double expected = still;
    for (int iteration = 0; iteration < 20; ++iteration)
    {
      expected = still - t1 * DeformCastDisplacementX(scene.Source->GetOutput(), expected);
    }
    std::cout << "rim at t = 0: " << still << "; overlay: grey at " << undeformed << ", green at "
              << deformed << " (expected " << expected << ")\n";
    DC_CHECK_NEAR(undeformed, still, 0.5);
    DC_CHECK_NEAR(deformed, expected, 0.5);
  }

  DeformCastKneeScene knee;
  knee.Property()->OverlayOn();
  knee.Property()->SetOverlayMorph(3.0);
  knee.SideView();
  knee.Window->Render();
  const int result = vtkRegressionTestImage(knee.Window);
  return result == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
