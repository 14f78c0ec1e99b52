#include "vtkDeformationSliceView.h"

#include "vtkDeformationMeasures.h"

#include "vtkAbstractTransform.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourFilter.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkImageHistogramStatistics.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkImageStack.h>
#include <vtkLookupTable.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProbeFilter.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWarpVector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkDeformationSliceView);

namespace
{
const char* const ValidMaskName = "vtkValidPointMask";
const char* const InPlaneName = "InPlaneDisplacement";

/// The field with its displacement as the active vectors, the array the
/// measures and the probes read.
vtkSmartPointer<vtkImageData> WithActiveVectors(vtkImageData* field)
{
  vtkDataArray* displacement = field->GetPointData()->GetVectors();
  if (!displacement)
  {
    for (int i = 0; i < field->GetPointData()->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* array = field->GetPointData()->GetArray(i);
      if (array && array->GetNumberOfComponents() == 3)
      {
        if (displacement)
        {
          return nullptr; // several, none active: ambiguous
        }
        displacement = array;
      }
    }
  }
  if (!displacement)
  {
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(field);
  copy->GetPointData()->SetVectors(displacement);
  return copy;
}

/// Probes @a source at the points of @a input (vtkProbeFilter honours the
/// source's direction matrix; VTK 9.1's vtkImageReslice does not).
template <typename Output>
vtkSmartPointer<Output> Probe(vtkDataObject* input, vtkImageData* source)
{
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(input);
  probe->SetSourceData(source);
  probe->Update();
  auto output = vtkSmartPointer<Output>::New();
  output->ShallowCopy(probe->GetOutput());
  return output;
}

/// Whether the physical point @a x lies on @a field's grid.
bool InsideField(vtkImageData* field, const double x[3])
{
  double index[3];
  field->TransformPhysicalPointToContinuousIndex(x, index);
  const int* extent = field->GetExtent();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(index[axis] >= extent[2 * axis] - 1e-6 && index[axis] <= extent[2 * axis + 1] + 1e-6))
    {
      return false;
    }
  }
  return true;
}

/// The lines of @a lines' polydata cut into the runs of their points inside
/// @a field: beyond it u is unknown, and a line there would be drawn as if
/// it were 0 (a grid line moved by nothing, an isoline along the field's
/// edge). The points stay as they are.
vtkSmartPointer<vtkCellArray> RunsInside(vtkPolyData* polyData, vtkImageData* field)
{
  auto runs = vtkSmartPointer<vtkCellArray>::New();
  vtkCellArray* lines = polyData->GetLines();
  std::vector<vtkIdType> run;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    run.clear();
    for (vtkIdType i = 0; i <= count; ++i)
    {
      if (i < count && InsideField(field, polyData->GetPoint(ids[i])))
      {
        run.push_back(ids[i]);
        continue;
      }
      if (run.size() >= 2)
      {
        runs->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
      }
      run.clear();
    }
  }
  return runs;
}

/// u with its component along the plane's normal removed.
void AddInPlaneDisplacement(vtkDataSet* data, int normalAxis)
{
  vtkDataArray* u = data->GetPointData()->GetVectors();
  vtkNew<vtkDoubleArray> inPlane;
  inPlane->SetName(InPlaneName);
  inPlane->SetNumberOfComponents(3);
  inPlane->SetNumberOfTuples(data->GetNumberOfPoints());
  for (vtkIdType id = 0; id < data->GetNumberOfPoints(); ++id)
  {
    double value[3] = { 0.0, 0.0, 0.0 };
    if (u)
    {
      u->GetTuple(id, value);
    }
    value[normalAxis] = 0.0;
    inPlane->SetTuple(id, value);
  }
  data->GetPointData()->AddArray(inPlane);
  data->GetPointData()->SetVectors(inPlane);
}

void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

int DominantAxis(const double v[3])
{
  int axis = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(v[i]) > std::abs(v[axis]))
    {
      axis = i;
    }
  }
  return axis;
}

/// The largest finite |value - centre| of @a array (at least a tiny range).
double LargestDeviation(vtkDataArray* array, double centre)
{
  double largest = 0.0;
  if (array)
  {
    double range[2];
    array->GetFiniteRange(range, 0);
    if (std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1])
    {
      largest = std::max(std::abs(range[0] - centre), std::abs(range[1] - centre));
    }
  }
  return std::max(largest, 1e-6);
}

vtkNew<vtkTextActor> MakeText(const std::string& text, int size, const double color[3])
{
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text.c_str());
  actor->GetTextProperty()->SetFontSize(size);
  actor->GetTextProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetTextProperty()->SetFontFamilyToArial();
  actor->GetTextProperty()->BoldOn();
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  return actor;
}
}

struct vtkDeformationSliceView::Internals
{
  vtkSmartPointer<vtkImageData> Field;
  vtkSmartPointer<vtkAbstractTransform> FieldTransform;
  vtkSmartPointer<vtkImageData> Scalar;
  vtkSmartPointer<vtkImageData> Slice;
  vtkSmartPointer<vtkPolyData> GridLines;
  vtkSmartPointer<vtkPolyData> WarpedGridLines;
  std::string Letters[4];
};

