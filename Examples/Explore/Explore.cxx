// Explore: the knee scene in a VTK window, its parameters on keys, so that a
// user can feel what scale, thresholds, morph and overlay do (paper 3.1-3.3).
//
//   Explore [--offscreen -o OUT.png] [--keys KEYS]
//
// Keys (a capital raises, a small letter lowers):
//   h / H   derivative scale h (central differences, voxels)
//   g / G   growth threshold: where the focus opacity and interest start
//   c / C   contour threshold: where the static context's interest starts
//   t / T   morph t (context sampled at p + t u(p); outside [0, 1] caricature)
//   o       deformed-contour overlay on / off (dynamic context)
//   y / Y   the overlay's t1
//   s       noise smeared along u on / off (dynamic context)
//   l / L   the smear's length L (noise sampled at p + lambda u(p), lambda in [0, L])
//   m       focus: growth / magnitude
//   x       stripes along u: off / fixed colour / by angle / by |u| (paper fig. 6)
//   p       Phong lighting on / off
// --keys replays KEYS before the first frame; --offscreen renders one frame
// to OUT.png and prints the parameters it ended with (the test's path).
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
const char* const StripeNames[] = { "fixed colour", "by angle", "by |u|" };

/// What the keys change, applied to the property as a whole.
struct Parameters
{
  double Scale = 1.0;
  double GrowthThreshold = 0.1;
  double ContourThreshold = 0.01;
  double Morph = 0.0;
  bool Overlay = false;
  double OverlayMorph = 3.0;
  bool Smear = false;
  double SmearLength = 2.0;
  bool Magnitude = false;
  /// -1 off, else a vtkDeformationVolumeProperty::StripeColorings value.
  int Stripes = -1;
  bool Lighting = false;

  void ApplyTo(vtkDeformationVolumeProperty* property) const
  {
    property->SetScale(this->Scale);
    property->SetFocusMeasure(this->Magnitude ? vtkDeformationVolumeProperty::MAGNITUDE
                                              : vtkDeformationVolumeProperty::GROWTH);
    const double growthFull = 3.0 * this->GrowthThreshold + 1e-6;
    property->SetGrowthOpacity(vtkDeformationVolumeProperty::OpacityRamp(
      this->GrowthThreshold, std::min(1.0, growthFull), 0.5, 1.0));
    property->SetFocusInterest(this->GrowthThreshold, growthFull);
    const double contourFull = 5.0 * this->ContourThreshold + 1e-6;
    property->SetContourOpacity(vtkDeformationVolumeProperty::OpacityRamp(
      this->ContourThreshold, contourFull, 0.6, std::max(1.0, contourFull)));
    property->SetStaticContextInterest(this->ContourThreshold, contourFull);
    property->SetMorph(this->Morph);
    property->SetOverlay(this->Overlay);
    property->SetOverlayMorph(this->OverlayMorph);
    property->SetSmear(this->Smear);
    property->SetSmearLength(this->SmearLength);
    property->SetStripes(this->Stripes >= 0);
    property->SetStripeColoring(std::max(0, this->Stripes));
    property->SetLighting(this->Lighting);
  }

  /// Applies one key; false for a key that changes nothing.
  bool Press(char key)
  {
    switch (key)
    {
      case 'h':
        this->Scale = std::max(1.0, this->Scale - 0.5);
        return true;
      case 'H':
        this->Scale = std::min(8.0, this->Scale + 0.5);
        return true;
      case 'g':
        this->GrowthThreshold = std::max(0.01, this->GrowthThreshold - 0.02);
        return true;
      case 'G':
        this->GrowthThreshold = std::min(0.9, this->GrowthThreshold + 0.02);
        return true;
      case 'c':
        this->ContourThreshold = std::max(0.002, this->ContourThreshold * 0.5);
        return true;
      case 'C':
        this->ContourThreshold = std::min(0.5, this->ContourThreshold * 2.0);
        return true;
      case 't':
        this->Morph -= 0.25;
        return true;
      case 'T':
        this->Morph += 0.25;
        return true;
      case 'o':
        this->Overlay = !this->Overlay;
        return true;
      case 'y':
        this->OverlayMorph -= 0.5;
        return true;
      case 'Y':
        this->OverlayMorph += 0.5;
        return true;
      case 's':
        this->Smear = !this->Smear;
        return true;
      case 'l':
        this->SmearLength = std::max(0.0, this->SmearLength - 0.5);
        return true;
      case 'L':
        this->SmearLength += 0.5;
        return true;
      case 'm':
        this->Magnitude = !this->Magnitude;
        return true;
      case 'x':
        this->Stripes = this->Stripes == vtkDeformationVolumeProperty::STRIPE_MAGNITUDE
          ? -1
          : this->Stripes + 1;
        return true;
      case 'p':
        this->Lighting = !this->Lighting;
        return true;
      default:
        return false;
    }
  }

