#include "CameraOptions.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace deformcast
{
namespace
{
struct NamedView
{
  const char* Name;
  double Projection[3]; // the direction the camera looks in, LPS
  double Up[3];
};

// LPS: +x the patient's left, +y posterior, +z superior.
const NamedView NamedViews[] = {
  { "axial", { 0, 0, 1 }, { 0, -1, 0 } },
  { "coronal", { 0, 1, 0 }, { 0, 0, 1 } },
  { "sagittal", { -1, 0, 0 }, { 0, 0, 1 } },
};

const NamedView* FindView(const std::string& name)
{
  for (const NamedView& view : NamedViews)
  {
    if (name == view.Name)
    {
      return &view;
    }
  }
  throw UsageError("render: option --view needs axial, coronal or sagittal, not '" + name + "'");
}
}

std::vector<OptionSpec> CameraSpecs()
{
  return {
    { "--view", "axial|coronal|sagittal",
      "look along the patient (LPS) axes, radiologically: axial from the feet, coronal from "
      "the front, sagittal from the patient's left (default: an oblique view)" },
    { "--azimuth", "DEG", "camera azimuth about the view up (default 30; 0 with --view)" },
    { "--elevation", "DEG", "camera elevation (default 20; 0 with --view)" },
    { "--zoom", "F", "camera zoom, F > 0 (default 1.2)" },
    { "--parallel", "", "parallel (orthographic) projection instead of perspective" },
  };
}

void ApplyCamera(const ParsedOptions& options, vtkRenderer* renderer, bool standsAlongZ)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const bool named = options.Has("--view");
  if (named)
  {
    const NamedView* view = FindView(options.Get("--view"));
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(-view->Projection[0], -view->Projection[1], -view->Projection[2]);
    camera->SetViewUp(view->Up[0], view->Up[1], view->Up[2]);
  }
  else if (standsAlongZ)
  {
    camera->SetPosition(0.0, -1.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
  }
  const double zoom = options.GetNumber("--zoom", 1.2);
  if (!(zoom > 0.0))
  {
    throw UsageError("render: option --zoom needs F > 0, not '" + options.Get("--zoom") + "'");
  }
  // Parallel before the reset: the reset fits the parallel scale to the bounds.
  camera->SetParallelProjection(options.Has("--parallel"));
  renderer->ResetCamera();
  camera->Azimuth(options.GetNumber("--azimuth", named ? 0.0 : 30.0));
  camera->Elevation(options.GetNumber("--elevation", named ? 0.0 : 20.0));
  camera->OrthogonalizeViewUp();
  camera->Zoom(zoom);
  renderer->ResetCameraClippingRange();
}
}
