// Explore: the knee scene in a VTK window, its parameters on keys, so that a
// user can feel what scale, thresholds, morph and overlay do (paper 3.1-3.3).
//
//   Explore [--offscreen -o OUT.png] [--keys KEYS] [--drag KEYS]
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
// h and H drag the scale: while they repeat, the mapper shows growth live
// (the property's Interacting), and half a second after the last one it
// settles on the measure texture of the final h.
// --keys replays KEYS before the first frame; --offscreen renders one frame
// to OUT.png and prints the parameters it ended with (the test's path).
// --drag then presses KEYS one frame each, as a held key would, settles,
// and prints where each frame read growth from.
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
#include <vtkTimerLog.h>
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

const char* StorageName(int storage)
{
  switch (storage)
  {
    case vtkDeformationVolumeProperty::GROWTH_LIVE:
      return "live";
    case vtkDeformationVolumeProperty::GROWTH_FLOAT_TEXTURE:
      return "float texture";
    default:
      return "half texture";
  }
}

struct Scene
{
  Parameters State;
  vtkDeformationVolumeMapper* Mapper = nullptr;
  vtkDeformationVolumeProperty* Property = nullptr;
  vtkTextActor* Legend = nullptr;
  vtkRenderWindow* Window = nullptr;

  void Update()
  {
    this->State.ApplyTo(this->Property);
    this->Legend->SetInput(
      (this->State.Describe() + "\nkeys h/H g/G c/C t/T o y/Y s l/L m (capitals raise)").c_str());
  }

  /// A key's change; h and H start (or go on) dragging the scale.
  bool Press(char key)
  {
    if (!this->State.Press(key))
    {
      return false;
    }
    if (key == 'h' || key == 'H')
    {
      this->Property->InteractingOn();
    }
    this->Update();
    return true;
  }

  /// The drag is over: the next frame reads the measure texture.
  void Settle() { this->Property->InteractingOff(); }

  std::string DescribeFrame() const
  {
    std::ostringstream text;
    text << "h " << this->State.Scale << ", growth "
         << StorageName(this->Property->GetGrowthStorageInUse()) << ", measures computed "
         << this->Mapper->GetNumberOfMeasureComputations();
    return text.str();
  }
};

/// Half a second without a scale key ends the drag.
constexpr unsigned long SettleMilliseconds = 500;

struct Window
{
  Scene* View = nullptr;
  vtkRenderWindowInteractor* Interactor = nullptr;
  int SettleTimer = 0;
};

void OnKey(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* window = static_cast<Window*>(clientData);
  const char key = window->Interactor->GetKeyCode();
  if (!window->View->Press(key))
  {
    return;
  }
  if (window->View->Property->GetInteracting())
  {
    if (window->SettleTimer)
    {
      window->Interactor->DestroyTimer(window->SettleTimer);
    }
    window->SettleTimer = window->Interactor->CreateOneShotTimer(SettleMilliseconds);
  }
  window->View->Window->Render();
}

void OnTimer(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* window = static_cast<Window*>(clientData);
  if (window->SettleTimer && *static_cast<int*>(callData) == window->SettleTimer)
  {
    window->SettleTimer = 0;
    window->View->Settle();
    window->View->Window->Render();
  }
}
}

int main(int argc, char* argv[])
{
  bool offscreen = false;
  std::string output;
  std::string keys;
  std::string drag;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--offscreen")
    {
      offscreen = true;
    }
    else if ((argument == "-o" || argument == "--keys" || argument == "--drag") && i + 1 < argc)
    {
      (argument == "-o" ? output : argument == "--keys" ? keys : drag) = argv[++i];
    }
    else
    {
      std::cerr << "usage: Explore [--offscreen -o OUT.png] [--keys KEYS] [--drag KEYS]\n";
      return 2;
    }
  }
  if (offscreen && output.empty())
  {
    std::cerr << "Explore: --offscreen needs -o OUT.png\n";
    return 2;
  }
  if (!drag.empty() && !offscreen)
  {
    std::cerr << "Explore: --drag needs --offscreen\n";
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
  scene.Mapper = mapper;
  scene.Property = mapper->GetDeformationProperty();
  scene.Legend = legend;
  scene.Window = window;
  for (const char key : keys + drag)
  {
    if (!Parameters().Press(key))
    {
      std::cerr << "Explore: '" << key << "' is not a key of this example\n";
      return 2;
    }
  }
  for (const char key : keys)
  {
    scene.State.Press(key);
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
    if (!drag.empty())
    {
      std::cout << "first frame: " << scene.DescribeFrame() << "\n";
      for (const char key : drag)
      {
        scene.Press(key);
        vtkNew<vtkTimerLog> timer;
        timer->StartTimer();
        window->Render();
        timer->StopTimer();
        std::cout << "drag " << key << ": " << scene.DescribeFrame() << "\n";
        std::cerr << "drag " << key << ": " << timer->GetElapsedTime() * 1e3 << " ms\n";
      }
      scene.Settle();
      window->Render();
      std::cout << "settled: " << scene.DescribeFrame() << "\n";
    }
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
  Window events{ &scene, interactor };
  vtkNew<vtkCallbackCommand> onKey;
  onKey->SetCallback(OnKey);
  onKey->SetClientData(&events);
  interactor->AddObserver(vtkCommand::KeyPressEvent, onKey);
  vtkNew<vtkCallbackCommand> onTimer;
  onTimer->SetCallback(OnTimer);
  onTimer->SetClientData(&events);
  interactor->AddObserver(vtkCommand::TimerEvent, onTimer);
  window->Render();
  interactor->Start();
  return 0;
}
