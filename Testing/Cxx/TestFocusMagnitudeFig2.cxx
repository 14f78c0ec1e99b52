// Paper fig. 2(a): displacement magnitude of the fig2 field in orange: all
// four primitives show, the rotation as a ring around its still axis, but
// not what kind of deformation each is.
#include "DeformCastTestScene.h"

#include <vtkRegressionTestImage.h>

int TestFocusMagnitudeFig2(int argc, char* argv[])
{
  DeformCastTestScene scene;
  scene.Property()->SetFocusMeasureToMagnitude();
  scene.ResetCamera();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}