vtkDeformationSliceView::vtkDeformationSliceView()
  : Internal(new Internals)
{
  // The volume's colours, so that slice and volume agree.
  vtkNew<vtkDeformationVolumeProperty> property;
  property->GetShrinkageColor(this->ShrinkageColor);
  property->GetGrowthColor(this->GrowthColor);
  property->GetFoldColor(this->FoldColor);
}

vtkDeformationSliceView::~vtkDeformationSliceView()
{
  delete this->Internal;
}

void vtkDeformationSliceView::SetFieldData(vtkImageData* field)
{
  this->Internal->Field = field;
  this->Modified();
}

vtkImageData* vtkDeformationSliceView::GetFieldData()
{
  return this->Internal->Field;
}

void vtkDeformationSliceView::SetFieldTransform(vtkAbstractTransform* transform)
{
  this->Internal->FieldTransform = transform;
  this->Modified();
}

vtkAbstractTransform* vtkDeformationSliceView::GetFieldTransform()
{
  return this->Internal->FieldTransform;
}

void vtkDeformationSliceView::SetScalarData(vtkImageData* scalar)
{
  this->Internal->Scalar = scalar;
  this->Modified();
}

vtkImageData* vtkDeformationSliceView::GetScalarData()
{
  return this->Internal->Scalar;
}

const char* vtkDeformationSliceView::GetPlaneName(int plane)
{
  switch (plane)
  {
    case AXIAL:
      return "axial";
    case CORONAL:
      return "coronal";
    case SAGITTAL:
      return "sagittal";
    default:
      return "unknown";
  }
}

int vtkDeformationSliceView::GetNormalAxis(int plane)
{
  return plane == AXIAL ? 2 : (plane == CORONAL ? 1 : 0);
}

const char* vtkDeformationSliceView::GetOverlayName(int overlay)
{
  switch (overlay)
  {
    case OVERLAY_NONE:
      return "none";
    case OVERLAY_GROWTH:
      return "growth";
    case OVERLAY_LOG_DETERMINANT:
      return "logdet";
    case OVERLAY_DETERMINANT:
      return "det";
    case OVERLAY_MAGNITUDE:
      return "magnitude";
    case OVERLAY_FOLDS:
      return "folds";
    default:
      return "unknown";
  }
}

const char* vtkDeformationSliceView::GetDirectionLetter(const double direction[3])
{
  // LPS: +x left, +y posterior, +z superior.
  static const char* const positive[3] = { "L", "P", "S" };
  static const char* const negative[3] = { "R", "A", "I" };
  const int axis = DominantAxis(direction);
  return direction[axis] >= 0.0 ? positive[axis] : negative[axis];
}

void vtkDeformationSliceView::AddIsolineLevel(double level)
{
  this->IsolineLevels.push_back(level);
  this->Modified();
}

void vtkDeformationSliceView::RemoveAllIsolineLevels()
{
  this->IsolineLevels.clear();
  this->Modified();
}

bool vtkDeformationSliceView::GetPositionRange(double range[2])
{
  if (!this->Internal->Field)
  {
    return false;
  }
  double bounds[6];
  this->Internal->Field->GetBounds(bounds);
  const int axis = GetNormalAxis(this->Plane);
  range[0] = bounds[2 * axis];
  range[1] = bounds[2 * axis + 1];
  return true;
}

double vtkDeformationSliceView::GetCentre()
{
  double range[2] = { 0.0, 0.0 };
  this->GetPositionRange(range);
  return 0.5 * (range[0] + range[1]);
}

bool vtkDeformationSliceView::GetIndexPosition(int index, double* position)
{
  vtkImageData* field = this->Internal->Field;
  if (!field)
  {
    return false;
  }
  const int normal = GetNormalAxis(this->Plane);
  const double* direction = field->GetDirectionMatrix()->GetData();
  int gridAxis = 0;
  for (int column = 1; column < 3; ++column)
  {
    if (std::abs(direction[3 * normal + column]) > std::abs(direction[3 * normal + gridAxis]))
    {
      gridAxis = column;
    }
  }
  const int* extent = field->GetExtent();
  if (index < extent[2 * gridAxis] || index > extent[2 * gridAxis + 1])
  {
    return false;
  }
  double continuous[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    continuous[axis] = 0.5 * (extent[2 * axis] + extent[2 * axis + 1]);
  }
  continuous[gridAxis] = index;
  double point[3];
  field->TransformContinuousIndexToPhysicalPoint(continuous, point);
  *position = point[normal];
  return true;
}

vtkImageData* vtkDeformationSliceView::GetSlice()
{
  return this->Internal->Slice;
}

vtkPolyData* vtkDeformationSliceView::GetGridLines()
{
  return this->Internal->GridLines;
}

vtkPolyData* vtkDeformationSliceView::GetWarpedGridLines()
{
  return this->Internal->WarpedGridLines;
}

const char* vtkDeformationSliceView::GetEdgeLetter(int edge) const
{
  return edge >= 0 && edge < 4 ? this->Internal->Letters[edge].c_str() : "";
}

