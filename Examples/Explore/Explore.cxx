// Explore: the knee scene in a VTK window, its parameters on keys, so that a
// user can feel what scale, thresholds, morph and overlay do (paper 3.1-3.3),
// and beside it one slice through the field (vtkDeformationSliceView: the
// knee's scalar in grey, growth over it, folds in the fold colour), its plane
// drawn as an outline in the volume, and under the mouse there the values
// `deformcast probe` prints.
//
//   Explore [--offscreen -o OUT.png] [--keys KEYS] [--drag KEYS] [--hover X,Y]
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
//   f       folds by central differences / by the digital criterion (Liu et al.)
//   v       the slice's plane: axial / coronal / sagittal (each keeps its place)
//   [ / ]   the slice one voxel plane down / up its normal (so does the mouse
//           wheel over the slice, in the window)
// The window is split: the volume on the left, the slice on the right (the
// volume's camera keys and mouse act on the volume wherever the pointer is;
// the wheel over the slice moves the plane instead of zooming). Over the
// slice, the text at its bottom left reads, at the point under the mouse:
// the physical point, the field's voxel nearest to it, u interpolated
// trilinearly there and u at the voxel, det J, g and the fold flag (central
// differences at h = 1, the slice's own measures, and the digital criterion),
// as `deformcast probe --point` prints them.
// h and H drag the scale: while they repeat, the mapper shows growth live
// (the property's Interacting), and half a second after the last one it
// settles on the measure texture of the final h.
// --keys replays KEYS before the first frame; --offscreen renders one frame
// to OUT.png and prints the parameters it ended with, the slice's plane and
// position last (the test's path). --drag then presses KEYS one frame each,
// as a held key would, settles, and prints where each frame read growth from.
// --hover X,Y (with --offscreen) puts the mouse on pixel X,Y of OUT.png
// (x from the left, y from the top) after the keys and prints the readout
// there, which OUT.png then shows too.
#include "vtkDeformationMeasures.h"
#include "vtkDeformationSliceView.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkSyntheticDeformationSource.h"
#include "vtkSyntheticKneeSource.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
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
#include <cmath>
#include <iomanip>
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
  bool DigitalFolds = false;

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
    property->SetFoldCriterion(this->DigitalFolds ? vtkDeformationVolumeProperty::FOLD_DIGITAL
                                                  : vtkDeformationVolumeProperty::FOLD_CENTRAL);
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
        this->Stripes =
          this->Stripes == vtkDeformationVolumeProperty::STRIPE_MAGNITUDE ? -1 : this->Stripes + 1;
        return true;
      case 'p':
        this->Lighting = !this->Lighting;
        return true;
      case 'f':
        this->DigitalFolds = !this->DigitalFolds;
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
         << (this->Lighting ? "on" : "off") << ", folds "
         << (this->DigitalFolds ? "digital" : "central");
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

/// The slice beside the volume: which plane, where, and what lies under the
/// mouse there.
struct Slice
{
  vtkDeformationSliceView* View = nullptr;
  vtkRenderer* Renderer = nullptr;
  /// The plane's rectangle in the volume: four corners, one closed line.
  vtkPoints* Outline = nullptr;
  vtkTextActor* Readout = nullptr;
  /// The field with its displacement active, and its measures over the whole
  /// field, once (the knee's field is 49 x 49 x 40): the readout takes det J,
  /// g and the fold flag at the nearest voxel from them, as probe does (probe
  /// computes them on a block around the point, which gives the same values).
  vtkImageData* Field = nullptr;
  vtkImageData* Measures = nullptr;
  /// The voxel plane along each plane's normal (axial, coronal, sagittal).
  int Index[3] = { 0, 0, 0 };
  bool Digital = false;

  static bool IsKey(char key) { return key == 'v' || key == '[' || key == ']'; }

