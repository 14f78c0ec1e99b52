// The smallest embedding of vtkDeformationVolumeMapper: a synthetic field,
// its growth features, an offscreen render written to a PNG.
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: EmbedMapper OUT.png\n";
    return 2;
  }
  vtkNew<vtkSyntheticDeformationSource> field;
  field->ApplyPreset("fig2");

  vtkNew<vtkDeformationVolumeMapper> mapper;
  mapper->SetFieldInputConnection(field->GetOutputPort());
  mapper->GetDeformationProperty()->SetScale(1.5);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(200, 200);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[1]);
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0 ? 0 : 1;
}