/// What one Populate works on, step by step: the inputs, the screen's
/// frame, the resampled plane, the image layers and the notes of the legend.
struct vtkDeformationSliceView::Frame
{
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkImageData> Field;
  vtkImageData* Scalar = nullptr;
  int Normal = 2;
  /// Right and up on the screen, and the direction of projection, in LPS.
  double Up[3] = { 0.0, 0.0, 1.0 };
  double Right[3] = { 0.0, 0.0, 0.0 };
  double Towards[3] = { 0.0, 0.0, 0.0 };
  int RightAxis = 0;
  int UpAxis = 1;
  vtkNew<vtkDeformationMeasures> Measures;
  vtkImageData* Measured = nullptr;
  /// The union of the field's and the scalar's boxes, and the plane's step.
  double Bounds[6];
  double Spacing = 1.0;
  vtkNew<vtkImageData> Plane;
  vtkSmartPointer<vtkImageData> Slice;
  vtkDataArray* Valid = nullptr;
  vtkIdType Count = 0;
  vtkNew<vtkImageStack> Stack;
  int Layer = 0;
  double LayerOpacity = 1.0;
  vtkSmartPointer<vtkLookupTable> OverlayTable;
  std::string OverlayTitle;
  bool DrawFolds = false;
  /// Lines are drawn moved towards the camera, over the images.
  double Lift[3];
  double FieldBounds[6];
  double FieldSpacing = 1.0;
  std::ostringstream Notes;
  double Aspect = 1.0;
  double ViewportHeight = 300.0;
  int LetterSize = 10;
  int NoteSize = 8;
  double ImageFraction = 1.0;
};

bool vtkDeformationSliceView::Populate(vtkRenderer* renderer)
{
  Frame frame;
  frame.Renderer = renderer;
  if (!this->CheckInputs(frame))
  {
    return false;
  }
  this->SetScreenFrame(frame);
  if (!this->ComputeMeasures(frame))
  {
    return false;
  }
  this->ResamplePlane(frame);
  this->AddScalarLayer(frame);
  this->AddOverlayLayer(frame);
  this->AddFoldLayer(frame);
  if (frame.Layer > 0)
  {
    renderer->AddViewProp(frame.Stack);
  }
  this->AddDeformedGrid(frame);
  this->AddGlyphs(frame);
  this->AddIsolines(frame);
  if (frame.DrawFolds)
  {
    frame.Notes << "magenta: folds\n("
                << vtkDeformationMeasures::GetFoldCriterionName(this->FoldCriterion) << ")\n";
  }
  this->MeasureViewport(frame);
  this->AddLegend(frame);
  this->AddEdgeLetters(frame);
  this->PlaceCamera(frame);
  return true;
}

bool vtkDeformationSliceView::CheckInputs(Frame& frame)
{
  Internals& internal = *this->Internal;
  if (!frame.Renderer)
  {
    vtkErrorMacro("no renderer");
    return false;
  }
  if (!internal.Field)
  {
    vtkErrorMacro("no field: SetFieldData first");
    return false;
  }
  frame.Field = WithActiveVectors(internal.Field);
  if (!frame.Field)
  {
    vtkErrorMacro("the field has no 3-component point array (or several and none active)");
    return false;
  }
  vtkImageData* scalar = internal.Scalar;
  if (scalar &&
    (!scalar->GetPointData()->GetScalars() ||
      scalar->GetPointData()->GetScalars()->GetNumberOfComponents() != 1))
  {
    vtkErrorMacro("the scalar has no 1-component point scalars");
    return false;
  }
  frame.Scalar = scalar;
  frame.Normal = GetNormalAxis(this->Plane);
  double positionRange[2];
  this->GetPositionRange(positionRange);
  const double tolerance = 1e-9 * std::max(1.0, positionRange[1] - positionRange[0]);
  if (!(this->Position >= positionRange[0] - tolerance &&
        this->Position <= positionRange[1] + tolerance))
  {
    vtkErrorMacro("the " << GetPlaneName(this->Plane) << " plane at " << this->Position
                         << " mm lies outside the field, which spans " << positionRange[0] << " to "
                         << positionRange[1] << " mm along "
                         << "xyz"[frame.Normal]);
    return false;
  }
  return true;
}

void vtkDeformationSliceView::SetScreenFrame(Frame& frame)
{
  double* up = frame.Up;
  double* right = frame.Right;
  if (this->Plane == AXIAL)
  {
    up[1] = -1.0; // anterior up
    up[2] = 0.0;
  }
  if (this->Plane == SAGITTAL)
  {
    right[1] = 1.0; // seen from the left: posterior on the right
  }
  else
  {
    right[0] = this->Convention == RADIOLOGICAL ? 1.0 : -1.0;
  }
  Cross(up, right, frame.Towards); // the direction of projection
  const double left[3] = { -right[0], -right[1], -right[2] };
  const double down[3] = { -up[0], -up[1], -up[2] };
  this->Internal->Letters[0] = GetDirectionLetter(left);
  this->Internal->Letters[1] = GetDirectionLetter(right);
  this->Internal->Letters[2] = GetDirectionLetter(up);
  this->Internal->Letters[3] = GetDirectionLetter(down);
  frame.RightAxis = DominantAxis(right);
  frame.UpAxis = DominantAxis(up);
}

