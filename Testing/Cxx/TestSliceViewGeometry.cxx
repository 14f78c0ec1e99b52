// vtkDeformationSliceView's geometry:
// - the warped grid: at every vertex (the grid's nodes among them) the
//   warped point is x + u(x) projected into the plane, within 1e-4 mm, for an
//   affine field on a rotated, anisotropic grid (trilinear interpolation is
//   exact for it, so the error is the pipeline's alone), in all three planes;
// - a field on a flipped or rotated direction matrix gives the same picture
//   and letters as the same field on the identity grid;
// - a plane outside the field is refused;
// - given the deformcast tool and a folder (argv[1], argv[2]), a few nodes of
//   fig. 2's warped grid against `deformcast probe`'s u_at_point there.
#include "DeformCastSliceScene.h"
#include "DeformCastTesting.h"

#include "vtkDeformationMessageCapture.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>

namespace
{
using namespace deformcast_slice_testing;

const double Affine[9] = { 0.02, 0.01, 0.005, -0.01, 0.03, 0.0, 0.004, -0.02, 0.01 };
const double Offset[3] = { 0.3, -0.2, 0.5 };

void AffineU(const double x[3], double u[3])
{
  for (int row = 0; row < 3; ++row)
  {
    u[row] = Offset[row];
    for (int column = 0; column < 3; ++column)
    {
      u[row] += Affine[3 * row + column] * x[column];
    }
  }
}

vtkSmartPointer<vtkImageData> AffineField()
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(20, 24, 16);
  field->SetSpacing(1.5, 1.0, 2.0);
  field->SetOrigin(-10.0, 5.0, 3.0);
  // 30 degrees about z, then 20 about x.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const double a = std::cos(M_PI / 9), b = std::sin(M_PI / 9);
  const double rz[9] = { c, -s, 0, s, c, 0, 0, 0, 1 };
  const double rx[9] = { 1, 0, 0, 0, a, -b, 0, b, a };
  double direction[9];
  vtkMatrix3x3::Multiply3x3(rx, rz, direction);
  field->SetDirectionMatrix(direction);
  vtkNew<vtkDoubleArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(field->GetNumberOfPoints());
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 20; ++i)
      {
        double x[3], value[3];
        field->TransformIndexToPhysicalPoint(i, j, k, x);
        AffineU(x, value);
        const int ijk[3] = { i, j, k };
        u->SetTuple(field->ComputePointId(const_cast<int*>(ijk)), value);
      }
  field->GetPointData()->SetVectors(u);
  return field;
}

void CheckWarpedGrid()
{
  vtkSmartPointer<vtkImageData> field = AffineField();
  double largest = 0.0;
  vtkIdType checked = 0;
  for (int plane = 0; plane < 3; ++plane)
  {
    vtkNew<vtkDeformationSliceView> view;
    view->SetFieldData(field);
    view->SetPlane(plane);
    view->SetPosition(view->GetCentre() + 0.37);
    view->SetOverlay(vtkDeformationSliceView::OVERLAY_NONE);
    view->SetGridSpacing(2.5);
    vtkNew<vtkRenderer> renderer;
    DC_CHECK(view->Populate(renderer));
    vtkPolyData* grid = view->GetGridLines();
    vtkPolyData* warped = view->GetWarpedGridLines();
    DC_CHECK(grid && warped && grid->GetNumberOfPoints() == warped->GetNumberOfPoints());
    if (!grid || !warped)
    {
      continue;
    }
    vtkDataArray* valid = grid->GetPointData()->GetArray("vtkValidPointMask");
    const int normal = vtkDeformationSliceView::GetNormalAxis(plane);
    for (vtkIdType id = 0; id < grid->GetNumberOfPoints(); ++id)
    {
      if (valid->GetTuple1(id) == 0.0)
      {
        continue; // outside the rotated grid
      }
      double x[3], moved[3], u[3];
      grid->GetPoint(id, x);
      warped->GetPoint(id, moved);
      AffineU(x, u);
      u[normal] = 0.0;
      for (int axis = 0; axis < 3; ++axis)
      {
        largest = std::max(largest, std::abs(moved[axis] - (x[axis] + u[axis])));
      }
      ++checked;
    }
    // The lines run only through vertices inside the field: beyond it u is
    // unknown. The rotated grid leaves some of the plane's box outside.
    vtkIdType count = 0, outside = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* lines = warped->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
    {
      for (vtkIdType i = 0; i < count; ++i)
      {
        outside += valid->GetTuple1(ids[i]) == 0.0;
      }
    }
    DC_CHECK(outside == 0);
    DC_CHECK(lines->GetNumberOfCells() > 0);
  }
  std::cout << "warped grid: " << checked << " vertices inside the field, largest error " << largest
            << " mm\n";
  DC_CHECK(checked > 1000);
  DC_CHECK(largest <= 1e-4);
}

