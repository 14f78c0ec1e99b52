// Plain VTK's ray caster, without DeformCast: a uniform 8^3 scalar volume in
// an offscreen 32 x 32 window, with a render pass of the test's on the
// volume's property keys to watch what VTK composes. The truth that tests of
// VTK's own behaviour hold the mapper to.
#ifndef DeformCastPlainVtkScene_h
#define DeformCastPlainVtkScene_h

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseVectorKey.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderPass.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

struct DeformCastPlainVtkScene
{
  vtkNew<vtkImageData> Image;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit DeformCastPlainVtkScene(vtkOpenGLRenderPass* watcher)
  {
    this->Image->SetDimensions(8, 8, 8);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfTuples(this->Image->GetNumberOfPoints());
    values->Fill(0.5);
    this->Image->GetPointData()->SetScalars(values);
    this->Mapper->SetInputData(this->Image);
    this->Volume->SetMapper(this->Mapper);
    vtkNew<vtkInformation> keys;
    vtkOpenGLRenderPass::RenderPasses()->Append(keys, watcher);
    this->Volume->SetPropertyKeys(keys);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(32, 32);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
  }
};

#endif
