// The scene the render tests share: a synthetic preset through
// vtkDeformationVolumeMapper, seen as `deformview render` sees it by default
// (azimuth 30, elevation 20, zoom 1.2), offscreen at 300 x 300.
#ifndef DeformViewTestScene_h
#define DeformViewTestScene_h

#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <string>

struct DeformViewTestScene
{
  vtkNew<vtkSyntheticDeformationSource> Source;
  vtkNew<vtkDeformationVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit DeformViewTestScene(const std::string& preset = "fig2", int size = 300)
  {
    this->Source->ApplyPreset(preset);
    this->Mapper->SetFieldInputConnection(this->Source->GetOutputPort());
    this->Volume->SetMapper(this->Mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
  }

  vtkDeformationVolumeProperty* Property() { return this->Mapper->GetDeformationProperty(); }

  void ResetCamera()
  {
    this->Renderer->ResetCamera();
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->Azimuth(30.0);
    camera->Elevation(20.0);
    camera->OrthogonalizeViewUp();
    camera->Zoom(1.2);
    this->Renderer->ResetCameraClippingRange();
  }
};

#endif
