// The mode chosen per sample (paper 3.3) matches a CPU evaluation on probe
// rays. A parallel camera looks down -z at a ball (the scalar) whose
// silhouette passes through a faint growth blob; along each probe ray the
// CPU reference evaluates, at VTK's sample positions, growth and contourness
// with the GLSL twins in DeformationMath.h from trilinear samples of the
// same grids, the interest functions, the strongest mode, its colour and
// opacity, and composites them front to back over the background (the ray
// through the centre of the pixel read). The rendered pixel equals that
// prediction within 0.01 per channel (8-bit pixels, 1024-entry tables),
// with the contours' weight far above the focus's and below it; the two
// settings differ by far more at the blob, so the choice of mode is what
// the comparison sees. A third setting leaves an empty shell around the
// blob (the focus interest starting below its opacity ramp): the contour
// beside the blob is cleared.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"
#include "DeformationMath.h"

#include <vtkFloatArray.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>

namespace
{
using glm::dmat3;
using glm::dvec3;

constexpr double SampleDistance = 0.5;

/// Component @a c of @a array on a 64^3 grid of spacing 1, trilinear, clamped.
double Trilinear(vtkDataArray* array, int c, dvec3 x)
{
  x = glm::clamp(x, dvec3(0.0), dvec3(63.0));
  const glm::ivec3 i = glm::min(glm::ivec3(glm::floor(x)), glm::ivec3(62));
  const dvec3 f = x - dvec3(i);
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::ivec3 o((corner & 1) ? 1 : 0, (corner & 2) ? 1 : 0, (corner & 4) ? 1 : 0);
    const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
    value += w * array->GetComponent((i.x + o.x) + 64 * ((i.y + o.y) + 64 * (i.z + o.z)), c);
  }
  return value;
}

/// What the ray caster composites along the ray through (x, y), top down.
std::array<double, 3> Predict(vtkDataArray* u, vtkDataArray* s, double range[2],
  vtkDeformationVolumeProperty* property, double x, double y)
{
  const dvec3 towardsCamera(0.0, 0.0, 1.0);
  glm::dvec4 color(0.0);
  for (double z = 63.0; z >= 0.0; z -= SampleDistance)
  {
    const dvec3 p(x, y, z);
    // Growth: central differences of trilinear u one voxel either way
    // (growth_central_differences.glsl at h = 1, interior).
    dmat3 indexGradient;
    for (int axis = 0; axis < 3; ++axis)
    {
      dvec3 step(0.0);
      step[axis] = 1.0;
      dvec3 plus, minus;
      for (int k = 0; k < 3; ++k)
      {
        plus[k] = Trilinear(u, k, p + step);
        minus[k] = Trilinear(u, k, p - step);
      }
      indexGradient[axis] = deformcast::centralDifference(plus, minus, 2.0);
    }
    const double g = deformcast::growth(deformcast::physicalGradient(indexGradient, dmat3(1.0)));
    // Contourness of the trilinear, normalised scalar (scalar_gradient.glsl).
    auto normalised = [&](const dvec3& q)
    { return (Trilinear(s, 0, q) - range[0]) / (range[1] - range[0]); };
    dvec3 gradient;
    for (int axis = 0; axis < 3; ++axis)
    {
      dvec3 step(0.0);
      step[axis] = 1.0;
      gradient[axis] = (normalised(p + step) - normalised(p - step)) / 2.0;
    }
    const double c = deformcast::contourness(
      normalised(p), gradient, towardsCamera, property->GetContourSharpness());

    const double* focusRange = property->GetFocusInterest();
    const double* contextRange = property->GetStaticContextInterest();
    const double focusInterest = property->GetFocusWeight() *
      deformcast::interest(std::abs(g), glm::dvec2(focusRange[0], focusRange[1]));
    const double contextInterest = property->GetStaticContextWeight() *
      deformcast::interest(c, glm::dvec2(contextRange[0], contextRange[1]));
    glm::dvec4 sample(0.0);
    switch (deformcast::strongestMode(contextInterest, focusInterest, 0.0))
    {
      case deformcast::FocusMode:
      {
        const double* rgb = g < 0.0 ? property->GetShrinkageColor() : property->GetGrowthColor();
        sample =
          glm::dvec4(rgb[0], rgb[1], rgb[2], property->GetGrowthOpacity()->GetValue(std::abs(g)));
        break;
      }
      case deformcast::StaticContextMode:
      {
        const double* rgb = property->GetContourColor();
        sample = glm::dvec4(rgb[0], rgb[1], rgb[2], property->GetContourOpacity()->GetValue(c));
        break;
      }
      default:
        break;
    }
    const double opacity = 1.0 -
      std::pow(
        1.0 - glm::clamp(sample.a, 0.0, 1.0), SampleDistance / property->GetOpacityUnitDistance());
    color += (1.0 - color.a) * glm::dvec4(dvec3(sample) * opacity, opacity);
  }
  return { color.r + (1.0 - color.a), color.g + (1.0 - color.a), color.b + (1.0 - color.a) };
}
}

