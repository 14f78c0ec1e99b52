// A spherical growth feature seen head-on: a SOURCE blob at the centre of
// 64^3 (1 mm), optionally carried by a uniform translation, under a parallel
// camera looking down -z with +y up, so image x and y are world x and y and
// the feature's front pole faces the viewer. The stripe and lighting tests
// share it.
#ifndef DeformCastSphereScene_h
#define DeformCastSphereScene_h

#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkCamera.h>

struct DeformCastSphereScene : DeformCastTestScene
{
  static constexpr double Center = 31.5;

  /// @a translation in mm, in the xy-plane (zero for none).
  explicit DeformCastSphereScene(const double translation[3])
    : DeformCastTestScene("fig2", 300)
  {
    this->Source->RemoveAllPrimitives();
    this->Source->SetDimensions(64, 64, 64);
    this->Source->SetSpacing(1.0, 1.0, 1.0);
    this->Source->SetOrigin(0.0, 0.0, 0.0);
    const double center[3] = { Center, Center, Center };
    this->Source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, center, 0.25, 8.0, nullptr);
    const double length = std::sqrt(translation[0] * translation[0] +
      translation[1] * translation[1] + translation[2] * translation[2]);
    if (length > 0.0)
    {
      // A falloff far wider than the volume: the same u everywhere, no growth.
      this->Source->AddPrimitive(
        vtkSyntheticDeformationSource::TRANSLATION, center, length, 1.0e4, translation);
    }
    this->Property()->SetLimbDarkening(0.0);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(Center, Center, Center);
    camera->SetPosition(Center, Center, Center + 200.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(16.0);
    this->Renderer->ResetCameraClippingRange(0.0, 64.0, 0.0, 64.0, 0.0, 64.0);
  }

  /// Pixels per mm on screen.
  double PixelsPerMillimetre() const { return 300.0 / (2.0 * 16.0); }
};

/// Centroid (pixels from the image centre) of the pixels brighter than 95%
/// of the brightest (on a black background, the highlight).
inline std::array<double, 2> HighlightOffset(vtkUnsignedCharArray* pixels, int size)
{
  auto brightness = [&](vtkIdType p)
  { return pixels->GetValue(3 * p) + pixels->GetValue(3 * p + 1) + pixels->GetValue(3 * p + 2); };
  int brightest = 0;
  for (vtkIdType p = 0; p < size * size; ++p)
  {
    brightest = std::max(brightest, brightness(p));
  }
  double sx = 0.0, sy = 0.0, count = 0.0;
  for (vtkIdType p = 0; p < size * size; ++p)
  {
    if (brightness(p) >= 0.95 * brightest)
    {
      sx += p % size;
      sy += p / size;
      count += 1.0;
    }
  }
  return { sx / count - 0.5 * size, sy / count - 0.5 * size };
}

#endif
