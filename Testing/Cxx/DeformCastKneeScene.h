// The context tests' scene: vtkSyntheticKneeSource downsampled to
// 128 x 128 x 40 (1.2 x 1.2 x 4 mm, keeping the protocol's anisotropy), and
// the knee preset's field on its own coarser grid (a growth blob in the
// muscle beside the joint, a shear around the femur), seen from the side at
// 300 x 300.
#ifndef DeformCastKneeScene_h
#define DeformCastKneeScene_h

#include "DeformCastTestScene.h"
#include "vtkSyntheticKneeSource.h"

struct DeformCastKneeScene : DeformCastTestScene
{
  vtkNew<vtkSyntheticKneeSource> Knee;
  /// The knee preset's growth blob.
  const double BlobCentre[3] = { 118.0, 76.8, 76.0 };

  explicit DeformCastKneeScene(int size = 300)
    : DeformCastTestScene("knee", size)
  {
    this->Knee->SetDimensions(128, 128, 40);
    this->Mapper->SetInputConnection(this->Knee->GetOutputPort());
  }

  /// From the side (-y), the leg upright, turned 30 degrees.
  void SideView()
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(76.8, 76.8, 80.0);
    camera->SetPosition(76.8, -400.0, 80.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->Azimuth(30.0);
    this->Renderer->ResetCamera();
    camera->Zoom(1.3);
    this->Renderer->ResetCameraClippingRange();
  }
};

#endif
