// Contours and lighting under a perspective camera close to the volume, where
// each sample's direction towards the camera comes from VTK's eye position
// (g_eyePosObj up to VTK 9.3.0, in_eyePosObjs since: a shader that reads
// the wrong one sees the eye at the origin and draws no silhouettes).
// - Contours of a ball of radius R = 20 seen from D = 100 along z: the
//   silhouette is the tangent cone's, a ring of radius f tan(asin(R / D))
//   pixels around the image centre (f the focal length in pixels): the dark
//   band covers that radius (at least half its darkest there), and the disc
//   inside 0.7 of it and the image beyond 1.15 of it stay clear.
// - A lit growth sphere under the headlight: the specular highlight (half
//   vector along the view direction) is the sphere's point facing the eye,
//   which projects to the image centre, within 1.5 pixels.
// The ring is compared with its baseline too.
#include "DeformCastSphereScene.h"
#include "DeformCastTesting.h"

#include <vtkLight.h>
#include <vtkRegressionTestImage.h>

#include <cmath>
#include <vector>

namespace
{
constexpr int Size = 300;
constexpr double ViewAngle = 30.0;
constexpr double Distance = 100.0;
constexpr double BallRadius = 20.0;

void LookFromDistance(DeformCastTestScene& scene, double distance)
{
  const double c = DeformCastSphereScene::Center;
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetViewAngle(ViewAngle);
  camera->SetFocalPoint(c, c, c);
  camera->SetPosition(c, c, c + distance);
  camera->SetViewUp(0.0, 1.0, 0.0);
  scene.Renderer->ResetCameraClippingRange(0.0, 64.0, 0.0, 64.0, 0.0, 64.0);
}

/// Mean darkness (255 - green) of the pixels at each whole radius from the
/// image centre.
std::vector<double> RadialDarkness(vtkUnsignedCharArray* pixels)
{
  std::vector<double> sum(Size, 0.0), count(Size, 0.0);
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const int r =
        static_cast<int>(std::lround(std::hypot(x + 0.5 - 0.5 * Size, y + 0.5 - 0.5 * Size)));
      sum[r] += 255.0 - pixels->GetValue(3 * (y * Size + x) + 1);
      count[r] += 1.0;
    }
  }
  for (int r = 0; r < Size; ++r)
  {
    sum[r] = count[r] > 0.0 ? sum[r] / count[r] : 0.0;
  }
  return sum;
}
}

int TestPerspectiveEyePosition(int argc, char* argv[])
{
  const double focal = 0.5 * Size / std::tan(0.5 * ViewAngle * M_PI / 180.0);

  // Lighting: the highlight of a growth sphere seen from close by.
  const double none[3] = { 0.0, 0.0, 0.0 };
  DeformCastSphereScene sphere(none);
  vtkDeformationVolumeProperty* lit = sphere.Property();
  lit->LightingOn();
  lit->SetAmbient(0.2);
  lit->SetDiffuse(0.5);
  lit->SetSpecular(0.8);
  lit->SetSpecularPower(40.0);
  sphere.Renderer->SetBackground(0.0, 0.0, 0.0);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  sphere.Renderer->RemoveAllLights();
  sphere.Renderer->AddLight(headlight);
  LookFromDistance(sphere, 60.0);
  sphere.Window->Render();
  const std::array<double, 2> offset = HighlightOffset(sphere.Pixels(), Size);
  const double c = DeformCastSphereScene::Center;
  const double front[3] = { c, c, c };
  const std::array<double, 3> rgb = sphere.ColorAt(front);
  std::cout << "highlight at " << offset[0] << ", " << offset[1]
            << " pixels from the centre, the centre's colour " << rgb[0] << " " << rgb[1] << " "
            << rgb[2] << "\n";
  DC_CHECK(rgb[0] + rgb[1] + rgb[2] > 1.5);
  DC_CHECK(std::abs(offset[0]) < 1.5 && std::abs(offset[1]) < 1.5);

  // Contours: a ball's silhouette, nothing inside it.
  DeformCastTestScene ball("fig2", Size);
  ball.Source->RemoveAllPrimitives();
  ball.Mapper->SetInputData(DeformCastBall(BallRadius, 0.8));
  ball.Property()->SetContourSharpness(4.0);
  LookFromDistance(ball, Distance);
  ball.Window->Render();
  DC_CHECK(ball.Mapper->GetShaderVariant().StaticContext);
  const std::vector<double> darkness = RadialDarkness(ball.Pixels());
  const double silhouette = focal * std::tan(std::asin(BallRadius / Distance));
  double darkest = 0.0, inside = 0.0, outside = 0.0;
  for (int r = 0; r < Size / 2; ++r)
  {
    darkest = std::max(darkest, darkness[r]);
    inside = r < 0.7 * silhouette ? std::max(inside, darkness[r]) : inside;
    outside = r > 1.15 * silhouette ? std::max(outside, darkness[r]) : outside;
  }
  const double atSilhouette = darkness[static_cast<int>(std::lround(silhouette))];
  std::cout << "silhouette expected at " << silhouette << " pixels: mean darkness there "
            << atSilhouette << " (darkest " << darkest << "), inside 0.7 of it at most " << inside
            << ", beyond 1.15 of it at most " << outside << "\n";
  DC_CHECK(darkest > 100.0);
  DC_CHECK(atSilhouette >= 0.5 * darkest);
  DC_CHECK(inside < 10.0 && outside < 10.0);
  const int result = vtkRegressionTestImage(ball.Window);
  return result == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
