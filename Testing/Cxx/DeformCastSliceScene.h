// Fields, anatomy and windows for the tests of vtkDeformationSliceView.
#ifndef DeformCastSliceScene_h
#define DeformCastSliceScene_h

#include "vtkDeformationSliceView.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

namespace deformcast_slice_testing
{
inline vtkSmartPointer<vtkImageData> Preset(const char* name)
{
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset(name);
  source->Update();
  return source->GetOutput();
}

/// The knee's anatomy, coarser than the render's (the tests' time).
inline vtkSmartPointer<vtkImageData> KneeAnatomy()
{
  vtkNew<vtkSyntheticKneeSource> knee;
  knee->SetDimensions(160, 160, 80);
  knee->Update();
  return knee->GetOutput();
}

/// A sink strong enough to fold: det J = (1 - s)^3 at its centre, here -0.125.
inline vtkSmartPointer<vtkImageData> FoldingSink()
{
  vtkNew<vtkSyntheticDeformationSource> source;
  source->SetDimensions(48, 48, 48);
  const double centre[3] = { 23.5, 23.5, 23.5 };
  const double axis[3] = { 0.0, 0.0, 1.0 };
  source->AddPrimitive(vtkSyntheticDeformationSource::SINK, centre, 1.5, 5.0, axis);
  const double rotationCentre[3] = { 12.0, 30.0, 23.5 };
  source->AddPrimitive(vtkSyntheticDeformationSource::ROTATION, rotationCentre, 0.8, 6.0, axis);
  source->Update();
  return source->GetOutput();
}

/// A window of @a count square viewports side by side, @a size pixels each.
struct SliceWindow
{
  vtkNew<vtkRenderWindow> Window;
  int Count;

  SliceWindow(int count, int size = 240)
    : Count(count)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(size * count, size);
  }

  /// Populates viewport @a index with @a view; false where Populate refuses.
  bool Add(vtkDeformationSliceView* view, int index)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(static_cast<double>(index) / this->Count, 0.0,
      static_cast<double>(index + 1) / this->Count, 1.0);
    this->Window->AddRenderer(renderer);
    return view->Populate(renderer);
  }

  vtkSmartPointer<vtkImageData> Capture()
  {
    this->Window->Render();
    vtkNew<vtkWindowToImageFilter> capture;
    capture->SetInput(this->Window);
    capture->Update();
    vtkSmartPointer<vtkImageData> image = capture->GetOutput();
    return image;
  }
};
}

#endif
