// Phong lighting follows the renderer's light: on a spherical growth
// feature seen head-on, a directional scene light from the upper right puts
// the highlight right of and above the centre, near where the half vector
// H = normalize(L + V) meets the sphere; moved to the upper left, the
// highlight moves left. The headlight puts it at the centre.
#include "DeformCastSphereScene.h"

#include <vtkLight.h>

namespace
{
std::array<double, 2> RenderHighlight(DeformCastSphereScene& scene, vtkLight* light)
{
  scene.Renderer->RemoveAllLights();
  scene.Renderer->AddLight(light);
  scene.Window->Render();
  return HighlightOffset(scene.Pixels(), 300);
}
}

int TestLightingFollowsLight(int, char*[])
{
  const double none[3] = { 0.0, 0.0, 0.0 };
  DeformCastSphereScene scene(none);
  vtkDeformationVolumeProperty* property = scene.Property();
  property->LightingOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.5);
  property->SetSpecular(0.8);
  property->SetSpecularPower(40.0);
  scene.Renderer->SetBackground(0.0, 0.0, 0.0);
  const double c = DeformCastSphereScene::Center;

  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  const std::array<double, 2> centred = RenderHighlight(scene, headlight);

  vtkNew<vtkLight> right;
  right->SetLightTypeToSceneLight();
  right->SetPosition(c + 100.0, c + 100.0, c + 141.4);
  right->SetFocalPoint(c, c, c);
  const std::array<double, 2> toRight = RenderHighlight(scene, right);

  vtkNew<vtkLight> left;
  left->SetLightTypeToSceneLight();
  left->SetPosition(c - 100.0, c + 100.0, c + 141.4);
  left->SetFocalPoint(c, c, c);
  const std::array<double, 2> toLeft = RenderHighlight(scene, left);

  std::cout << "highlight offsets (pixels): headlight " << centred[0] << ", " << centred[1]
            << "; light upper right " << toRight[0] << ", " << toRight[1]
            << "; light upper left " << toLeft[0] << ", " << toLeft[1] << "\n";
  // L = (0.5, 0.5, 0.707), V = z: H's x and y are 0.27 each, so the
  // highlight sits 0.27 R off centre on a sphere of radius R.
  const double expected = 0.27 * 9.0 * scene.PixelsPerMillimetre();
  std::cout << "expected |offset| per axis about " << expected << " pixels\n";
  DC_CHECK(std::abs(centred[0]) < 0.3 * expected && std::abs(centred[1]) < 0.3 * expected);
  DC_CHECK(toRight[0] > 0.5 * expected && toRight[0] < 2.0 * expected);
  DC_CHECK(toRight[1] > 0.5 * expected && toRight[1] < 2.0 * expected);
  DC_CHECK(toLeft[0] < -0.5 * expected && toLeft[0] > -2.0 * expected);
  DC_CHECK(toLeft[1] > 0.5 * expected && toLeft[1] < 2.0 * expected);
  return deformcast_testing::Result();
}
