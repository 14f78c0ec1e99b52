// The scene the render tests share: a synthetic preset through
// vtkDeformationVolumeMapper, seen as `deformcast render` sees it by default
// (azimuth 30, elevation 20, zoom 1.2), offscreen at 300 x 300, with linear
// interpolation of a scalar volume (as the command line sets it).
#ifndef DeformCastTestScene_h
#define DeformCastTestScene_h

#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTestErrorObserver.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <cmath>
#include <string>

/**
 * A scalar ball on the presets' 64^3 grid: 1 inside, 0 outside, a logistic
 * step of width @a edge at @a radius around (32, 32, 32), so that its
 * silhouette seen along z passes through (32, 32 +- radius, 32).
 */
inline vtkSmartPointer<vtkImageData> DeformCastBall(double radius, double edge)
{
  auto ball = vtkSmartPointer<vtkImageData>::New();
  ball->SetDimensions(64, 64, 64);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(ball->GetNumberOfPoints());
  for (vtkIdType id = 0; id < ball->GetNumberOfPoints(); ++id)
  {
    double x[3];
    ball->GetPoint(id, x);
    const double r =
      std::sqrt((x[0] - 32) * (x[0] - 32) + (x[1] - 32) * (x[1] - 32) + (x[2] - 32) * (x[2] - 32));
    values->SetValue(id, static_cast<float>(1.0 / (1.0 + std::exp((r - radius) / edge))));
  }
  ball->GetPointData()->SetScalars(values);
  return ball;
}

struct DeformCastTestScene
{
  vtkNew<vtkSyntheticDeformationSource> Source;
  vtkNew<vtkDeformationVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  explicit DeformCastTestScene(const std::string& preset = "fig2", int size = 300)
  {
    this->Source->ApplyPreset(preset);
    this->Mapper->SetFieldInputConnection(this->Source->GetOutputPort());
    this->Volume->SetMapper(this->Mapper);
    // Contours read the scalar through VTK's texture, with its filtering.
    this->Volume->GetProperty()->SetInterpolationTypeToLinear();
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

  /// The rendered colour (0..1) where the world point @a x projects.
  std::array<double, 3> ColorAt(const double x[3])
  {
    this->Renderer->SetWorldPoint(x[0], x[1], x[2], 1.0);
    this->Renderer->WorldToDisplay();
    const double* display = this->Renderer->GetDisplayPoint();
    const int px = static_cast<int>(std::lround(display[0]));
    const int py = static_cast<int>(std::lround(display[1]));
    vtkNew<vtkUnsignedCharArray> pixel;
    this->Window->GetPixelData(px, py, px, py, 0, pixel);
    return { pixel->GetValue(0) / 255.0, pixel->GetValue(1) / 255.0, pixel->GetValue(2) / 255.0 };
  }

  /// Renders a frame; what the mapper reported as errors meanwhile.
  std::string RenderErrors()
  {
    vtkNew<vtkTest::ErrorObserver> errors;
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, errors);
    this->Window->Render();
    this->Mapper->RemoveObserver(errors);
    return errors->GetErrorMessage();
  }

  /// The rendered image, RGB.
  vtkSmartPointer<vtkUnsignedCharArray> Pixels()
  {
    auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
    const int* size = this->Window->GetSize();
    this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
    return pixels;
  }
};

/// Fraction of pixel channels that differ by more than @a tolerance (0..255).
inline double FractionDiffering(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b, int tolerance)
{
  if (a->GetNumberOfValues() != b->GetNumberOfValues() || a->GetNumberOfValues() == 0)
  {
    return 1.0;
  }
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    differing += std::abs(int(a->GetValue(i)) - int(b->GetValue(i))) > tolerance;
  }
  return static_cast<double>(differing) / a->GetNumberOfValues();
}

#endif
