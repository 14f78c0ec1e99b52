// Smeared noise (paper 3.2, fig. 3c): dynamic context on the volume. Under a
// uniform translation seen square-on, the image's structure tensor over a
// central crop is coherent along the projected u (projected through the
// renderer, not assumed) and not coherent with L = 0, where the spots stay
// spots. Banks's line lighting is checked on the CPU twin against the
// geometry of a line. The noise: one seed gives the same spots, another
// others, and their fraction is the density within four binomial standard
// deviations. The image: the knee, its shear and blob smeared.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"
#include "DeformationMath.h"
#include "vtkDeformationSmearMode.h"

#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkRegressionTestImage.h>

namespace
{
vtkSmartPointer<vtkImageData> Constant()
{
  // A scalar without gradient: no contour competes with the smear.
  auto constant = vtkSmartPointer<vtkImageData>::New();
  constant->SetDimensions(64, 64, 64);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(constant->GetNumberOfPoints());
  values->Fill(0.5f);
  constant->GetPointData()->SetScalars(values);
  return constant;
}

struct Orientation
{
  double Degrees;   // of the streaks, on screen, counter-clockwise from +x
  double Coherence; // (l1 - l2) / (l1 + l2) of the structure tensor
};

/// The structure tensor of the luminance over the central half of the image.
Orientation StreakOrientation(DeformCastTestScene& scene)
{
  vtkSmartPointer<vtkUnsignedCharArray> pixels = scene.Pixels();
  const int* size = scene.Window->GetSize();
  auto luminance = [&](int x, int y)
  {
    const vtkIdType i = 3 * (static_cast<vtkIdType>(y) * size[0] + x);
    return (pixels->GetValue(i) + pixels->GetValue(i + 1) + pixels->GetValue(i + 2)) / 765.0;
  };
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (int y = size[1] / 4; y < 3 * size[1] / 4; ++y)
  {
    for (int x = size[0] / 4; x < 3 * size[0] / 4; ++x)
    {
      const double gx = 0.5 * (luminance(x + 1, y) - luminance(x - 1, y));
      const double gy = 0.5 * (luminance(x, y + 1) - luminance(x, y - 1));
      xx += gx * gx;
      xy += gx * gy;
      yy += gy * gy;
    }
  }
  // The gradients run across the streaks: the streaks lie along the
  // eigenvector of the smaller eigenvalue, 90 degrees from the larger's.
  const double gradientAngle = 0.5 * std::atan2(2.0 * xy, xx - yy);
  const double spread = std::sqrt((xx - yy) * (xx - yy) + 4.0 * xy * xy);
  return { vtkMath::DegreesFromRadians(gradientAngle) + 90.0, spread / (xx + yy) };
}

double AngleBetweenLines(double a, double b)
{
  const double difference = std::fmod(std::abs(a - b), 180.0);
  return std::min(difference, 180.0 - difference);
}
}

int TestContextSmear(int argc, char* argv[])
{
  using Vec = deformcast::Vec3<double>;
  DC_CHECK_NEAR(deformcast::streamlineDiffuse(Vec(1, 0, 0), Vec(0, 0, 1)), 1.0, 1e-12);
  DC_CHECK_NEAR(deformcast::streamlineDiffuse(Vec(0, 0, 1), Vec(0, 0, 1)), 0.0, 1e-12);
  DC_CHECK_NEAR(deformcast::streamlineDiffuse(Vec(0.5, 0, std::sqrt(0.75)), Vec(0, 0, 1)), 0.5,
    1e-12);

  const double density = 0.004;
  const std::vector<float> noise = vtkDeformationSmearMode::MakeNoise(3, density);
  DC_CHECK(noise == vtkDeformationSmearMode::MakeNoise(3, density));
  DC_CHECK(noise != vtkDeformationSmearMode::MakeNoise(4, density));
  double spots = 0.0;
  for (float value : noise)
  {
    DC_CHECK(value == 0.0f || value == 1.0f);
    spots += value;
  }
  const double texels = static_cast<double>(noise.size());
  std::cout << spots << " spots in " << texels << " texels, expected " << density * texels
            << "\n";
  DC_CHECK(std::abs(spots - density * texels) < 4.0 * std::sqrt(texels * density * (1 - density)));

  {
    DeformCastTestScene scene("fig2", 200);
    scene.Source->RemoveAllPrimitives();
    const double centre[3] = { 32.0, 32.0, 32.0 };
    const double along[3] = { std::cos(vtkMath::RadiansFromDegrees(30.0)),
      std::sin(vtkMath::RadiansFromDegrees(30.0)), 0.0 };
    scene.Source->AddPrimitive(
      vtkSyntheticDeformationSource::TRANSLATION, centre, 3.0, 200.0, along);
    scene.Mapper->SetInputData(Constant());
    vtkDeformationVolumeProperty* property = scene.Property();
    property->SmearOn();
    property->SetSmearDensity(0.0003);
    property->SetSmearSamples(16);
    property->SetSmearLength(3.0);
    property->SetSmearOpacity(2.0);
    property->SetDynamicContextInterest(0.5, 1.0);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(32.0, 32.0, 250.0);
    camera->SetFocalPoint(32.0, 32.0, 32.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(16.0);
    scene.Renderer->ResetCameraClippingRange();
    scene.Window->Render();
    DC_CHECK(scene.Mapper->GetShaderVariant().Smear);

    double screen[2][2];
    for (int end = 0; end < 2; ++end)
    {
      scene.Renderer->SetWorldPoint(centre[0] + end * along[0], centre[1] + end * along[1],
        centre[2] + end * along[2], 1.0);
      scene.Renderer->WorldToDisplay();
      screen[end][0] = scene.Renderer->GetDisplayPoint()[0];
      screen[end][1] = scene.Renderer->GetDisplayPoint()[1];
    }
    const double projected = vtkMath::DegreesFromRadians(
      std::atan2(screen[1][1] - screen[0][1], screen[1][0] - screen[0][0]));

    const Orientation smeared = StreakOrientation(scene);
    property->SetSmearLength(0.0);
    scene.Window->Render();
    const Orientation spots = StreakOrientation(scene);
    std::cout << "projected u at " << projected << " degrees; L = 3: streaks at "
              << smeared.Degrees << " degrees, coherence " << smeared.Coherence
              << "; L = 0: coherence " << spots.Coherence << "\n";
    DC_CHECK(AngleBetweenLines(smeared.Degrees, projected) < 6.0);
    DC_CHECK(smeared.Coherence > 0.5);
    DC_CHECK(spots.Coherence < 0.15);
  }

  DeformCastKneeScene knee;
  knee.Property()->SmearOn();
  knee.Property()->SetSmearLength(3.0);
  knee.SideView();
  knee.Window->Render();
  DC_CHECK(knee.Mapper->GetShaderVariant().Smear);
  const int result = vtkRegressionTestImage(knee.Window);
  return result == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
