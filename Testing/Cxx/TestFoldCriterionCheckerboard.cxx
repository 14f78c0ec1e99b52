// The digital fold criterion sees the folds central differences cannot: a
// +-0.6-voxel checkerboard of u_x (alternating with i + j + k) in a block
// folds every voxel whose x-neighbours are of the other sign, yet its
// central differences cancel (det J = 1, growth 0: nothing to show). Seen
// along -z through a saturating shell of growth in front (as in
// TestFoldBehindShell), the ray through the block carries
// - under FOLD_CENTRAL: the shell's colour alone;
// - under FOLD_DIGITAL: the fold colour, mixed in by the opacity its
//   samples gather where the digital FoldMask of vtkDeformationMeasures,
//   interpolated, reads at least 1/2 (the CPU prediction, within 0.04 per
//   channel),
// with and without empty-space skipping (a held ray and the skip grid both
// see the block) and for both growth storages. The regression image is the
// digital one, from an oblique view.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkCamera.h>
#include <vtkDeformationMeasures.h>
#include <vtkRegressionTestImage.h>

#include <algorithm>

namespace
{
constexpr int Size[3] = { 32, 32, 64 };
constexpr double SampleDistance = 0.5;
constexpr double FoldOpacity = 0.15;

bool InBlock(int i, int j, int k)
{
  return i >= 10 && i <= 22 && j >= 12 && j <= 20 && k >= 16 && k <= 24;
}

vtkSmartPointer<vtkImageData> MakeField()
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(Size[0], Size[1], Size[2]);
  vtkNew<vtkFloatArray> vectors;
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(field->GetNumberOfPoints());
  for (int k = 0; k < Size[2]; ++k)
  {
    for (int j = 0; j < Size[1]; ++j)
    {
      for (int i = 0; i < Size[0]; ++i)
      {
        const double ux = InBlock(i, j, k) ? ((i + j + k) % 2 ? 0.6 : -0.6) : 0.0;
        const double uz = 2.0 * (std::clamp(double(k), 44.0, 56.0) - 44.0);
        vectors->SetTuple3((vtkIdType(k) * Size[1] + j) * Size[0] + i, ux, 0.0, uz);
      }
    }
  }
  field->GetPointData()->SetVectors(vectors);
  return field;
}

// The fold opacity the ray down (16, 16) gathers under the digital
// criterion: its samples every SampleDistance from the top, folded where
// the digital FoldMask, interpolated along z (the ray runs through voxel
// centres in x and y), reads at least 1/2.
double PredictedDigitalFoldOpacity(vtkImageData* field, vtkIdType& foldedVoxels)
{
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field);
  measures->SetFoldCriterion(vtkDeformationMeasures::FOLD_DIGITAL);
  measures->Update();
  vtkDataArray* mask =
    measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::FoldMaskArrayName());
  foldedVoxels = 0;
  for (vtkIdType id = 0; id < mask->GetNumberOfTuples(); ++id)
  {
    foldedVoxels += mask->GetTuple1(id) != 0.0;
  }
  const auto at = [&](int k)
  { return mask->GetTuple1((vtkIdType(k) * Size[1] + 16) * Size[0] + 16); };
  double opacity = 0.0;
  const double perStep = 1.0 - std::pow(1.0 - FoldOpacity, SampleDistance);
  for (double z = Size[2] - 1.0; z >= 0.0; z -= SampleDistance)
  {
    const int below = std::min(static_cast<int>(z), Size[2] - 2);
    const double t = z - below;
    if ((1.0 - t) * at(below) + t * at(below + 1) >= 0.5)
    {
      opacity += (1.0 - opacity) * perStep;
    }
  }
  return opacity;
}
}

