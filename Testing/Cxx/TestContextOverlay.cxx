// Deformed-contour overlay (paper 3.2): the contours at t = 0 and at t = t1
// in the same frame, each in its own colour, the deformed ones as dynamic
// context (interest on |u|, below static context). Under a broad
// translation along x a ball's left rim shows dark at its place and green
// where p + t1 u(p) reaches it (u read from the field itself), each within
// half a voxel. The image: the knee with its shear's contours overlaid at
// t1 = 3, where the shear moves them.
#include "DeformCastKneeScene.h"
#include "DeformCastMorphScene.h"
#include "DeformCastTesting.h"

#include <vtkRegressionTestImage.h>

int TestContextOverlay(int argc, char* argv[])
{
  {
    DeformCastMorphScene scene;
    scene.Window->Render();
    auto darkness = [](const std::array<double, 3>& rgb) { return -rgb[1]; };
    const double still = scene.Peak(darkness);

    const double t1 = 2.0;
    scene.Property()->OverlayOn();
    scene.Property()->SetOverlayMorph(t1);
    scene.Property()->SetOverlayColor(0.0, 0.8, 0.0);
    scene.Window->Render();
    DC_CHECK(scene.Mapper->GetShaderVariant().Overlay);
    auto greenness = [](const std::array<double, 3>& rgb) { return rgb[1] - rgb[0]; };
    auto greyDarkness = [](const std::array<double, 3>& rgb)
    { return std::abs(rgb[1] - rgb[0]) < 0.05 ? 1.0 - rgb[0] : -1.0; };
    const double deformed = scene.Peak(greenness);
    const double undeformed = scene.Peak(greyDarkness);
    const double expected = scene.Morphed(still, t1);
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