bool vtkDeformationSliceView::ComputeMeasures(Frame& frame)
{
  vtkDeformationMeasures* measures = frame.Measures;
  measures->SetInputData(frame.Field);
  measures->SetTransform(this->Internal->FieldTransform);
  measures->SetFoldCriterion(this->FoldCriterion);
  measures->SetComputeGrowth(this->Overlay == OVERLAY_GROWTH);
  measures->SetComputeDeterminant(this->Overlay == OVERLAY_DETERMINANT);
  measures->SetComputeLogDeterminant(this->Overlay == OVERLAY_LOG_DETERMINANT);
  measures->SetComputeMagnitude(this->Overlay == OVERLAY_MAGNITUDE || !this->IsolineLevels.empty());
  measures->SetComputeFoldMask(this->Overlay != OVERLAY_NONE && this->Overlay != OVERLAY_MAGNITUDE);
  frame.Measured = frame.Field;
  if (measures->GetComputeGrowth() || measures->GetComputeDeterminant() ||
    measures->GetComputeLogDeterminant() || measures->GetComputeMagnitude() ||
    measures->GetComputeFoldMask())
  {
    measures->Update();
    frame.Measured = measures->GetOutput();
  }
  if (!frame.Measured || frame.Measured->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("the field's measures could not be computed");
    return false;
  }
  return true;
}

void vtkDeformationSliceView::ResamplePlane(Frame& frame)
{
  vtkImageData* field = frame.Field;
  double* bounds = frame.Bounds;
  field->GetBounds(bounds);
  double spacing =
    std::min({ field->GetSpacing()[0], field->GetSpacing()[1], field->GetSpacing()[2] });
  if (vtkImageData* scalar = frame.Scalar)
  {
    double scalarBounds[6];
    scalar->GetBounds(scalarBounds);
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], scalarBounds[2 * axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], scalarBounds[2 * axis + 1]);
    }
    spacing = std::min(
      { spacing, scalar->GetSpacing()[0], scalar->GetSpacing()[1], scalar->GetSpacing()[2] });
  }
  int dimensions[3] = { 1, 1, 1 };
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis != frame.Normal)
    {
      spacing =
        std::max(spacing, (bounds[2 * axis + 1] - bounds[2 * axis]) / (this->MaximumSamples - 1));
    }
  }
  double origin[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    origin[axis] = axis == frame.Normal ? this->Position : bounds[2 * axis];
    if (axis != frame.Normal)
    {
      dimensions[axis] = 1 +
        static_cast<int>(std::floor((bounds[2 * axis + 1] - bounds[2 * axis]) / spacing + 1e-6));
    }
  }
  frame.Spacing = spacing;
  frame.Plane->SetDimensions(dimensions);
  frame.Plane->SetOrigin(origin);
  frame.Plane->SetSpacing(spacing, spacing, spacing);
  frame.Slice = Probe<vtkImageData>(frame.Plane, frame.Measured);
  this->Internal->Slice = frame.Slice;
  frame.Valid = frame.Slice->GetPointData()->GetArray(ValidMaskName);
  frame.Count = frame.Slice->GetNumberOfPoints();
  frame.LayerOpacity = frame.Scalar ? this->OverlayOpacity : 1.0;
  // Lines drawn over the images: moved towards the camera, which a parallel
  // projection does not show.
  for (int axis = 0; axis < 3; ++axis)
  {
    frame.Lift[axis] = -frame.Towards[axis] * spacing;
  }
  field->GetBounds(frame.FieldBounds);
  frame.FieldSpacing =
    std::min({ field->GetSpacing()[0], field->GetSpacing()[1], field->GetSpacing()[2] });
}

vtkImageProperty* vtkDeformationSliceView::AddImageLayer(Frame& frame, vtkDataArray* values)
{
  frame.Slice->GetPointData()->AddArray(values);
  vtkNew<vtkImageData> image;
  image->ShallowCopy(frame.Plane);
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkImageSliceMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetOrientation(frame.Normal);
  vtkNew<vtkImageSlice> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLayerNumber(frame.Layer++);
  frame.Stack->AddImage(actor);
  return actor->GetProperty();
}

void vtkDeformationSliceView::AddScalarLayer(Frame& frame)
{
  vtkImageData* scalar = frame.Scalar;
  if (!scalar)
  {
    return;
  }
  vtkSmartPointer<vtkImageData> scalarSlice = Probe<vtkImageData>(frame.Plane, scalar);
  vtkDataArray* values = scalarSlice->GetPointData()->GetScalars();
  vtkDataArray* inside = scalarSlice->GetPointData()->GetArray(ValidMaskName);
  double window = this->Window;
  double level = this->Level;
  if (this->AutomaticWindowLevel)
  {
    vtkNew<vtkImageHistogramStatistics> statistics;
    statistics->SetInputData(scalar);
    statistics->SetAutoRangePercentiles(1.0, 99.0);
    statistics->SetAutoRangeExpansionFactors(0.0, 0.0);
    statistics->Update();
    const double* range = statistics->GetAutoRange();
    window = std::max(range[1] - range[0], 1e-12);
    level = 0.5 * (range[0] + range[1]);
  }
  vtkNew<vtkDoubleArray> grey;
  grey->SetName("Scalar");
  grey->SetNumberOfTuples(frame.Count);
  for (vtkIdType id = 0; id < frame.Count; ++id)
  {
    // Outside the scalar: black.
    grey->SetValue(id, inside->GetTuple1(id) != 0.0 ? values->GetTuple1(id) : level - window);
  }
  vtkImageProperty* property = this->AddImageLayer(frame, grey);
  property->SetColorWindow(window);
  property->SetColorLevel(level);
  property->SetInterpolationTypeToLinear();
}