int TestFoldCriterionCheckerboard(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> field = MakeField();
  vtkIdType foldedVoxels = 0;
  const double foldOpacity = PredictedDigitalFoldOpacity(field, foldedVoxels);
  std::cout << "digitally folded voxels " << foldedVoxels << ", predicted fold opacity "
            << foldOpacity << "\n";
  DC_CHECK(foldOpacity > 0.5 && foldOpacity < 0.95);
  const double shell[3] = { 0.2, 0.4, 1.0 };
  const double fold[3] = { 1.0, 0.0, 1.0 };

  int regressionResult = vtkRegressionTester::PASSED;
  for (int storage : { vtkDeformationVolumeProperty::GROWTH_LIVE,
         vtkDeformationVolumeProperty::GROWTH_FLOAT_TEXTURE })
  {
    for (bool skipping : { false, true })
    {
      for (int criterion :
        { vtkDeformationVolumeProperty::FOLD_CENTRAL, vtkDeformationVolumeProperty::FOLD_DIGITAL })
      {
        const bool digital = criterion == vtkDeformationVolumeProperty::FOLD_DIGITAL;
        DeformCastTestScene scene("fig2", 200);
        scene.Mapper->SetFieldInputData(field);
        scene.Mapper->AutoAdjustSampleDistancesOff();
        scene.Mapper->SetSampleDistance(SampleDistance);
        vtkDeformationVolumeProperty* property = scene.Property();
        property->SetLimbDarkening(0.0);
        property->SetFoldOpacity(FoldOpacity);
        property->SetEmptySpaceSkipping(skipping);
        property->SetGrowthStorage(storage);
        property->SetFoldCriterion(criterion);
        vtkCamera* camera = scene.Renderer->GetActiveCamera();
        camera->ParallelProjectionOn();
        camera->SetFocalPoint(16.0, 16.0, 32.0);
        camera->SetPosition(16.0, 16.0, 200.0);
        camera->SetViewUp(0.0, 1.0, 0.0);
        camera->SetParallelScale(20.0);
        scene.Renderer->ResetCameraClippingRange();
        scene.Window->Render();
        const vtkDeformationShaderVariant variant = scene.Mapper->GetShaderVariant();
        DC_CHECK(variant.DigitalFolds == digital && variant.Skipping == skipping);

        const double behindBlock[3] = { 16.0, 16.0, 60.0 };
        const double beside[3] = { 4.0, 4.0, 60.0 };
        const std::array<double, 3> atBlock = scene.ColorAt(behindBlock);
        const std::array<double, 3> atShell = scene.ColorAt(beside);
        std::cout << (storage == vtkDeformationVolumeProperty::GROWTH_LIVE ? "live" : "texture")
                  << (skipping ? ", skipping" : "") << ", "
                  << vtkDeformationMeasures::GetFoldCriterionName(criterion) << ": block pixel "
                  << atBlock[0] << " " << atBlock[1] << " " << atBlock[2] << ", shell pixel "
                  << atShell[0] << " " << atShell[1] << " " << atShell[2] << "\n";
        const double mixed = digital ? foldOpacity : 0.0;
        for (int c = 0; c < 3; ++c)
        {
          DC_CHECK_NEAR(atShell[c], shell[c], 0.02);
          DC_CHECK_NEAR(atBlock[c], shell[c] + mixed * (fold[c] - shell[c]), 0.04);
        }
        if (digital && skipping && storage == vtkDeformationVolumeProperty::GROWTH_FLOAT_TEXTURE)
        {
          int blocks = 0, visible = 0, mayFold = 0;
          scene.Mapper->GetSkipGridCounts(blocks, visible, mayFold);
          std::cout << "skip grid: " << blocks << " blocks, " << visible << " visible, " << mayFold
                    << " may fold\n";
          // The block spans x blocks 1-2, y 1-2, z 2-3, grown by its reach.
          DC_CHECK(mayFold >= 8);

          // The regression image: the block among the shell, obliquely.
          camera->ParallelProjectionOff();
          scene.ResetCamera();
          scene.Window->Render();
          regressionResult = vtkRegressionTestImage(scene.Window);
        }
      }
    }
  }
  return regressionResult == vtkRegressionTester::FAILED || deformcast_testing::Result() ? 1 : 0;
}