  std::string Describe() const
  {
    std::ostringstream text;
    text << "h " << this->Scale << ", growth threshold " << this->GrowthThreshold
         << ", contour threshold " << this->ContourThreshold << "\nmorph t " << this->Morph
         << ", overlay " << (this->Overlay ? "on" : "off") << " at t1 " << this->OverlayMorph
         << "\nsmear " << (this->Smear ? "on" : "off") << " of length " << this->SmearLength
         << ", focus " << (this->Magnitude ? "magnitude" : "growth") << "\nstripes "
         << (this->Stripes < 0 ? "off" : StripeNames[this->Stripes]) << ", lighting "
         << (this->Lighting ? "on" : "off");
    return text.str();
  }
};

struct Scene
{
  Parameters State;
  vtkDeformationVolumeProperty* Property = nullptr;
  vtkTextActor* Legend = nullptr;
  vtkRenderWindow* Window = nullptr;

  void Update()
  {
    this->State.ApplyTo(this->Property);
    this->Legend->SetInput(
      (this->State.Describe() + "\nkeys h/H g/G c/C t/T o y/Y s l/L m (capitals raise)").c_str());
  }
};

void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* scene = static_cast<Scene*>(clientData);
  const char key = static_cast<vtkRenderWindowInteractor*>(caller)->GetKeyCode();
  if (scene->State.Press(key))
  {
    scene->Update();
    scene->Window->Render();
  }
}
}

int main(int argc, char* argv[])
{
  bool offscreen = false;
  std::string output;
  std::string keys;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--offscreen")
    {
      offscreen = true;
    }
    else if ((argument == "-o" || argument == "--keys") && i + 1 < argc)
    {
      (argument == "-o" ? output : keys) = argv[++i];
    }
    else
    {
      std::cerr << "usage: Explore [--offscreen -o OUT.png] [--keys KEYS]\n";
      return 2;
    }
  }
  if (offscreen && output.empty())
  {
    std::cerr << "Explore: --offscreen needs -o OUT.png\n";
    return 2;
  }

  // The knee at a quarter of its in-plane resolution: interactive on a CPU rasteriser.
  vtkNew<vtkSyntheticKneeSource> knee;
  knee->SetDimensions(128, 128, 40);
  vtkNew<vtkSyntheticDeformationSource> field;
  field->ApplyPreset("knee");

  vtkNew<vtkDeformationVolumeMapper> mapper;
  mapper->SetInputConnection(knee->GetOutputPort());
  mapper->SetFieldInputConnection(field->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  // Contours need the scalar's gradient: trilinear, not VTK's nearest default.
  volume->GetProperty()->SetInterpolationTypeToLinear();

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkTextActor> legend;
  legend->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  legend->GetTextProperty()->SetFontSize(11);
  legend->SetDisplayPosition(8, 8);
  renderer->AddActor2D(legend);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(offscreen ? 300 : 700, offscreen ? 300 : 700);
  window->SetOffScreenRendering(offscreen ? 1 : 0);
  window->AddRenderer(renderer);

  Scene scene;
  scene.Property = mapper->GetDeformationProperty();
  scene.Legend = legend;
  scene.Window = window;
  for (const char key : keys)
  {
    if (!scene.State.Press(key))
    {
      std::cerr << "Explore: '" << key << "' is not a key of this example\n";
      return 2;
    }
  }
  scene.Update();

  // From the side (-y), the leg upright, turned 30 degrees.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(76.8, 76.8, 80.0);
  camera->SetPosition(76.8, -400.0, 80.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(30.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);

  if (offscreen)
  {
    window->Render();
    vtkNew<vtkWindowToImageFilter> capture;
    capture->SetInput(window);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(output.c_str());
    writer->SetInputConnection(capture->GetOutputPort());
    writer->Write();
    std::cout << scene.State.Describe() << "\n";
    return writer->GetErrorCode() == 0 ? 0 : 1;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkCallbackCommand> onKey;
  onKey->SetCallback(OnKey);
  onKey->SetClientData(&scene);
  interactor->AddObserver(vtkCommand::KeyPressEvent, onKey);
  window->Render();
  interactor->Start();
  return 0;
}
