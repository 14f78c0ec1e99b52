// Morphing (paper 3.2): the context is sampled at p + t u(p). Under a
// broad translation along x (about 3.7 voxels at the ball's rim) the
// silhouette of a ball seen along z moves: for t = -1, 0, 0.5, 1, 2 the
// left rim moves monotonically, each time to within half a voxel of the
// point p that solves p + t u(p) = (rim at t = 0), with u read from the
// field itself; and changing t rebuilds no shader and uploads nothing.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkPointData.h>

namespace
{
/// The darkest point of the left rim along y = z = 32, to a quarter voxel.
double LeftRim(DeformCastTestScene& scene)
{
  double darkestX = 0.0, darkest = 2.0;
  for (double x = 2.0; x < 32.0; x += 0.25)
  {
    const double point[3] = { x, 32.0, 32.0 };
    const double green = scene.ColorAt(point)[1];
    if (green < darkest)
    {
      darkest = green;
      darkestX = x;
    }
  }
  return darkestX;
}
}

int TestContextMorph(int, char*[])
{
  DeformCastTestScene scene("fig2", 200);
  scene.Source->RemoveAllPrimitives();
  const double centre[3] = { 32.0, 32.0, 32.0 }, along[3] = { 1.0, 0.0, 0.0 };
  scene.Source->AddPrimitive(vtkSyntheticDeformationSource::TRANSLATION, centre, 4.0, 60.0, along);
  scene.Mapper->SetInputData(DeformCastBall(14.0, 0.8));
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(32.0, 32.0, 250.0);
  camera->SetFocalPoint(32.0, 32.0, 32.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(20.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  const int fields = scene.Mapper->GetNumberOfFieldUploads();
  const int tables = scene.Mapper->GetNumberOfTableUploads();

  const double still = LeftRim(scene);
  vtkImageData* field = scene.Source->GetOutput();
  double previous = HUGE_VAL;
  for (double t : { -1.0, 0.0, 0.5, 1.0, 2.0 })
  {
    scene.Property()->SetMorph(t);
    scene.Window->Render();
    const double rim = LeftRim(scene);
    double expected = still;
    for (int iteration = 0; iteration < 20; ++iteration)
    {
      expected = still - t * DeformCastDisplacementX(field, expected);
    }
    std::cout << "t = " << t << ": left rim at x = " << rim << ", expected " << expected << "\n";
    DC_CHECK(rim < previous);
    DC_CHECK_NEAR(rim, expected, 0.5);
    previous = rim;
  }
  DC_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
  DC_CHECK(scene.Mapper->GetNumberOfFieldUploads() == fields);
  DC_CHECK(scene.Mapper->GetNumberOfTableUploads() == tables);
  return deformcast_testing::Result();
}
