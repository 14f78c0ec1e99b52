// Where growth comes from (vtkDeformationVolumeProperty::GrowthStorage):
// the choice for every method, storage and interaction state; what each
// change computes (AUTOMATIC: the half texture, recomputed per scale;
// while Interacting, live and computing nothing; once it ends, the texture
// once); and the images of the paths on fig2. Tolerances, in 8-bit
// channel steps: half against float texture within 2 steps everywhere (the
// half's growth error, 4.9e-4 |g|, is a fraction of a step through the
// opacity table and colours); the float texture against live within 4
// steps everywhere (the texture interpolates det J - 1 between voxels, the
// live path differentiates the interpolated field: they differ by the
// field's curvature over a voxel; on fig2, 1 step at most, measured).
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <algorithm>

namespace
{
using Property = vtkDeformationVolumeProperty;
using FocusKind = vtkDeformationShaderVariant::FocusKind;

int LargestDifference(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b)
{
  int largest = 0;
  for (vtkIdType i = 0; i < std::min(a->GetNumberOfValues(), b->GetNumberOfValues()); ++i)
  {
    largest = std::max(largest, std::abs(int(a->GetValue(i)) - int(b->GetValue(i))));
  }
  return largest;
}

void CheckChoices()
{
  vtkNew<Property> property;
  struct Case
  {
    int Method, Storage;
    bool Interacting;
    int InUse;
  };
  const int central = vtkDeformationMeasures::CENTRAL_DIFFERENCES;
  const int gaussian = vtkDeformationMeasures::GAUSSIAN;
  const Case cases[] = {
    { central, Property::GROWTH_AUTOMATIC, false, Property::GROWTH_HALF_TEXTURE },
    { central, Property::GROWTH_AUTOMATIC, true, Property::GROWTH_LIVE },
    { central, Property::GROWTH_LIVE, false, Property::GROWTH_LIVE },
    { central, Property::GROWTH_FLOAT_TEXTURE, true, Property::GROWTH_FLOAT_TEXTURE },
    { central, Property::GROWTH_HALF_TEXTURE, true, Property::GROWTH_HALF_TEXTURE },
    { gaussian, Property::GROWTH_AUTOMATIC, false, Property::GROWTH_HALF_TEXTURE },
    { gaussian, Property::GROWTH_AUTOMATIC, true, Property::GROWTH_HALF_TEXTURE },
    { gaussian, Property::GROWTH_LIVE, false, Property::GROWTH_FLOAT_TEXTURE },
    { gaussian, Property::GROWTH_HALF_TEXTURE, false, Property::GROWTH_HALF_TEXTURE },
  };
  for (const Case& c : cases)
  {
    property->SetDerivativeMethod(c.Method);
    property->SetGrowthStorage(c.Storage);
    property->SetInteracting(c.Interacting);
    DC_CHECK(property->GetGrowthStorageInUse() == c.InUse);
    const FocusKind focus = vtkDeformationShaderVariant::FromProperty(property, false).Focus;
    DC_CHECK(focus ==
      (c.InUse == Property::GROWTH_LIVE ? FocusKind::GrowthCentralDifferences
                                        : FocusKind::GrowthMeasureTexture));
  }
}

vtkSmartPointer<vtkUnsignedCharArray> Render(DeformCastTestScene& scene, int storage)
{
  scene.Property()->SetGrowthStorage(storage);
  scene.Window->Render();
  return scene.Pixels();
}
}

int TestGrowthStorage(int, char*[])
{
  CheckChoices();

  DeformCastTestScene scene("fig2", 160);
  vtkDeformationVolumeMapper* mapper = scene.Mapper;
  Property* property = scene.Property();
  scene.ResetCamera();

  // AUTOMATIC: each scale computes the texture once, a camera turn nothing.
  scene.Window->Render();
  DC_CHECK(mapper->GetShaderVariant().Focus == FocusKind::GrowthMeasureTexture);
  DC_CHECK(mapper->GetNumberOfMeasureComputations() == 1);
  property->SetScale(2.0);
  scene.Window->Render();
  DC_CHECK(mapper->GetNumberOfMeasureComputations() == 2);
  scene.Renderer->GetActiveCamera()->Azimuth(5.0);
  scene.Window->Render();
  scene.Renderer->GetActiveCamera()->Azimuth(-5.0);
  DC_CHECK(mapper->GetNumberOfMeasureComputations() == 2);

  // A drag renders live and computes nothing; its end computes once.
  property->InteractingOn();
  for (double scale : { 2.5, 3.0, 1.0 })
  {
    property->SetScale(scale);
    scene.Window->Render();
    DC_CHECK(mapper->GetShaderVariant().Focus == FocusKind::GrowthCentralDifferences);
  }
  DC_CHECK(mapper->GetNumberOfMeasureComputations() == 2);
  property->InteractingOff();
  scene.Window->Render();
  DC_CHECK(mapper->GetShaderVariant().Focus == FocusKind::GrowthMeasureTexture);
  DC_CHECK(mapper->GetNumberOfMeasureComputations() == 3);

  // The images of the paths, h = 1 and sigma = 1.
  const vtkSmartPointer<vtkUnsignedCharArray> live = Render(scene, Property::GROWTH_LIVE);
  const vtkSmartPointer<vtkUnsignedCharArray> single =
    Render(scene, Property::GROWTH_FLOAT_TEXTURE);
  const vtkSmartPointer<vtkUnsignedCharArray> half = Render(scene, Property::GROWTH_HALF_TEXTURE);
  std::cout << "central: half vs float texture, largest difference "
            << LargestDifference(half, single) << "; float texture vs live "
            << LargestDifference(single, live) << "\n";
  DC_CHECK(LargestDifference(half, single) <= 2);
  DC_CHECK(LargestDifference(single, live) <= 4);
  // The scene must show features for the comparison to mean anything.
  vtkNew<vtkUnsignedCharArray> white;
  white->SetNumberOfValues(live->GetNumberOfValues());
  white->Fill(255);
  DC_CHECK(FractionDiffering(live, white, 8) > 0.05);

  property->SetDerivativeMethod(vtkDeformationMeasures::GAUSSIAN);
  const vtkSmartPointer<vtkUnsignedCharArray> gaussianFloat =
    Render(scene, Property::GROWTH_FLOAT_TEXTURE);
  const vtkSmartPointer<vtkUnsignedCharArray> gaussianHalf =
    Render(scene, Property::GROWTH_HALF_TEXTURE);
  std::cout << "gaussian: half vs float texture, largest difference "
            << LargestDifference(gaussianHalf, gaussianFloat) << "\n";
  DC_CHECK(LargestDifference(gaussianHalf, gaussianFloat) <= 2);
  return deformcast_testing::Result();
}