void vtkDeformationSliceView::OverlayScale(vtkImageData* measured, const char*& arrayName,
  std::string& title, double& neutral, double& low, double& high) const
{
  neutral = 0.0;
  low = -1.0;
  high = 1.0;
  switch (this->Overlay)
  {
    case OVERLAY_GROWTH:
      arrayName = vtkDeformationMeasures::GrowthArrayName();
      title = "growth g";
      break;
    case OVERLAY_LOG_DETERMINANT:
    {
      arrayName = vtkDeformationMeasures::LogDeterminantArrayName();
      title = "ln det J";
      const double largest = LargestDeviation(measured->GetPointData()->GetArray(arrayName), 0.0);
      low = -largest;
      high = largest;
      break;
    }
    case OVERLAY_DETERMINANT:
    {
      arrayName = vtkDeformationMeasures::DeterminantArrayName();
      title = "det J";
      neutral = 1.0;
      const double largest = LargestDeviation(measured->GetPointData()->GetArray(arrayName), 1.0);
      low = 1.0 - largest;
      high = 1.0 + largest;
      break;
    }
    default:
      arrayName = vtkDeformationMeasures::MagnitudeArrayName();
      title = "|u| (mm)";
      low = 0.0;
      high = LargestDeviation(measured->GetPointData()->GetArray(arrayName), 0.0);
      break;
  }
}

vtkSmartPointer<vtkLookupTable> vtkDeformationSliceView::OverlayTable(
  double neutral, double low, double high) const
{
  vtkNew<vtkColorTransferFunction> colours;
  if (this->Overlay == OVERLAY_MAGNITUDE)
  {
    // ColorBrewer's sequential map, evenly spread and interpolated in
    // CIELAB: lightness falls steadily from yellow to brown.
    vtkNew<vtkColorSeries> series;
    series->SetColorScheme(vtkColorSeries::BREWER_SEQUENTIAL_YELLOW_ORANGE_BROWN_9);
    const int steps = series->GetNumberOfColors();
    colours->SetColorSpaceToLab();
    for (int i = 0; i < steps; ++i)
    {
      const vtkColor3ub colour = series->GetColor(i);
      colours->AddRGBPoint(low + (high - low) * i / (steps - 1), colour.GetRed() / 255.0,
        colour.GetGreen() / 255.0, colour.GetBlue() / 255.0);
    }
  }
  else
  {
    // Moreland's diverging colour space: a neutral middle, equal
    // perceptual steps to either colour.
    colours->SetColorSpaceToDiverging();
    colours->AddRGBPoint(
      low, this->ShrinkageColor[0], this->ShrinkageColor[1], this->ShrinkageColor[2]);
    colours->AddRGBPoint(high, this->GrowthColor[0], this->GrowthColor[1], this->GrowthColor[2]);
  }
  // The table samples the transfer function. Entries nearer neutral than
  // the threshold are transparent; beyond it the opacity rises over a
  // quarter of the map's reach, so that values just past the threshold,
  // nearly neutral in colour, do not wash the anatomy out.
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  const int entries = 256;
  table->SetNumberOfTableValues(entries);
  table->SetTableRange(low, high);
  const double reach = std::max(high - neutral, neutral - low);
  const double rise = std::max(0.25 * (reach - this->Threshold), 1e-12);
  for (int i = 0; i < entries; ++i)
  {
    const double value = low + (high - low) * (i + 0.5) / entries;
    double rgb[3];
    colours->GetColor(value, rgb);
    const double beyond = std::abs(value - neutral) - this->Threshold;
    table->SetTableValue(
      i, rgb[0], rgb[1], rgb[2], beyond < 0.0 ? 0.0 : std::min(1.0, beyond / rise));
  }
  table->SetNanColor(0.0, 0.0, 0.0, 0.0);
  return table;
}

void vtkDeformationSliceView::AddOverlayLayer(Frame& frame)
{
  if (this->Overlay == OVERLAY_NONE || this->Overlay == OVERLAY_FOLDS)
  {
    return;
  }
  const char* arrayName = nullptr;
  double neutral, low, high;
  this->OverlayScale(frame.Measured, arrayName, frame.OverlayTitle, neutral, low, high);
  frame.OverlayTable = this->OverlayTable(neutral, low, high);
  vtkDataArray* measure = frame.Slice->GetPointData()->GetArray(arrayName);
  vtkNew<vtkDoubleArray> shown;
  shown->SetName("Overlay");
  shown->SetNumberOfTuples(frame.Count);
  for (vtkIdType id = 0; id < frame.Count; ++id)
  {
    shown->SetValue(id,
      frame.Valid->GetTuple1(id) != 0.0 && measure ? measure->GetTuple1(id)
                                                   : std::numeric_limits<double>::quiet_NaN());
  }
  vtkImageProperty* property = this->AddImageLayer(frame, shown);
  property->SetLookupTable(frame.OverlayTable);
  property->UseLookupTableScalarRangeOn();
  property->SetOpacity(frame.LayerOpacity);
  property->SetInterpolationTypeToLinear();
}

