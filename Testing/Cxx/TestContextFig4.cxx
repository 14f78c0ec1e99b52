// A figure-4-like combined view with the default parameters: the focus
// (growth blob in blue, the shear's growth and shrinkage at its flanks) in
// the static context of the knee's silhouettes, merged per sample by the
// interest functions (static context above focus). The blob's centre shows
// blue; a point on the leg's outline far from any feature shows contour.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"

#include <vtkRegressionTestImage.h>

int TestContextFig4(int argc, char* argv[])
{
  DeformCastKneeScene scene;
  scene.SideView();
  scene.Window->Render();
  const std::array<double, 3> blob = scene.ColorAt(scene.BlobCentre);
  std::cout << "blob centre: " << blob[0] << " " << blob[1] << " " << blob[2] << "\n";
  DC_CHECK(blob[2] > blob[0] + 0.2);
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
