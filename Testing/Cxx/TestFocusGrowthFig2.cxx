// Paper fig. 2(b): growth features of the fig2 field, yellow shrinkage (the
// sink) and blue growth (the source); the rotation and the translation move
// tissue without changing its volume and stay invisible.
#include "DeformCastTestScene.h"

#include <vtkRegressionTestImage.h>

int TestFocusGrowthFig2(int argc, char* argv[])
{
  DeformCastTestScene scene;
  scene.ResetCamera();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}
