// A parameter change costs only what it must: colours, scale (growth
// live), sign and camera cost nothing (a camera move composes VTK's shader
// again only where plain VTK does so too: VTK 9.2 and later compose it again
// whenever a light changed, and the headlight follows the camera; the
// program itself comes from VTK's shader cache); an opacity function re-uploads its table; a
// variant switch rebuilds the shader once; sigma recomputes the measure texture; a new field
// re-uploads the field. With a scalar: contours are a variant; sharpness, contour colour, morph,
// interest thresholds and weights, the overlay's t and colour cost nothing; the overlay is a
// variant; the contour opacity function re-uploads its table. The smear is a variant that uploads
// its noise once; its length, sample count, colour and opacity cost nothing; a new seed or density
// re-uploads the noise once. And each change shows in the image, as a fresh
// mapper with the same settings would show it.
#include "DeformCastPlainVtkScene.h"
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>

namespace
{
/// Counts how often VTK composes its ray caster's shader for a volume.
class CompositionCounter : public vtkOpenGLRenderPass
{
public:
  static CompositionCounter* New();
  vtkTypeMacro(CompositionCounter, vtkOpenGLRenderPass);
  void Render(const vtkRenderState*) override {}
  bool PreReplaceShaderValues(
    std::string&, std::string&, std::string&, vtkAbstractMapper*, vtkProp*) override
  {
    ++this->Compositions;
    return true;
  }
  int Compositions = 0;

protected:
  CompositionCounter() = default;
};
vtkStandardNewMacro(CompositionCounter);

/// How many times plain VTK composes its shader again when the camera turns
/// by @a degrees: the truth a camera move of the mapper is held to.
int PlainVtkCompositionsForTurn(double degrees)
{
  vtkNew<CompositionCounter> counter;
  DeformCastPlainVtkScene plain(counter);
  plain.Window->Render();
  const int before = counter->Compositions;
  plain.Renderer->GetActiveCamera()->Azimuth(degrees);
  plain.Window->Render();
  return counter->Compositions - before;
}

struct Counts
{
  int Builds, Fields, Measures, Tables;
};

Counts Snapshot(vtkDeformationVolumeMapper* mapper)
{
  return { mapper->GetNumberOfShaderBuilds(), mapper->GetNumberOfFieldUploads(),
    mapper->GetNumberOfMeasureComputations(), mapper->GetNumberOfTableUploads() };
}

bool Same(const Counts& a, const Counts& b)
{
  return a.Builds == b.Builds && a.Fields == b.Fields && a.Measures == b.Measures &&
    a.Tables == b.Tables;
}

bool Bluish(const std::array<double, 3>& rgb)
{
  return rgb[2] > rgb[0] + 0.2;
}

bool Yellowish(const std::array<double, 3>& rgb)
{
  return rgb[0] > rgb[2] + 0.2 && rgb[1] > rgb[2] + 0.2;
}

bool Grey(const std::array<double, 3>& rgb)
{
  return std::abs(rgb[0] - rgb[1]) < 0.05 && std::abs(rgb[1] - rgb[2]) < 0.05 && rgb[1] < 0.9;
}

}