  /// Starts each plane at the field's middle voxel plane along the grid
  /// axis closest to its normal (the one GetIndexPosition steps along).
  void Initialize()
  {
    const int* extent = this->Field->GetExtent();
    const double* direction = this->Field->GetDirectionMatrix()->GetData();
    for (int plane = 0; plane < 3; ++plane)
    {
      const int normal = vtkDeformationSliceView::GetNormalAxis(plane);
      int gridAxis = 0;
      for (int column = 1; column < 3; ++column)
      {
        if (std::abs(direction[3 * normal + column]) > std::abs(direction[3 * normal + gridAxis]))
        {
          gridAxis = column;
        }
      }
      this->Index[plane] = (extent[2 * gridAxis] + extent[2 * gridAxis + 1]) / 2;
    }
  }

  /// A slice key's change; false where it changes nothing.
  bool Press(char key)
  {
    if (key == 'v')
    {
      this->View->SetPlane((this->View->GetPlane() + 1) % 3);
      return true;
    }
    return this->Move(key == ']' ? 1 : -1);
  }

  /// Moves the plane by @a steps voxel planes; false at the field's end.
  bool Move(int steps)
  {
    const int plane = this->View->GetPlane();
    double position;
    if (!this->View->GetIndexPosition(this->Index[plane] + steps, &position))
    {
      return false;
    }
    this->Index[plane] += steps;
    return true;
  }

  /// The slice (and the outline) at the current plane; the readout cleared.
  void Update(bool digitalFolds)
  {
    const int plane = this->View->GetPlane();
    double position = 0.0;
    this->View->GetIndexPosition(this->Index[plane], &position);
    this->View->SetPosition(position);
    this->View->SetFoldCriterion(
      digitalFolds ? vtkDeformationMeasures::FOLD_DIGITAL : vtkDeformationMeasures::FOLD_CENTRAL);
    this->Digital = digitalFolds;
    this->Renderer->RemoveAllViewProps();
    this->View->Populate(this->Renderer);
    this->Readout->SetInput("");
    this->Renderer->AddActor2D(this->Readout);

    // The plane's rectangle across the field's bounds.
    double bounds[6];
    this->Field->GetBounds(bounds);
    const int normal = vtkDeformationSliceView::GetNormalAxis(plane);
    const int first = (normal + 1) % 3;
    const int second = (normal + 2) % 3;
    for (int corner = 0; corner < 4; ++corner)
    {
      // Around the rectangle: (low, low), (high, low), (high, high), (low, high).
      double point[3];
      point[normal] = position;
      point[first] = bounds[2 * first + (corner == 1 || corner == 2 ? 1 : 0)];
      point[second] = bounds[2 * second + (corner >= 2 ? 1 : 0)];
      this->Outline->SetPoint(corner, point);
    }
    this->Outline->Modified();
  }

  std::string Describe() const
  {
    std::ostringstream text;
    text << "slice " << vtkDeformationSliceView::GetPlaneName(this->View->GetPlane()) << " at "
         << this->View->GetPosition() << " mm (voxel " << this->Index[this->View->GetPlane()]
         << ")";
    return text.str();
  }

  /// The physical point under display pixel @a x, @a y (VTK's, from the
  /// bottom); false off the slice's viewport. The camera looks along the
  /// plane's normal in parallel projection: the pixel's world point at any
  /// depth, moved onto the plane along the normal.
  bool PointAt(int x, int y, double point[3]) const
  {
    if (!this->Renderer->IsInViewport(x, y))
    {
      return false;
    }
    this->Renderer->SetDisplayPoint(x, y, 0.5);
    this->Renderer->DisplayToWorld();
    double world[4];
    this->Renderer->GetWorldPoint(world);
    for (int axis = 0; axis < 3; ++axis)
    {
      point[axis] = world[axis] / world[3];
    }
    point[vtkDeformationSliceView::GetNormalAxis(this->View->GetPlane())] =
      this->View->GetPosition();
    return true;
  }

