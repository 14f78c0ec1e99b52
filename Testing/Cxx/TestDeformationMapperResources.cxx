// Graphics resources follow their windows: one mapper drawn in two windows
// gives the same image in each, survives one of them being destroyed, and
// ReleaseGraphicsResources frees the field texture (the next frame uploads
// it again) without changing what is drawn; a mapper let go of lets go of
// its pipeline: the parts it owns are in a loop with it through port 0, and
// only the garbage collector can break it (they once kept the field's
// source alive, and the megabytes with it).
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkPointData.h>
#include <vtkWeakPointer.h>

namespace
{
struct SecondView
{
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit SecondView(DeformCastTestScene& scene)
  {
    this->Volume->SetMapper(scene.Mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Renderer->SetActiveCamera(scene.Renderer->GetActiveCamera());
    this->Window->SetOffScreenRendering(1);
    const int* size = scene.Window->GetSize();
    this->Window->SetSize(size[0], size[1]);
    this->Window->AddRenderer(this->Renderer);
  }

  vtkSmartPointer<vtkUnsignedCharArray> Render()
  {
    this->Window->Render();
    auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
    const int* size = this->Window->GetSize();
    this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
    return pixels;
  }
};
}

/// A field source handed to a mapper dies with the mapper, with or without a scalar.
void TestMapperReleasesItsPipeline(bool withScalar)
{
  vtkWeakPointer<vtkSyntheticDeformationSource> watched;
  {
    vtkNew<vtkSyntheticDeformationSource> field;
    field->ApplyPreset("fig2");
    watched = field.Get();
    auto mapper = vtkSmartPointer<vtkDeformationVolumeMapper>::New();
    mapper->SetFieldInputConnection(field->GetOutputPort());
    if (withScalar)
    {
      vtkNew<vtkImageData> scalar;
      scalar->SetDimensions(16, 16, 16);
      scalar->AllocateScalars(VTK_FLOAT, 1);
      scalar->GetPointData()->GetScalars()->Fill(1.0);
      mapper->SetInputData(scalar);
    }
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(volume);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(32, 32);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    window->Render();
  }
  DC_CHECK(watched == nullptr);
}

int TestDeformationMapperResources(int, char*[])
{
  TestMapperReleasesItsPipeline(false);
  TestMapperReleasesItsPipeline(true);

  DeformCastTestScene scene("fig2", 96);
  scene.ResetCamera();
  scene.Window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> reference = scene.Pixels();
  DC_CHECK(FractionDiffering(reference, reference, 0) == 0.0);

  {
    SecondView second(scene);
    DC_CHECK(FractionDiffering(second.Render(), reference, 2) < 0.001);
    scene.Window->Render();
    DC_CHECK(FractionDiffering(scene.Pixels(), reference, 2) < 0.001);
    DC_CHECK(FractionDiffering(second.Render(), reference, 2) < 0.001);
    // The second window is destroyed here, the mapper lives on.
  }
  scene.Window->Render();
  DC_CHECK(FractionDiffering(scene.Pixels(), reference, 2) < 0.001);

  const int uploads = scene.Mapper->GetNumberOfFieldUploads();
  scene.Mapper->ReleaseGraphicsResources(scene.Window);
  scene.Window->Render();
  DC_CHECK(scene.Mapper->GetNumberOfFieldUploads() == uploads + 1);
  DC_CHECK(FractionDiffering(scene.Pixels(), reference, 2) < 0.001);

  SecondView third(scene);
  DC_CHECK(FractionDiffering(third.Render(), reference, 2) < 0.001);
  return deformcast_testing::Result();
}
