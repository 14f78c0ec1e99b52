// Volumes longer than the GPU's largest 3D texture (llvmpipe: 2048) along
// one axis, kept small in memory (2100 x 4 x 4): a field that long gets a
// clear error and nothing drawn; a scalar volume that long is split into
// blocks by VTK's partitioning and draws the same focus as a short scalar
// volume over the same box.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkTextureObject.h>

namespace
{
vtkSmartPointer<vtkImageData> Constant(int nx, int components, double length)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, 4, 4);
  image->SetSpacing(length / (nx - 1), 21.0, 21.0);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(components);
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  values->FillValue(0.0f);
  image->GetPointData()->SetScalars(values);
  return image;
}
}

int TestDeformationMapperLargeVolumes(int, char*[])
{
  DeformCastTestScene scene("fig2", 128);
  scene.ResetCamera();
  scene.Window->Render();
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(
    vtkOpenGLRenderWindow::SafeDownCast(scene.Window.Get()));
  std::cout << "GL_MAX_3D_TEXTURE_SIZE: " << largest << "\n";
  DC_CHECK(largest > 0);
  const int longer = largest + 52;

  // The same box and values, in 64 voxels and in more than fit one texture.
  scene.Mapper->SetInputData(Constant(64, 1, 63.0));
  scene.Window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> reference = scene.Pixels();
  vtkNew<vtkUnsignedCharArray> white;
  white->SetNumberOfValues(reference->GetNumberOfValues());
  white->FillValue(255);
  DC_CHECK(FractionDiffering(reference, white, 8) > 0.05); // the focus shows

  scene.Mapper->SetInputData(Constant(longer, 1, 63.0));
  DC_CHECK(scene.RenderErrors().empty());
  const double differing = FractionDiffering(reference, scene.Pixels(), 8);
  std::cout << "long scalar volume, pixels differing from the short one: " << differing << "\n";
  DC_CHECK(differing < 0.001);

  // A field that long: a clear error and no crash.
  scene.Mapper->SetInputConnection(nullptr);
  scene.Mapper->SetFieldInputData(Constant(longer, 3, 63.0));
  const std::string fieldErrors = scene.RenderErrors();
  DC_CHECK(fieldErrors.find("the field exceeds the GPU's largest 3D texture (" +
             std::to_string(largest) + ")") != std::string::npos);
  return deformcast_testing::Result();
}