  /// What probe prints at @a point, in its words; empty outside the field.
  std::string ReadoutAt(const double point[3]) const
  {
    vtkImageData* field = this->Field;
    vtkDataArray* displacement = field->GetPointData()->GetVectors();
    double continuous[3];
    field->TransformPhysicalPointToContinuousIndex(point, continuous);
    const int* extent = field->GetExtent();
    int nearest[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      if (!(continuous[axis] >= extent[2 * axis] - 0.5 &&
            continuous[axis] <= extent[2 * axis + 1] + 0.5))
      {
        return std::string();
      }
      nearest[axis] = std::clamp(
        static_cast<int>(std::lround(continuous[axis])), extent[2 * axis], extent[2 * axis + 1]);
    }
    const vtkIdType id = field->ComputePointId(nearest);
    double voxel[3];
    field->TransformIndexToPhysicalPoint(nearest[0], nearest[1], nearest[2], voxel);
    double u[3];
    displacement->GetTuple(id, u);

    // u at the point itself: trilinear within its cell, as probe has it.
    double interpolated[3];
    vtkDeformationMeasures::InterpolateDisplacement(field, displacement, continuous, interpolated);

    double stencils[10];
    vtkDeformationMeasures::ComputeDigitalDeterminants(field, displacement, nearest[0] - extent[0],
      nearest[1] - extent[2], nearest[2] - extent[4], stencils);
    bool digitallyFolded = false;
    for (const double stencil : stencils)
    {
      digitallyFolded = digitallyFolded || !(stencil > 0.0);
    }

    vtkPointData* measured = this->Measures->GetPointData();
    const auto join = [](const double* values)
    {
      std::ostringstream text;
      text << std::setprecision(9) << values[0] << " " << values[1] << " " << values[2];
      return text.str();
    };
    std::ostringstream text;
    text << std::setprecision(9) << "point: " << join(point) << "\n"
         << "voxel: " << nearest[0] << " " << nearest[1] << " " << nearest[2] << " (at "
         << join(voxel) << ")\n"
         << "u_at_point: " << join(interpolated) << "\n"
         << "u: " << join(u) << "\n"
         << "det_J: "
         << measured->GetArray(vtkDeformationMeasures::DeterminantArrayName())->GetTuple1(id)
         << "\n"
         << "growth: "
         << measured->GetArray(vtkDeformationMeasures::GrowthArrayName())->GetTuple1(id) << "\n"
         << "fold: "
         << measured->GetArray(vtkDeformationMeasures::FoldMaskArrayName())->GetTuple1(id) << "\n"
         << "digital_fold: " << (digitallyFolded ? 1 : 0) << (this->Digital ? " (drawn)" : "");
    return text.str();
  }

  /// The readout for the mouse at display pixel @a x, @a y; true where the
  /// text changed.
  bool Hover(int x, int y)
  {
    double point[3];
    std::string text;
    if (this->PointAt(x, y, point))
    {
      text = this->ReadoutAt(point);
      if (text.empty())
      {
        text = "outside the field";
      }
    }
    const char* shown = this->Readout->GetInput();
    if (text == (shown ? shown : ""))
    {
      return false;
    }
    this->Readout->SetInput(text.c_str());
    return true;
  }
};

struct Scene
{
  Parameters State;
  Slice Plane;
  vtkDeformationVolumeMapper* Mapper = nullptr;
  vtkDeformationVolumeProperty* Property = nullptr;
  vtkTextActor* Legend = nullptr;
  vtkRenderWindow* Window = nullptr;

  static bool IsKey(char key) { return Parameters().Press(key) || Slice::IsKey(key); }

  void Update()
  {
    this->State.ApplyTo(this->Property);
    this->Legend->SetInput((this->Describe() +
      "\nkeys h/H g/G c/C t/T o y/Y s l/L m x p f (capitals raise)\nslice: v plane, [ ] or the "
      "wheel move it")
                             .c_str());
  }

  std::string Describe() const { return this->State.Describe() + "\n" + this->Plane.Describe(); }