/// fig. 2's field on another grid of the same points: voxel (i, j, k) of the
/// new grid is the identity grid's voxel index(i, j, k).
vtkSmartPointer<vtkImageData> Regridded(vtkImageData* identity, const double direction[9],
  const double origin[3], void (*index)(int, int, int, int[3]))
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(identity->GetDimensions());
  field->SetSpacing(identity->GetSpacing());
  field->SetOrigin(origin);
  field->SetDirectionMatrix(direction);
  vtkDataArray* source = identity->GetPointData()->GetVectors();
  vtkNew<vtkFloatArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(source->GetNumberOfTuples());
  const int* dimensions = identity->GetDimensions();
  for (int k = 0; k < dimensions[2]; ++k)
    for (int j = 0; j < dimensions[1]; ++j)
      for (int i = 0; i < dimensions[0]; ++i)
      {
        int from[3];
        index(i, j, k, from);
        int to[3] = { i, j, k };
        u->SetTuple(field->ComputePointId(to), source->GetTuple(identity->ComputePointId(from)));
      }
  field->GetPointData()->SetVectors(u);
  return field;
}

void CheckDirections()
{
  vtkSmartPointer<vtkImageData> identity = Preset("fig2");
  const int last = identity->GetDimensions()[0] - 1;
  static int lastIndex;
  lastIndex = last;
  // x flipped: i runs to the patient's right.
  const double flip[9] = { -1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const double flipOrigin[3] = { double(last), 0, 0 };
  vtkSmartPointer<vtkImageData> flipped = Regridded(identity, flip, flipOrigin,
    [](int i, int j, int k, int from[3])
    {
      from[0] = lastIndex - i;
      from[1] = j;
      from[2] = k;
    });
  // A quarter turn about z: i runs posterior, j to the right.
  const double turn[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  vtkSmartPointer<vtkImageData> turned = Regridded(identity, turn, flipOrigin,
    [](int i, int j, int k, int from[3])
    {
      from[0] = lastIndex - j;
      from[1] = i;
      from[2] = k;
    });

  vtkImageData* fields[3] = { identity, flipped, turned };
  vtkSmartPointer<vtkImageData> images[3];
  std::string letters[3];
  for (int f = 0; f < 3; ++f)
  {
    SliceWindow window(2);
    for (int plane = 0; plane < 2; ++plane)
    {
      vtkNew<vtkDeformationSliceView> view;
      view->SetFieldData(fields[f]);
      view->SetPlane(
        plane == 0 ? vtkDeformationSliceView::AXIAL : vtkDeformationSliceView::SAGITTAL);
      view->SetPosition(plane == 0 ? 32.0 : 46.0);
      view->SetThreshold(0.05);
      view->SetGridSpacing(6.0);
      view->SetGlyphSpacing(8.0);
      DC_CHECK(window.Add(view, plane));
      for (int edge = 0; edge < 4; ++edge)
      {
        letters[f] += view->GetEdgeLetter(edge);
      }
    }
    images[f] = window.Capture();
  }
  DC_CHECK(letters[0] == "RLAPAPSI");
  for (int f = 1; f < 3; ++f)
  {
    DC_CHECK(letters[f] == letters[0]);
    vtkDataArray* a = images[0]->GetPointData()->GetScalars();
    vtkDataArray* b = images[f]->GetPointData()->GetScalars();
    vtkIdType differing = 0;
    double largest = 0.0;
    for (vtkIdType id = 0; id < a->GetNumberOfTuples(); ++id)
    {
      double worst = 0.0;
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        worst = std::max(worst, std::abs(a->GetComponent(id, c) - b->GetComponent(id, c)));
      }
      largest = std::max(largest, worst);
      differing += worst > 16.0 ? 1 : 0;
    }
    const double percent = 100.0 * differing / a->GetNumberOfTuples();
    std::cout << (f == 1 ? "flipped" : "turned") << " grid against the identity: " << percent
              << "% of pixels differ by more than 16 of 255, the largest by " << largest << "\n";
    DC_CHECK(percent <= 0.5);
  }
}

/// u_at_point as `deformcast probe` prints it.
bool ProbeTool(const std::string& tool, const std::string& field, const double x[3], double u[3])
{
  std::ostringstream command;
  command.precision(17);
  command << "\"" << tool << "\" probe --field \"" << field << "\" --point " << x[0] << "," << x[1]
          << "," << x[2];
  FILE* pipe = popen(command.str().c_str(), "r");
  if (!pipe)
  {
    return false;
  }
  char line[4096];
  bool found = false;
  while (std::fgets(line, sizeof(line), pipe))
  {
    if (std::sscanf(line, "u_at_point: %lf %lf %lf", &u[0], &u[1], &u[2]) == 3)
    {
      found = true;
    }
  }
  return pclose(pipe) == 0 && found;
}

void CheckAgainstProbe(const std::string& tool, const std::string& folder)
{
  vtkSmartPointer<vtkImageData> fig2 = Preset("fig2");
  const std::string path = folder + "/slice-grid-fig2.vti";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(fig2);
  DC_CHECK(writer->Write() == 1);
  vtkNew<vtkDeformationSliceView> view;
  view->SetFieldData(fig2);
  view->SetPlane(vtkDeformationSliceView::CORONAL);
  view->SetPosition(18.5);
  view->SetGridSpacing(5.0);
  vtkNew<vtkRenderer> renderer;
  DC_CHECK(view->Populate(renderer));
  vtkPolyData* grid = view->GetGridLines();
  vtkPolyData* warped = view->GetWarpedGridLines();
  // Nodes (x and z on the 5 mm lattice) near the rotation and the source.
  const double nodes[4][2] = { { 45, 30 }, { 40, 35 }, { 20, 30 }, { 50, 25 } };
  double largest = 0.0;
  int compared = 0;
  for (const auto& node : nodes)
  {
    for (vtkIdType id = 0; id < grid->GetNumberOfPoints(); ++id)
    {
      double x[3];
      grid->GetPoint(id, x);
      if (std::abs(x[0] - node[0]) > 1e-9 || std::abs(x[2] - node[1]) > 1e-9)
      {
        continue;
      }
      double u[3], moved[3];
      DC_CHECK(ProbeTool(tool, path, x, u));
      warped->GetPoint(id, moved);
      u[1] = 0.0; // the coronal plane's normal
      for (int axis = 0; axis < 3; ++axis)
      {
        largest = std::max(largest, std::abs(moved[axis] - (x[axis] + u[axis])));
      }
      ++compared;
      break;
    }
  }
  std::cout << "warped grid against deformcast probe: " << compared << " nodes, largest error "
            << largest << " mm\n";
  DC_CHECK(compared == 4);
  DC_CHECK(largest <= 1e-4);
}

void CheckOutside()
{
  vtkNew<vtkDeformationSliceView> view;
  view->SetFieldData(Preset("fig2"));
  view->SetPlane(vtkDeformationSliceView::CORONAL);
  view->SetPosition(64.5);
  vtkNew<vtkRenderer> renderer;
  vtkDeformationMessageCapture capture;
  DC_CHECK(!view->Populate(renderer));
  DC_CHECK(capture.HasError());
  DC_CHECK(capture.GetFirstMessage().find("outside the field") != std::string::npos);
  DC_CHECK(renderer->GetViewProps()->GetNumberOfItems() == 0);
}
}

int TestSliceViewGeometry(int argc, char* argv[])
{
  CheckWarpedGrid();
  CheckDirections();
  CheckOutside();
  if (argc >= 3)
  {
    CheckAgainstProbe(argv[1], argv[2]);
  }
  return deformcast_testing::Result();
}