int TestDeformationMapperUpdates(int, char*[])
{
  DeformCastTestScene scene("fig2", 120);
  vtkDeformationVolumeMapper* mapper = scene.Mapper;
  vtkDeformationVolumeProperty* property = scene.Property();
  // Growth live, where the scale costs nothing (TestGrowthStorage holds
  // the texture paths and the automatic choice).
  property->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_LIVE);
  const double source[3] = { 18.0, 18.0, 32.0 };
  scene.ResetCamera();
  scene.Window->Render();
  Counts last = Snapshot(mapper);
  DC_CHECK(last.Builds == 1 && last.Fields == 1 && last.Tables == 1 && last.Measures == 0);
  DC_CHECK(Bluish(scene.ColorAt(source)));
  // No block of fig2 may fold: its shader carries no fold code although
  // ShowFolds is on (TestFoldBehindShell: a field that folds keeps it).
  DC_CHECK(property->GetShowFolds() && !mapper->GetShaderVariant().FoldFlag);

  // A mapper that has lived through the changes so far draws what a fresh
  // one with the same settings (the same property) draws in its place.
  auto sameAsFresh = [&](const char* state)
  {
    scene.Window->Render();
    vtkSmartPointer<vtkUnsignedCharArray> lived = scene.Pixels();
    vtkNew<vtkDeformationVolumeMapper> fresh;
    fresh->SetDeformationProperty(property);
    fresh->SetFieldInputConnection(scene.Source->GetOutputPort());
    fresh->SetInputData(vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0)));
    scene.Volume->SetMapper(fresh);
    scene.Window->Render();
    const double differing = FractionDiffering(lived, scene.Pixels(), 2);
    std::cout << state << ": a fresh mapper differs in " << differing << " of the channels\n";
    DC_CHECK(differing < 0.001);
    scene.Volume->SetMapper(mapper);
  };

  auto expect = [&](const char* change, int builds, int fields, int measures, int tables)
  {
    scene.Window->Render();
    const Counts now = Snapshot(mapper);
    const Counts expected = { last.Builds + builds, last.Fields + fields, last.Measures + measures,
      last.Tables + tables };
    if (!Same(now, expected))
    {
      std::cerr << change << ": builds " << now.Builds << " fields " << now.Fields << " measures "
                << now.Measures << " tables " << now.Tables << ", expected " << expected.Builds
                << " " << expected.Fields << " " << expected.Measures << " " << expected.Tables
                << "\n";
      ++deformcast_testing::FailureCount();
    }
    last = now;
  };

  property->SetGrowthColor(0.0, 1.0, 0.0);
  expect("colour", 0, 0, 0, 0);
  const std::array<double, 3> green = scene.ColorAt(source);
  DC_CHECK(green[1] > green[0] + 0.2 && green[1] > green[2] + 0.2);
  property->SetGrowthColor(0.2, 0.4, 1.0);

  property->SetReverseSemantics(true);
  expect("reverse", 0, 0, 0, 0);
  DC_CHECK(Yellowish(scene.ColorAt(source)));
  property->SetReverseSemantics(false);

  property->SetScale(3.0);
  expect("scale", 0, 0, 0, 0);
  const int vtkCompositions = PlainVtkCompositionsForTurn(10.0);
  std::cout << "a camera turn composes plain VTK's shader " << vtkCompositions << " times\n";
  DC_CHECK(vtkCompositions <= 1);
  scene.Renderer->GetActiveCamera()->Azimuth(10.0);
  expect("camera", vtkCompositions, 0, 0, 0);
  scene.Renderer->GetActiveCamera()->Azimuth(-10.0);
  expect("camera back", vtkCompositions, 0, 0, 0);
  property->SetScale(1.0);

  property->GetGrowthOpacity()->AddPoint(0.5, 0.8);
  expect("opacity function", 0, 0, 0, 1);

  property->SetLimbDarkening(0.3);
  expect("limb strength", 0, 0, 0, 0);
  property->SetLimbDarkening(0.0);
  expect("limb off", 1, 0, 0, 0);
  // Already without fold code (above): nothing to rebuild.
  property->SetShowFolds(false);
  expect("folds off", 0, 0, 0, 0);

  property->SetFocusMeasureToMagnitude();
  expect("magnitude", 1, 0, 0, 1);
  property->SetFocusMeasureToGrowth();
  expect("growth", 1, 0, 0, 0);

  property->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN);
  expect("gaussian", 1, 0, 1, 0);
  DC_CHECK(Bluish(scene.ColorAt(source)));
  property->SetScale(2.0);
  expect("scale under gaussian", 0, 0, 0, 0);
  property->SetSigma(2.0, 2.0, 1.0);
  expect("sigma", 0, 0, 1, 0);

  // Jittering is VTK's: its own shader changes, the features stay.
  scene.Mapper->SetUseJittering(true);
  expect("jittering", 1, 0, 0, 0);
  DC_CHECK(Bluish(scene.ColorAt(source)));
  scene.Mapper->SetUseJittering(false);
  expect("no jittering", 1, 0, 0, 0);

  const double center[3] = { 18, 18, 32 };
  scene.Source->RemoveAllPrimitives();
  scene.Source->AddPrimitive(vtkSyntheticDeformationSource::SINK, center, 0.25, 8.0, nullptr);
  expect("new field", 0, 1, 1, 0);
  DC_CHECK(Yellowish(scene.ColorAt(source)));

  // Context: a scalar volume, seen along z so its silhouette is a circle.
  property->SetDerivativeMethod(vtkDeformationMeasures::CENTRAL_DIFFERENCES);
  expect("central", 1, 0, 0, 0);
  scene.Renderer->GetActiveCamera()->SetPosition(32.0, 32.0, 200.0);
  scene.Renderer->GetActiveCamera()->SetFocalPoint(32.0, 32.0, 32.0);
  scene.Renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Mapper->SetInputData(DeformCastBall(20.0, 0.8));
  expect("scalar: contours", 1, 0, 0, 1);
  const double rim[3] = { 32.0, 12.0, 32.0 };
  DC_CHECK(Grey(scene.ColorAt(rim)));
  property->SetContourColor(0.9, 0.1, 0.1);
  expect("contour colour", 0, 0, 0, 0);
  const std::array<double, 3> red = scene.ColorAt(rim);
  DC_CHECK(red[0] > red[1] + 0.2);
  property->SetContourColor(0.1, 0.1, 0.1);
  property->SetContourSharpness(2.0);
  expect("sharpness", 0, 0, 0, 0);
  property->SetMorph(1.5);
  expect("morph", 0, 0, 0, 0);
  property->SetMorph(0.0);
  property->SetStaticContextInterest(0.5, 0.6);
  expect("context interest", 0, 0, 0, 0);
  DC_CHECK(scene.ColorAt(rim)[1] > 0.95);
  property->SetStaticContextInterest(0.01, 0.05);
  property->SetStaticContextWeight(0.0);
  expect("context weight", 0, 0, 0, 0);
  DC_CHECK(scene.ColorAt(rim)[1] > 0.95);
  property->SetStaticContextWeight(1.0);
  property->SetFocusInterest(0.0, 0.01);
  property->SetFocusWeight(0.5);
  expect("focus interest and weight", 0, 0, 0, 0);
  property->OverlayOn();
  expect("overlay", 1, 0, 0, 0);
  property->SetOverlayMorph(2.0);
  property->SetOverlayColor(0.0, 0.8, 0.0);
  expect("overlay t and colour", 0, 0, 0, 0);
  property->SetDynamicContextInterest(1.0, 3.0);
  property->SetDynamicContextWeight(0.3);
  expect("dynamic interest and weight", 0, 0, 0, 0);
  property->SmearOn();
  expect("smear with the overlay", 1, 0, 0, 0);
  DC_CHECK(mapper->GetNumberOfNoiseUploads() == 1);
  DC_CHECK(mapper->GetShaderVariant().Smear && mapper->GetShaderVariant().Overlay);
  property->SetSmearLength(3.0);
  property->SetSmearSamples(12);
  property->SetSmearColor(0.2, 0.6, 0.2);
  property->SetSmearOpacity(2.0);
  expect("smear length, samples, colour and opacity", 0, 0, 0, 0);
  DC_CHECK(mapper->GetNumberOfNoiseUploads() == 1);
  property->SetSmearSeed(7);
  expect("smear seed", 0, 0, 0, 0);
  DC_CHECK(mapper->GetNumberOfNoiseUploads() == 2);
  property->SetSmearDensity(0.05);
  expect("smear density", 0, 0, 0, 0);
  sameAsFresh("after the smear's changes");
  DC_CHECK(mapper->GetNumberOfNoiseUploads() == 3);
  expect("nothing", 0, 0, 0, 0);
  DC_CHECK(mapper->GetNumberOfNoiseUploads() == 3);
  property->SmearOff();
  expect("smear off", 1, 0, 0, 0);
  property->OverlayOff();
  expect("overlay off", 1, 0, 0, 0);
  property->GetContourOpacity()->AddPoint(0.5, 0.9);
  expect("contour opacity function", 0, 0, 0, 1);
  property->ScalarTransferFunctionOn();
  expect("scalar transfer function", 1, 0, 0, 0);
  property->StaticContextOff();
  expect("contours off", 1, 0, 0, 0);
  DC_CHECK(scene.Mapper->GetShaderVariant().ScalarContext);
  DC_CHECK(!scene.Mapper->GetShaderVariant().StaticContext);
  sameAsFresh("at the end");
  return deformcast_testing::Result();
}