int TestContextInterestProbe(int, char*[])
{
  DeformCastTestScene scene("fig2", 200);
  scene.Source->RemoveAllPrimitives();
  // On the silhouette circle (radius 14 around (32, 32) in the plane z = 32).
  const double blob[3] = { 32.0, 18.0, 32.0 };
  scene.Source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, blob, 0.3, 5.0, nullptr);
  vtkSmartPointer<vtkImageData> ball = DeformCastBall(14.0, 1.2);
  scene.Mapper->SetInputData(ball);
  scene.Mapper->AutoAdjustSampleDistancesOff();
  scene.Mapper->SetSampleDistance(SampleDistance);
  vtkDeformationVolumeProperty* property = scene.Property();
  property->SetLimbDarkening(0.0);
  property->SetShowFolds(false);
  property->SetContourColor(0.9, 0.1, 0.1);
  // Faint growth, so that where contours win a sample they show in the pixel.
  vtkNew<vtkPiecewiseFunction> faint;
  faint->AddPoint(0.1, 0.0);
  faint->AddPoint(0.3, 0.04);
  faint->AddPoint(1.0, 0.04);
  property->SetGrowthOpacity(faint);
  // Wide ramps: the choice of mode changes gradually along a ray, so that
  // float round-off moves few samples from one mode to the other.
  property->SetStaticContextInterest(0.0, 0.2);
  property->SetFocusInterest(0.0, 0.6);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(32.0, 32.0, 300.0);
  camera->SetFocalPoint(32.0, 32.0, 32.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(34.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Source->Update();
  vtkDataArray* u = scene.Source->GetOutput()->GetPointData()->GetVectors();
  vtkDataArray* s = ball->GetPointData()->GetScalars();
  double range[2];
  s->GetRange(range);

  // The last probe lies on the silhouette 7.3 voxels from the blob's centre,
  // where 0 < |g| < 0.1: below the growth opacity's ramp.
  std::array<double, 3> pixels[3][6];
  const double probes[6][2] = { { 32.0, 18.0 }, { 30.0, 18.5 }, { 34.0, 19.0 }, { 32.0, 16.5 },
    { 40.0, 20.5 }, { 39.0, 19.9 } };
  for (int setting = 0; setting < 3; ++setting)
  {
    property->SetStaticContextWeight(setting == 0 ? 4.0 : 0.25);
    // The empty shell (paper 3.3): a focus interest that starts below the
    // opacity ramp wins samples where growth is invisible, and clears them.
    if (setting == 2)
    {
      property->SetFocusInterest(0.02, 0.1);
    }
    scene.Window->Render();
    for (int probe = 0; probe < 6; ++probe)
    {
      const double point[3] = { probes[probe][0], probes[probe][1], 32.0 };
      const std::array<double, 3> rendered = scene.ColorAt(point);
      // The ray through the centre of the pixel ColorAt reads (OpenGL puts
      // pixel i's centre at window coordinate i + 0.5).
      scene.Renderer->SetWorldPoint(point[0], point[1], point[2], 1.0);
      scene.Renderer->WorldToDisplay();
      const double* display = scene.Renderer->GetDisplayPoint();
      scene.Renderer->SetDisplayPoint(
        std::lround(display[0]) + 0.5, std::lround(display[1]) + 0.5, display[2]);
      scene.Renderer->DisplayToWorld();
      const double* world = scene.Renderer->GetWorldPoint();
      const double ray[2] = { world[0] / world[3], world[1] / world[3] };
      const std::array<double, 3> predicted = Predict(u, s, range, property, ray[0], ray[1]);
      std::cout << "weights " << property->GetStaticContextWeight() << "/"
                << property->GetFocusWeight() << ", ray (" << ray[0] << ", " << ray[1]
                << "): rendered " << rendered[0] << " " << rendered[1] << " " << rendered[2]
                << ", predicted " << predicted[0] << " " << predicted[1] << " " << predicted[2]
                << "\n";
      for (int k = 0; k < 3; ++k)
      {
        DC_CHECK_NEAR(rendered[k], predicted[k], 0.01);
      }
      pixels[setting][probe] = rendered;
    }
  }
  // The weights decide what the blob's centre shows: contour red, then growth blue.
  DC_CHECK(pixels[0][0][0] > pixels[0][0][2] + 0.1);
  DC_CHECK(pixels[1][0][2] > pixels[1][0][0] + 0.1);
  // The shell: the contour beside the blob shows with the default focus
  // interest and is cleared, to the background, with the shell's.
  DC_CHECK(pixels[1][5][0] > pixels[1][5][2] + 0.1);
  DC_CHECK(pixels[2][5][0] > 0.97 && pixels[2][5][1] > 0.97 && pixels[2][5][2] > 0.97);
  return deformcast_testing::Result();
}
