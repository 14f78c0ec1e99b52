// Morphing (paper 3.2): the context is sampled at p + t u(p). Under a
// broad translation along x (about 3.7 voxels at the ball's rim) the
// silhouette of a ball seen along z moves: for t = -1, 0, 0.5, 1, 2 the
// left rim moves monotonically, each time to within half a voxel of the
// point p that solves p + t u(p) = (rim at t = 0), with u read from the
// field itself; and changing t rebuilds no shader and uploads nothing.
#include "DeformCastMorphScene.h"
#include "DeformCastTesting.h"

int TestContextMorph(int, char*[])
{
  DeformCastMorphScene scene;
  scene.Window->Render();
  const int builds = scene.Mapper->GetNumberOfShaderBuilds();
  const int fields = scene.Mapper->GetNumberOfFieldUploads();
  const int tables = scene.Mapper->GetNumberOfTableUploads();

  // The left rim is where the contour is darkest.
  auto darkness = [](const std::array<double, 3>& rgb) { return -rgb[1]; };
  const double still = scene.Peak(darkness);
  double previous = HUGE_VAL;
  for (double t : { -1.0, 0.0, 0.5, 1.0, 2.0 })
  {
    scene.Property()->SetMorph(t);
    scene.Window->Render();
    const double rim = scene.Peak(darkness);
    const double expected = scene.Morphed(still, t);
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
