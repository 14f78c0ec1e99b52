// Paper fig. 3(b): static context alone, thin dark silhouettes of the
// knee's tissue boundaries where they are seen edge-on (the focus weight
// is 0, so it never wins a sample). Every pixel is grey, some are dark,
// most stay background (the lines are thin), and the tibia's axis, where
// its surfaces face the camera, shows no contour.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"

#include <vtkRegressionTestImage.h>

int TestStaticContextFig3b(int argc, char* argv[])
{
  DeformCastKneeScene scene;
  scene.Property()->SetFocusWeight(0.0);
  scene.SideView();
  scene.Window->Render();
  DC_CHECK(scene.Mapper->GetShaderVariant().StaticContext);
  DC_CHECK(!scene.Mapper->GetShaderVariant().ScalarContext);
  vtkSmartPointer<vtkUnsignedCharArray> pixels = scene.Pixels();
  int darkest = 255;
  vtkIdType drawn = 0;
  bool grey = true;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    const int r = pixels->GetValue(3 * i), g = pixels->GetValue(3 * i + 1),
              b = pixels->GetValue(3 * i + 2);
    grey = grey && std::abs(r - g) <= 8 && std::abs(g - b) <= 8;
    darkest = std::min(darkest, g);
    drawn += g < 230;
  }
  const double drawnFraction = static_cast<double>(drawn) / pixels->GetNumberOfTuples();
  std::cout << "darkest " << darkest << ", drawn fraction " << drawnFraction << "\n";
  DC_CHECK(grey);
  DC_CHECK(darkest < 100);
  DC_CHECK(drawnFraction > 0.02 && drawnFraction < 0.2);
  const double tibiaAxis[3] = { 76.8, 76.8, 40.0 };
  DC_CHECK(scene.ColorAt(tibiaAxis)[1] > 0.9);
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
