// Paper fig. 3(a): the focus alone on the knee scene, the growth features
// of its field (the static context's weight is 0, so contours never win a
// sample): the blob beside the joint in the growth colour, blue, over a
// white background, and no grey silhouettes anywhere.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"

#include <vtkRegressionTestImage.h>

int TestFocusKneeFig3a(int argc, char* argv[])
{
  DeformCastKneeScene scene;
  scene.Property()->SetStaticContextWeight(0.0);
  scene.SideView();
  scene.Window->Render();
  DC_CHECK(scene.Mapper->GetShaderVariant().StaticContext);
  vtkSmartPointer<vtkUnsignedCharArray> pixels = scene.Pixels();
  vtkIdType grey = 0;
  vtkIdType blue = 0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    const int r = pixels->GetValue(3 * i), g = pixels->GetValue(3 * i + 1),
              b = pixels->GetValue(3 * i + 2);
    grey += std::abs(r - g) <= 8 && std::abs(g - b) <= 8 && g < 200;
    blue += b > r + 60 && b > g + 30;
  }
  std::cout << "grey pixels " << grey << ", blue pixels " << blue << "\n";
  DC_CHECK(grey == 0);
  DC_CHECK(blue > 100);
  const std::array<double, 3> blobColor = scene.ColorAt(scene.BlobCentre);
  DC_CHECK(blobColor[2] > blobColor[0] + 0.3);
  const double tibiaAxis[3] = { 76.8, 76.8, 40.0 };
  DC_CHECK(scene.ColorAt(tibiaAxis)[1] > 0.95);
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