  /// A key's change; h and H start (or go on) dragging the scale.
  bool Press(char key)
  {
    if (Slice::IsKey(key))
    {
      if (!this->Plane.Press(key))
      {
        return false;
      }
      this->Plane.Update(this->State.DigitalFolds);
      this->Update();
      return true;
    }
    if (!this->State.Press(key))
    {
      return false;
    }
    if (key == 'h' || key == 'H')
    {
      this->Property->InteractingOn();
    }
    if (key == 'f')
    {
      this->Plane.Update(this->State.DigitalFolds);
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
  vtkCommand* WheelCommand = nullptr;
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

/// The wheel over the slice moves its plane (and the volume's camera does
/// not zoom); elsewhere it is the interactor style's.
void OnWheel(vtkObject*, unsigned long event, void* clientData, void*)
{
  auto* window = static_cast<Window*>(clientData);
  const int* position = window->Interactor->GetEventPosition();
  Slice& slice = window->View->Plane;
  if (!slice.Renderer->IsInViewport(position[0], position[1]))
  {
    return;
  }
  window->WheelCommand->AbortFlagOn();
  if (slice.Move(event == vtkCommand::MouseWheelForwardEvent ? 1 : -1))
  {
    slice.Update(window->View->State.DigitalFolds);
    window->View->Update();
    slice.Hover(position[0], position[1]);
    window->View->Window->Render();
  }
}

/// The readout follows the mouse over the slice.
void OnMove(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* window = static_cast<Window*>(clientData);
  const int* position = window->Interactor->GetEventPosition();
  if (window->View->Plane.Hover(position[0], position[1]))
  {
    window->View->Window->Render();
  }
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
/// The command line: offscreen with -o, keys pressed before the first
/// frame, keys dragged after it, a pixel to hover.
struct Options
{
  bool Offscreen = false;
  std::string Output;
  std::string Keys;
  std::string Drag;
  int Hover[2] = { -1, -1 };
  bool Hovering = false;
};

/// False, having said why on stderr, for a bad command line.
bool ParseOptions(int argc, char* argv[], Options& options)
{
  const char* const usage =
    "usage: Explore [--offscreen -o OUT.png] [--keys KEYS] [--drag KEYS] [--hover X,Y]\n";
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--offscreen")
    {
      options.Offscreen = true;
    }
    else if ((argument == "-o" || argument == "--keys" || argument == "--drag") && i + 1 < argc)
    {
      (argument == "-o"          ? options.Output
          : argument == "--keys" ? options.Keys
                                 : options.Drag) = argv[++i];
    }
    else if (argument == "--hover" && i + 1 < argc)
    {
      std::istringstream text(argv[++i]);
      char comma = 0;
      int* hover = options.Hover;
      if (!(text >> hover[0] >> comma >> hover[1]) || comma != ',' || !text.eof() || hover[0] < 0 ||
        hover[1] < 0)
      {
        std::cerr << "Explore: --hover needs X,Y, a pixel of OUT.png, not '" << argv[i] << "'\n";
        return false;
      }
      options.Hovering = true;
    }
    else
    {
      std::cerr << usage;
      return false;
    }
  }
  const char* problem = options.Offscreen && options.Output.empty() ? "--offscreen needs -o OUT.png"
    : !options.Drag.empty() && !options.Offscreen                   ? "--drag needs --offscreen"
    : options.Hovering && !options.Offscreen
    ? "--hover needs --offscreen (in the window, move the mouse)"
    : nullptr;
  if (problem)
  {
    std::cerr << "Explore: " << problem << "\n";
  }
  return problem == nullptr;
}

/// Everything the example draws, held for its lifetime: the knee and its
/// field in the volume (left), a slice through them (right).
struct Objects
{
  vtkNew<vtkSyntheticKneeSource> Knee;
  vtkNew<vtkSyntheticDeformationSource> Field;
  vtkNew<vtkDeformationVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkTextActor> Legend;
  vtkNew<vtkPoints> Outline;
  vtkNew<vtkImageData> Displacement;
  vtkNew<vtkDeformationMeasures> Measures;
  vtkNew<vtkDeformationSliceView> SliceView;
  vtkNew<vtkRenderer> SliceRenderer;
  vtkNew<vtkTextActor> Readout;
  vtkNew<vtkRenderWindow> Window;
};

/// The volume: the knee at a quarter of its in-plane resolution
/// (interactive on a CPU rasteriser), its legend, and the slice's plane as
/// a rectangle across the field.
void BuildVolume(Objects& objects)
{
  objects.Knee->SetDimensions(128, 128, 40);
  objects.Field->ApplyPreset("knee");
  objects.Mapper->SetInputConnection(objects.Knee->GetOutputPort());
  objects.Mapper->SetFieldInputConnection(objects.Field->GetOutputPort());
  objects.Volume->SetMapper(objects.Mapper);
  // Contours need the scalar's gradient: trilinear, not VTK's nearest default.
  objects.Volume->GetProperty()->SetInterpolationTypeToLinear();
  objects.Renderer->AddVolume(objects.Volume);
  objects.Renderer->SetBackground(1.0, 1.0, 1.0);
  vtkTextActor* legend = objects.Legend;
  legend->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  legend->GetTextProperty()->SetFontSize(11);
  legend->SetDisplayPosition(8, 8);
  objects.Renderer->AddActor2D(legend);

  objects.Outline->SetNumberOfPoints(4);
  vtkNew<vtkCellArray> outlineLine;
  const vtkIdType corners[5] = { 0, 1, 2, 3, 0 };
  outlineLine->InsertNextCell(5, corners);
  vtkNew<vtkPolyData> outlinePlane;
  outlinePlane->SetPoints(objects.Outline);
  outlinePlane->SetLines(outlineLine);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputData(outlinePlane);
  vtkNew<vtkActor> outlineActor;
  outlineActor->SetMapper(outlineMapper);
  outlineActor->GetProperty()->SetColor(0.0, 0.6, 0.2);
  outlineActor->GetProperty()->SetLineWidth(2.0);
  outlineActor->GetProperty()->LightingOff();
  objects.Renderer->AddActor(outlineActor);
}

/// The slice: the knee's scalar and field as the volume has them, growth
/// over the scalar (scale h = 1: the slice's measures, not the volume's h),
/// with a readout of the values under the mouse.
void BuildSlice(Objects& objects)
{
  objects.Knee->Update();
  objects.Field->Update();
  vtkImageData* displacement = objects.Displacement;
  displacement->ShallowCopy(objects.Field->GetOutput());
  displacement->GetPointData()->SetVectors(
    displacement->GetPointData()->GetArray(vtkSyntheticDeformationSource::DisplacementArrayName()));
  vtkDeformationMeasures* measures = objects.Measures;
  measures->SetInputData(displacement);
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
  measures->ComputeDeterminantOn();
  measures->ComputeGrowthOn();
  measures->ComputeFoldMaskOn();
  measures->Update();
  objects.SliceView->SetFieldData(displacement);
  objects.SliceView->SetScalarData(objects.Knee->GetOutput());
  objects.SliceRenderer->SetBackground(0.0, 0.0, 0.0);
  // The interactor style's camera moves stay with the volume.
  objects.SliceRenderer->InteractiveOff();
  vtkTextActor* readout = objects.Readout;
  readout->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  readout->GetTextProperty()->SetFontSize(11);
  readout->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
  readout->GetTextProperty()->SetBackgroundOpacity(0.6);
  readout->SetPosition(6, 6);
}

/// The window, the volume on the left half and the slice on the right, and
/// the scene the keys change.
void BuildScene(Objects& objects, bool offscreen, Scene& scene)
{
  objects.Window->SetSize(offscreen ? 600 : 1200, offscreen ? 300 : 600);
  objects.Window->SetOffScreenRendering(offscreen ? 1 : 0);
  objects.Renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  objects.SliceRenderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  objects.Window->AddRenderer(objects.Renderer);
  objects.Window->AddRenderer(objects.SliceRenderer);
  scene.Mapper = objects.Mapper;
  scene.Property = objects.Mapper->GetDeformationProperty();
  scene.Legend = objects.Legend;
  scene.Window = objects.Window;
  scene.Plane.View = objects.SliceView;
  scene.Plane.Renderer = objects.SliceRenderer;
  scene.Plane.Outline = objects.Outline;
  scene.Plane.Readout = objects.Readout;
  scene.Plane.Field = objects.Displacement;
  scene.Plane.Measures = objects.Measures->GetOutput();
  scene.Plane.Initialize();
}

/// Presses --keys before the first frame; false, saying so, for a key of
/// --keys or --drag that the example does not have.
bool PressKeys(Scene& scene, const Options& options)
{
  for (const char key : options.Keys + options.Drag)
  {
    if (!Scene::IsKey(key))
    {
      std::cerr << "Explore: '" << key << "' is not a key of this example\n";
      return false;
    }
  }
  for (const char key : options.Keys)
  {
    if (Slice::IsKey(key))
    {
      scene.Plane.Press(key);
    }
    else
    {
      scene.State.Press(key);
    }
  }
  scene.Plane.Update(scene.State.DigitalFolds);
  scene.Update();
  return true;
}

/// From the side (-y), the leg upright, turned 30 degrees.
void PlaceCamera(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(76.8, 76.8, 80.0);
  camera->SetPosition(76.8, -400.0, 80.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(30.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);
}

/// The --drag keys, one frame each, then the settled frame: what each
/// frame computed on stdout, its time on stderr.
void Drag(Scene& scene, vtkRenderWindow* window, const std::string& keys)
{
  std::cout << "first frame: " << scene.DescribeFrame() << "\n";
  for (const char key : keys)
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

/// Renders to OUT.png after the drag and the hover; the scene's state on
/// stdout.
int RunOffscreen(
  Scene& scene, vtkRenderWindow* window, vtkTextActor* readout, const Options& options)
{
  window->Render();
  if (!options.Drag.empty())
  {
    Drag(scene, window, options.Drag);
  }
  std::string readoutText;
  if (options.Hovering)
  {
    // OUT.png's pixel, from its top; VTK's display from the bottom.
    const int* size = window->GetSize();
    scene.Plane.Hover(options.Hover[0], size[1] - 1 - options.Hover[1]);
    const char* shown = readout->GetInput();
    readoutText = shown && *shown ? shown : "not over the slice";
    window->Render();
  }
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(options.Output.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  std::cout << scene.Describe() << "\n";
  if (options.Hovering)
  {
    std::cout << "hover " << options.Hover[0] << "," << options.Hover[1] << ":\n"
              << readoutText << "\n";
  }
  return writer->GetErrorCode() == 0 ? 0 : 1;
}

/// The window with its keys, wheel, mouse and the drag's settling timer.
void RunInteractive(Scene& scene, vtkRenderWindow* window)
{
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
  // Before the interactor style (priority 0), which zooms on the wheel.
  vtkNew<vtkCallbackCommand> onWheel;
  onWheel->SetCallback(OnWheel);
  onWheel->SetClientData(&events);
  events.WheelCommand = onWheel;
  interactor->AddObserver(vtkCommand::MouseWheelForwardEvent, onWheel, 1.0f);
  interactor->AddObserver(vtkCommand::MouseWheelBackwardEvent, onWheel, 1.0f);
  vtkNew<vtkCallbackCommand> onMove;
  onMove->SetCallback(OnMove);
  onMove->SetClientData(&events);
  interactor->AddObserver(vtkCommand::MouseMoveEvent, onMove, 1.0f);
  window->Render();
  interactor->Start();
}
}

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    return 2;
  }
  Objects objects;
  BuildVolume(objects);
  BuildSlice(objects);
  Scene scene;
  BuildScene(objects, options.Offscreen, scene);
  if (!PressKeys(scene, options))
  {
    return 2;
  }
  PlaceCamera(objects.Renderer);
  if (options.Offscreen)
  {
    return RunOffscreen(scene, objects.Window, objects.Readout, options);
  }
  RunInteractive(scene, objects.Window);
  return 0;
}
