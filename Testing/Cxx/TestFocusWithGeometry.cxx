// Opaque geometry intermixed with the deformation volume: a sphere pierces
// the source's growth feature and a plane cuts through the sink's, so the
// features must end at the geometry's depth, in front and behind.
#include "DeformCastTestScene.h"

#include <vtkActor.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkSphereSource.h>

int TestFocusWithGeometry(int argc, char* argv[])
{
  DeformCastTestScene scene;

  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(18.0, 18.0, 32.0);
  sphere->SetRadius(10.0);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(0.8, 0.2, 0.2);
  scene.Renderer->AddActor(sphereActor);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(30.0, 30.0, 32.0);
  plane->SetPoint1(62.0, 30.0, 32.0);
  plane->SetPoint2(30.0, 62.0, 32.0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(planeMapper);
  planeActor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  scene.Renderer->AddActor(planeActor);

  scene.ResetCamera();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}
