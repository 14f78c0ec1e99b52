// GPU memory smaller than the scene (GPUMemoryLimit stands in for a small
// GPU: llvmpipe keeps textures in host memory and never runs out): the
// scalar volume is split into blocks that fit beside the field and draws as
// unsplit; a field whose textures do not fit is refused with an error saying
// what it needs, and the scalar still draws alone; a budget nothing fits
// gives an error and no crash.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"

#include "vtkDeformationGPUMemory.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>

namespace
{
int ScalarBlockCount(vtkDeformationVolumeMapper* mapper)
{
  int blocks[3];
  mapper->GetScalarBlocks(blocks);
  std::cout << "scalar blocks: " << blocks[0] << " x " << blocks[1] << " x " << blocks[2] << "\n";
  return blocks[0] * blocks[1] * blocks[2];
}
}

int TestDeformationMapperGPUMemory(int, char*[])
{
  DeformCastKneeScene scene(200);
  scene.SideView();
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(ScalarBlockCount(scene.Mapper) == 1);
  vtkSmartPointer<vtkUnsignedCharArray> reference = scene.Pixels();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(scene.Window.Get());
  const vtkIdType reportedFree = vtkDeformationGPUMemory::ReportedFree(window);
  std::cout << "GPU memory reported free: " << reportedFree
            << " bytes (-1: the GPU does not say)\n";
  // llvmpipe's reports (Mesa 25.0's a few MiB, whatever the host has) are
  // no budget: it keeps textures in host memory.
  const std::string capabilities = window->ReportCapabilities();
  if (capabilities.find("OpenGL renderer string: llvmpipe") != std::string::npos)
  {
    DC_CHECK(reportedFree == vtkDeformationGPUMemory::Unknown);
  }

  // The knee's field (float xyz, stored as RGBA) and its half-float measure texture; the
  // knee scalar as VTK uploads it.
  vtkImageData* field = scene.Mapper->GetFieldInput();
  const vtkIdType fieldBytes = field->GetNumberOfPoints() * (16 + 2);
  vtkImageData* scalar = scene.Knee->GetOutput();
  const vtkIdType scalarBytes = scalar->GetNumberOfPoints() *
    vtkDeformationGPUMemory::TexelBytes(scalar->GetPointData()->GetScalars());
  std::cout << "field textures " << fieldBytes << " bytes, scalar " << scalarBytes << " bytes\n";

  // Room for the field and a third of the scalar: blocks, the same image.
  scene.Mapper->SetGPUMemoryLimit(fieldBytes + scalarBytes / 3);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(ScalarBlockCount(scene.Mapper) >= 3);
  const double differing = FractionDiffering(reference, scene.Pixels(), 8);
  std::cout << "scalar in blocks, channels differing from one block: " << differing << "\n";
  DC_CHECK(differing < 0.002);

  // No room for the field: refused, saying what it needs; the scalar alone.
  scene.Mapper->SetGPUMemoryLimit(fieldBytes - 1);
  const std::string refused = scene.RenderErrors();
  std::cout << refused << "\n";
  DC_CHECK(refused.find("the field's textures need " + vtkDeformationGPUMemory::Describe(fieldBytes) +
             " of GPU memory, more than the") != std::string::npos);
  vtkSmartPointer<vtkUnsignedCharArray> scalarAlone = scene.Pixels();
  DC_CHECK(FractionDiffering(reference, scalarAlone, 8) > 0.001);

  // Room for no block of two planes (32 bytes): an error, and no crash.
  scene.Mapper->SetGPUMemoryLimit(16);
  const std::string nothing = scene.RenderErrors();
  std::cout << nothing << "\n";
  DC_CHECK(nothing.find("the scalar volume does not fit") != std::string::npos);

  // The limit lifted: the scene draws as before.
  scene.Mapper->SetGPUMemoryLimit(0);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(FractionDiffering(reference, scene.Pixels(), 8) < 0.002);
  return deformcast_testing::Result();
}
