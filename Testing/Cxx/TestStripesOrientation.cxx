// Stripes run along u projected onto the axis-aligned plane closest to the
// surface: on a spherical growth feature carried by a uniform translation d
// in the xy-plane, seen head-on, the front pole's tangent plane is the
// xy-plane and d is purely tangential there, so the stripes must run along
// d. The dominant orientation of a crop around the pole, from its structure
// tensor (the gradients run across the stripes), must match d within 5
// degrees, for two directions of d.
#include "DeformCastSphereScene.h"

#include <cmath>

namespace
{
const double Pi = 3.14159265358979323846;

/// Orientation in degrees, in [0, 180), of the lines in a square crop of
/// @a pixels centred at (@a cx, @a cy): perpendicular to the dominant
/// gradient direction of the luminance.
double StripeOrientation(vtkUnsignedCharArray* pixels, int width, int cx, int cy, int radius,
  double& coherence)
{
  auto luminance = [&](int x, int y)
  {
    const vtkIdType i = 3 * (static_cast<vtkIdType>(y) * width + x);
    return 0.299 * pixels->GetValue(i) + 0.587 * pixels->GetValue(i + 1) +
      0.114 * pixels->GetValue(i + 2);
  };
  double jxx = 0.0, jyy = 0.0, jxy = 0.0;
  for (int y = cy - radius; y <= cy + radius; ++y)
  {
    for (int x = cx - radius; x <= cx + radius; ++x)
    {
      const double gx = 0.5 * (luminance(x + 1, y) - luminance(x - 1, y));
      const double gy = 0.5 * (luminance(x, y + 1) - luminance(x, y - 1));
      jxx += gx * gx;
      jyy += gy * gy;
      jxy += gx * gy;
    }
  }
  coherence = std::sqrt((jxx - jyy) * (jxx - jyy) + 4.0 * jxy * jxy) / std::max(jxx + jyy, 1e-12);
  const double gradientAngle = 0.5 * std::atan2(2.0 * jxy, jxx - jyy) * 180.0 / Pi;
  return std::fmod(gradientAngle + 90.0 + 360.0, 180.0);
}

double AngleBetweenLines(double a, double b)
{
  const double difference = std::fmod(std::abs(a - b), 180.0);
  return std::min(difference, 180.0 - difference);
}
}

int TestStripesOrientation(int, char*[])
{
  for (double expected : { 30.0, 115.0 })
  {
    const double d[3] = { 4.0 * std::cos(expected * Pi / 180.0),
      4.0 * std::sin(expected * Pi / 180.0), 0.0 };
    DeformCastSphereScene scene(d);
    vtkDeformationVolumeProperty* property = scene.Property();
    property->StripesOn();
    property->SetStripeWidth(1.0);
    scene.Window->Render();
    vtkSmartPointer<vtkUnsignedCharArray> pixels = scene.Pixels();
    // 4 mm around the pole: the normal stays closest to z there.
    const int radius = static_cast<int>(4.0 * scene.PixelsPerMillimetre());
    double coherence = 0.0;
    const double measured = StripeOrientation(pixels, 300, 150, 150, radius, coherence);
    std::cout << "d at " << expected << " degrees: stripes at " << measured
              << " degrees (coherence " << coherence << ")\n";
    DC_CHECK(AngleBetweenLines(measured, expected) < 5.0);
    // Stripes, not noise: one orientation dominates the crop.
    DC_CHECK(coherence > 0.5);
  }
  return deformcast_testing::Result();
}