void vtkDeformationSliceView::AddFoldLayer(Frame& frame)
{
  // Folds, in the fold colour, over every overlay of det J.
  frame.DrawFolds = this->Overlay != OVERLAY_NONE && this->Overlay != OVERLAY_MAGNITUDE;
  if (!frame.DrawFolds)
  {
    return;
  }
  vtkDataArray* mask =
    frame.Slice->GetPointData()->GetArray(vtkDeformationMeasures::FoldMaskArrayName());
  vtkNew<vtkDoubleArray> folds;
  folds->SetName("Folds");
  folds->SetNumberOfTuples(frame.Count);
  for (vtkIdType id = 0; id < frame.Count; ++id)
  {
    // The interpolated mask is at least 1/2 nearer a folded voxel than any
    // other: nearest-neighbour, ties to the fold.
    folds->SetValue(
      id, frame.Valid->GetTuple1(id) != 0.0 && mask && mask->GetTuple1(id) >= 0.5 ? 1.0 : 0.0);
  }
  vtkNew<vtkLookupTable> foldTable;
  foldTable->SetNumberOfTableValues(2);
  foldTable->SetTableRange(0.0, 1.0);
  foldTable->SetTableValue(0, 0.0, 0.0, 0.0, 0.0);
  foldTable->SetTableValue(1, this->FoldColor[0], this->FoldColor[1], this->FoldColor[2], 1.0);
  vtkImageProperty* property = this->AddImageLayer(frame, folds);
  property->SetLookupTable(foldTable);
  property->UseLookupTableScalarRangeOn();
  property->SetOpacity(std::max(frame.LayerOpacity, 0.9));
  property->SetInterpolationTypeToNearest();
}

/// The grid's lines every @a step mm over the field's box in the plane:
/// vertices at most half a voxel apart (@a perCell per grid cell), the
/// nodes among them.
vtkSmartPointer<vtkPolyData> vtkDeformationSliceView::GridLinesInPlane(
  const Frame& frame, double step, int perCell) const
{
  const double* fieldBounds = frame.FieldBounds;
  int nodes[3] = { 1, 1, 1 };
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis != frame.Normal)
    {
      nodes[axis] = 1 +
        static_cast<int>(
          std::floor((fieldBounds[2 * axis + 1] - fieldBounds[2 * axis]) / step + 1e-9));
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const int inPlane[2] = { frame.RightAxis, frame.UpAxis };
  for (int along = 0; along < 2; ++along)
  {
    const int lineAxis = inPlane[along];
    const int acrossAxis = inPlane[1 - along];
    const int vertices = (nodes[lineAxis] - 1) * perCell + 1;
    if (nodes[lineAxis] < 2)
    {
      continue;
    }
    for (int line = 0; line < nodes[acrossAxis]; ++line)
    {
      lines->InsertNextCell(vertices);
      for (int v = 0; v < vertices; ++v)
      {
        double point[3];
        point[frame.Normal] = this->Position;
        point[acrossAxis] = fieldBounds[2 * acrossAxis] + line * step;
        point[lineAxis] = fieldBounds[2 * lineAxis] + v * step / perCell;
        lines->InsertCellPoint(points->InsertNextPoint(point));
      }
    }
  }
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->SetPoints(points);
  grid->SetLines(lines);
  return grid;
}

void vtkDeformationSliceView::AddDeformedGrid(Frame& frame)
{
  Internals& internal = *this->Internal;
  internal.GridLines = nullptr;
  internal.WarpedGridLines = nullptr;
  if (!(this->GridSpacing > 0.0))
  {
    return;
  }
  const double step = this->GridSpacing;
  const int perCell = std::max(2, static_cast<int>(std::ceil(step / (0.5 * frame.FieldSpacing))));
  vtkImageData* field = frame.Field;
  vtkSmartPointer<vtkPolyData> probed =
    Probe<vtkPolyData>(this->GridLinesInPlane(frame, step, perCell), field);
  probed->GetPointData()->SetVectors(
    probed->GetPointData()->GetArray(field->GetPointData()->GetVectors()->GetName()));
  AddInPlaneDisplacement(probed, frame.Normal);
  probed->SetLines(RunsInside(probed, field));
  vtkNew<vtkWarpVector> warp;
  warp->SetInputData(probed);
  warp->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, InPlaneName);
  warp->SetScaleFactor(1.0);
  warp->Update();
  internal.GridLines = probed;
  internal.WarpedGridLines = vtkSmartPointer<vtkPolyData>::New();
  internal.WarpedGridLines->ShallowCopy(warp->GetOutput());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(internal.WarpedGridLines);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.3, 0.95, 0.95);
  actor->GetProperty()->SetLineWidth(1.5);
  actor->SetPosition(frame.Lift);
  frame.Renderer->AddActor(actor);
  frame.Notes << "grid " << step << " mm\nmoved by u\n";
}

vtkSmartPointer<vtkImageData> vtkDeformationSliceView::GlyphSeeds(
  const Frame& frame, double step, double& largest) const
{
  int seedDimensions[3] = { 1, 1, 1 };
  double seedOrigin[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    seedOrigin[axis] = this->Position;
    if (axis != frame.Normal)
    {
      const double length = frame.FieldBounds[2 * axis + 1] - frame.FieldBounds[2 * axis];
      seedDimensions[axis] = std::max(1, static_cast<int>(std::floor(length / step + 1e-9)));
      // Centred: the same margin on both sides.
      seedOrigin[axis] =
        frame.FieldBounds[2 * axis] + 0.5 * (length - (seedDimensions[axis] - 1) * step);
    }
  }
  vtkNew<vtkImageData> seedGrid;
  seedGrid->SetDimensions(seedDimensions);
  seedGrid->SetOrigin(seedOrigin);
  seedGrid->SetSpacing(step, step, step);
  vtkImageData* field = frame.Field;
  vtkSmartPointer<vtkImageData> seeds = Probe<vtkImageData>(seedGrid, field);
  seeds->GetPointData()->SetVectors(
    seeds->GetPointData()->GetArray(field->GetPointData()->GetVectors()->GetName()));
  AddInPlaneDisplacement(seeds, frame.Normal);
  largest = 0.0;
  vtkDataArray* inPlaneU = seeds->GetPointData()->GetArray(InPlaneName);
  vtkDataArray* seedValid = seeds->GetPointData()->GetArray(ValidMaskName);
  for (vtkIdType id = 0; id < seeds->GetNumberOfPoints(); ++id)
  {
    double u[3];
    inPlaneU->GetTuple(id, u);
    if (seedValid->GetTuple1(id) == 0.0)
    {
      const double zero[3] = { 0.0, 0.0, 0.0 };
      inPlaneU->SetTuple(id, zero);
      continue;
    }
    largest = std::max(largest, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
  }
  return seeds;
}

void vtkDeformationSliceView::AddGlyphs(Frame& frame)
{
  this->GlyphScaleUsed = 0.0;
  if (!(this->GlyphSpacing > 0.0))
  {
    return;
  }
  const double step = this->GlyphSpacing;
  double largest = 0.0;
  vtkSmartPointer<vtkImageData> seeds = this->GlyphSeeds(frame, step, largest);
  this->GlyphScaleUsed =
    this->GlyphScale > 0.0 ? this->GlyphScale : (largest > 0.0 ? step / largest : 1.0);
  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipResolution(12);
  arrow->SetShaftResolution(12);
  // Thicker than VTK's default, to read at a few pixels per mm.
  arrow->SetShaftRadius(0.06);
  arrow->SetTipRadius(0.18);
  arrow->SetTipLength(0.4);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(seeds);
  glyphs->SetSourceConnection(arrow->GetOutputPort());
  glyphs->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, InPlaneName);
  glyphs->SetVectorModeToUseVector();
  glyphs->SetScaleModeToScaleByVector();
  glyphs->SetScaleFactor(this->GlyphScaleUsed);
  glyphs->OrientOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.2, 1.0, 0.3);
  actor->GetProperty()->LightingOff();
  double arrowLift[3] = { 2.0 * frame.Lift[0], 2.0 * frame.Lift[1], 2.0 * frame.Lift[2] };
  actor->SetPosition(arrowLift);
  frame.Renderer->AddActor(actor);
  std::ostringstream scale;
  scale.precision(3);
  scale << this->GlyphScaleUsed;
  frame.Notes << "arrows " << step << " mm\nlength " << scale.str() << " u\n";
}

void vtkDeformationSliceView::AddIsolines(Frame& frame)
{
  if (this->IsolineLevels.empty())
  {
    return;
  }
  vtkDataArray* magnitude =
    frame.Slice->GetPointData()->GetArray(vtkDeformationMeasures::MagnitudeArrayName());
  vtkNew<vtkDoubleArray> values;
  values->SetName("IsolineMagnitude");
  values->SetNumberOfTuples(frame.Count);
  for (vtkIdType id = 0; id < frame.Count; ++id)
  {
    values->SetValue(
      id, frame.Valid->GetTuple1(id) != 0.0 && magnitude ? magnitude->GetTuple1(id) : 0.0);
  }
  vtkNew<vtkImageData> image;
  image->ShallowCopy(frame.Plane);
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkContourFilter> contours;
  contours->SetInputData(image);
  contours->SetNumberOfContours(static_cast<int>(this->IsolineLevels.size()));
  std::ostringstream levels;
  for (size_t i = 0; i < this->IsolineLevels.size(); ++i)
  {
    contours->SetValue(static_cast<int>(i), this->IsolineLevels[i]);
    levels << (i ? ", " : "") << this->IsolineLevels[i];
  }
  contours->Update();
  vtkNew<vtkPolyData> isolines;
  isolines->ShallowCopy(contours->GetOutput());
  isolines->SetLines(RunsInside(isolines, frame.Field));
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(isolines);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.55, 0.1);
  actor->GetProperty()->SetLineWidth(2.0);
  actor->GetProperty()->LightingOff();
  actor->SetPosition(frame.Lift);
  frame.Renderer->AddActor(actor);
  frame.Notes << "|u| lines\n" << levels.str() << " mm\n";
}

void vtkDeformationSliceView::MeasureViewport(Frame& frame)
{
  if (vtkRenderWindow* window = frame.Renderer->GetRenderWindow())
  {
    const int* size = window->GetSize();
    const double* viewport = frame.Renderer->GetViewport();
    const double width = size[0] * (viewport[2] - viewport[0]);
    frame.ViewportHeight = size[1] * (viewport[3] - viewport[1]);
    if (width > 0.0 && frame.ViewportHeight > 0.0)
    {
      frame.Aspect = width / frame.ViewportHeight;
    }
  }
  frame.LetterSize = std::max(10, static_cast<int>(0.06 * frame.ViewportHeight));
  frame.NoteSize = std::max(8, static_cast<int>(0.035 * frame.ViewportHeight));
  // The legend takes a strip at the right.
  frame.ImageFraction = this->Legend ? 0.72 : 1.0;
}

void vtkDeformationSliceView::AddLegend(Frame& frame)
{
  if (!this->Legend)
  {
    return;
  }
  const double white[3] = { 1.0, 1.0, 1.0 };
  if (frame.OverlayTable)
  {
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(frame.OverlayTable);
    bar->SetTitle(frame.OverlayTitle.c_str());
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%.3g");
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->GetPositionCoordinate()->SetValue(frame.ImageFraction + 0.02, 0.38);
    bar->SetWidth(0.24);
    bar->SetHeight(0.58);
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetFontSize(frame.NoteSize + 2);
    bar->GetLabelTextProperty()->SetFontSize(frame.NoteSize);
    bar->GetTitleTextProperty()->SetColor(white);
    bar->GetLabelTextProperty()->SetColor(white);
    bar->SetDrawBelowRangeSwatch(false);
    bar->SetDrawAboveRangeSwatch(false);
    frame.Renderer->AddViewProp(bar);
  }
  std::string text = frame.Notes.str();
  if (!text.empty())
  {
    text.pop_back();
    vtkNew<vtkTextActor> actor = MakeText(text, frame.NoteSize, white);
    actor->GetTextProperty()->BoldOff();
    actor->GetTextProperty()->SetVerticalJustificationToTop();
    actor->GetPositionCoordinate()->SetValue(
      frame.ImageFraction + 0.02, frame.OverlayTable ? 0.34 : 0.96);
    frame.Renderer->AddViewProp(actor);
  }
}

void vtkDeformationSliceView::AddEdgeLetters(Frame& frame)
{
  const double white[3] = { 1.0, 1.0, 1.0 };
  const double fraction = frame.ImageFraction;
  const double middle = 0.5 * fraction;
  const double places[4][2] = { { 0.015, 0.5 }, { fraction - 0.015, 0.5 }, { middle, 0.985 },
    { middle, 0.015 } };
  for (int edge = 0; edge < 4; ++edge)
  {
    vtkNew<vtkTextActor> actor = MakeText(this->Internal->Letters[edge], frame.LetterSize, white);
    vtkTextProperty* text = actor->GetTextProperty();
    text->SetJustification(
      edge == 0 ? VTK_TEXT_LEFT : (edge == 1 ? VTK_TEXT_RIGHT : VTK_TEXT_CENTERED));
    text->SetVerticalJustification(
      edge == 2 ? VTK_TEXT_TOP : (edge == 3 ? VTK_TEXT_BOTTOM : VTK_TEXT_CENTERED));
    text->ShadowOn();
    actor->GetPositionCoordinate()->SetValue(places[edge][0], places[edge][1]);
    frame.Renderer->AddViewProp(actor);
  }
}

void vtkDeformationSliceView::PlaceCamera(Frame& frame)
{
  // Along the normal, the image in its region with room for the letters.
  const double* bounds = frame.Bounds;
  double centre[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    centre[axis] =
      axis == frame.Normal ? this->Position : 0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]);
  }
  const double imageWidth = bounds[2 * frame.RightAxis + 1] - bounds[2 * frame.RightAxis];
  const double imageHeight = bounds[2 * frame.UpAxis + 1] - bounds[2 * frame.UpAxis];
  const double margin = 1.0 + 2.6 * frame.LetterSize / frame.ViewportHeight;
  const double halfHeight = 0.5 * margin *
    std::max(imageHeight, imageWidth / std::max(1e-6, frame.Aspect * frame.ImageFraction));
  const double halfWidth = halfHeight * frame.Aspect;
  // The image to the left of the legend.
  const double shift = (1.0 - frame.ImageFraction) * halfWidth;
  vtkCamera* camera = frame.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  double focal[3], eye[3];
  const double distance = 10.0 * std::max({ imageWidth, imageHeight, 1.0 });
  for (int axis = 0; axis < 3; ++axis)
  {
    focal[axis] = centre[axis] + shift * frame.Right[axis];
    eye[axis] = focal[axis] - distance * frame.Towards[axis];
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(eye);
  camera->SetViewUp(frame.Up);
  camera->SetParallelScale(halfHeight);
  frame.Renderer->ResetCameraClippingRange();
}

void vtkDeformationSliceView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Plane: " << GetPlaneName(this->Plane) << "\n";
  os << indent << "Position: " << this->Position << "\n";
  os << indent << "Overlay: " << GetOverlayName(this->Overlay) << "\n";
  os << indent << "OverlayOpacity: " << this->OverlayOpacity << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent
     << "FoldCriterion: " << vtkDeformationMeasures::GetFoldCriterionName(this->FoldCriterion)
     << "\n";
  os << indent << "GridSpacing: " << this->GridSpacing << "\n";
  os << indent << "GlyphSpacing: " << this->GlyphSpacing << "\n";
  os << indent << "GlyphScale: " << this->GlyphScale << "\n";
  os << indent << "IsolineLevels:";
  for (double level : this->IsolineLevels)
  {
    os << " " << level;
  }
  os << "\n";
  os << indent << "Legend: " << (this->Legend ? "On" : "Off") << "\n";
  os << indent
     << "Convention: " << (this->Convention == RADIOLOGICAL ? "radiological" : "neurological")
     << "\n";
  os << indent << "AutomaticWindowLevel: " << (this->AutomaticWindowLevel ? "On" : "Off") << "\n";
  os << indent << "Window: " << this->Window << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "MaximumSamples: " << this->MaximumSamples << "\n";
}
