// vtkDeformationStatistics against fields whose numbers are known in closed
// form:
// - u_x = c x^2 on an anisotropic grid: central differences of a quadratic
//   are exact, det J = 1 + c (x_hi + x_lo) at each voxel (hi, lo its
//   neighbours along x, itself at a face), so det J's statistics, SDlogJ
//   and Learn2Reg's (det J + 3 over the voxels 2 from every face) follow
//   from that list; nothing folds.
// - a uniform fold, J = diag(-0.5, 1, 1), inside a mask that leaves out the
//   faces: every stencil is folded, the eight one-sided ones at -0.5 and J1*,
//   J2* at -1, so NDV is 0.5 a voxel, SDlogJ has nothing to go on (every
//   voxel excluded) and the region shrank by 150%.
// - a checkerboard of +-0.6 voxels in a block: central differences see det
//   J = 1 (no fold), the digital stencils fold the block.
// - the same field on a rotated, anisotropic grid in mm and as its
//   voxel-unit twin on the identity grid: the same numbers but the volumes.
// - a label map (labels 1, 2, 5; one of them outside the mask) and a mask
//   on another grid; an empty mask is refused.
// - pieces (ParaView's ranks) of fig. 2's field from a source that cuts
//   its output into pieces: piece 0 of 2 has the whole field's numbers,
//   piece 1 the columns without rows.
#include "DeformCastTesting.h"
#include "MeasuresTesting.h"
#include "vtkDeformationStatistics.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkAbstractArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkTable.h>
#include <vtkTestErrorObserver.h>
#include <vtkVariant.h>

#include <numeric>
#include <vector>

using namespace measures_testing;

namespace
{
double Value(vtkTable* table, int row, const char* column)
{
  vtkAbstractArray* array = table->GetColumnByName(column);
  return array ? table->GetValueByName(row, column).ToDouble() : std::nan("");
}

vtkSmartPointer<vtkTable> Statistics(
  vtkImageData* field, vtkImageData* mask = nullptr, vtkImageData* labels = nullptr)
{
  vtkNew<vtkDeformationStatistics> statistics;
  statistics->SetInputData(field);
  if (mask)
  {
    statistics->SetMaskData(mask);
  }
  if (labels)
  {
    statistics->SetLabelsData(labels);
  }
  statistics->Update();
  return statistics->GetOutput();
}

double Mean(const std::vector<double>& values)
{
  return std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

double Deviation(const std::vector<double>& values)
{
  const double mean = Mean(values);
  double squares = 0.0;
  for (double value : values)
  {
    squares += (value - mean) * (value - mean);
  }
  return std::sqrt(squares / values.size());
}

/// An integer image on @a grid, @a value(i, j, k) at each voxel.
vtkSmartPointer<vtkImageData> Integers(
  const GridSpec& grid, const std::function<int(int, int, int)>& value)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(grid);
  vtkNew<vtkIntArray> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (int k = 0; k < grid.Size[2]; ++k)
  {
    for (int j = 0; j < grid.Size[1]; ++j)
    {
      for (int i = 0; i < grid.Size[0]; ++i)
      {
        const int index[3] = { i, j, k };
        values->SetValue(image->ComputePointId(const_cast<int*>(index)), value(i, j, k));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

void TestQuadratic()
{
  GridSpec grid = Cube(12);
  grid.Size[0] = 20;
  grid.Spacing[0] = 0.5;
  grid.Spacing[2] = 2.0;
  grid.Origin[0] = -3.0;
  const double c = 0.08;
  vtkSmartPointer<vtkImageData> field =
    MakeField(grid, [c](const Vec3d& x) { return Vec3d(c * x.x * x.x, 0.0, 0.0); });
  std::vector<double> row, interior;
  for (int i = 0; i < grid.Size[0]; ++i)
  {
    const double hi = grid.Origin[0] + grid.Spacing[0] * std::min(i + 1, grid.Size[0] - 1);
    const double lo = grid.Origin[0] + grid.Spacing[0] * std::max(i - 1, 0);
    row.push_back(1.0 + c * (hi + lo));
    if (i >= 2 && i < grid.Size[0] - 2)
    {
      interior.push_back(std::log(row.back() + 3.0));
    }
  }
  std::vector<double> logarithms;
  for (double value : row)
  {
    logarithms.push_back(std::log(value));
  }
  std::vector<double> sorted = row;
  std::sort(sorted.begin(), sorted.end());
  vtkSmartPointer<vtkTable> table = Statistics(field);
  DC_CHECK(table->GetNumberOfRows() == 1);
  const double voxels = 20.0 * 12.0 * 12.0;
  DC_CHECK_NEAR(Value(table, 0, "voxels"), voxels, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "volume_mm3"), voxels * 0.5 * 2.0, 1e-9);
  DC_CHECK_NEAR(Value(table, 0, "det_min"), sorted.front(), 1e-6);
  DC_CHECK_NEAR(Value(table, 0, "det_max"), sorted.back(), 1e-6);
  DC_CHECK_NEAR(Value(table, 0, "det_mean"), Mean(row), 1e-6);
  DC_CHECK_NEAR(Value(table, 0, "det_std"), Deviation(row), 1e-6);
  // 20 x-values, each 144 times: the median lies between the 10th and 11th.
  DC_CHECK_NEAR(Value(table, 0, "det_p50"), 0.5 * (sorted[9] + sorted[10]), 1e-6);
  DC_CHECK_NEAR(Value(table, 0, "sdlogj"), Deviation(logarithms), 1e-6);
  DC_CHECK_NEAR(Value(table, 0, "sdlogj_excluded"), 0.0, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "sdlogj_l2r"), Deviation(interior), 1e-9);
  DC_CHECK_NEAR(Value(table, 0, "volume_change_mm3"), (Mean(row) - 1.0) * voxels, 1e-3);
  DC_CHECK_NEAR(Value(table, 0, "volume_change_percent"), 100.0 * (Mean(row) - 1.0), 1e-4);
  DC_CHECK(Value(table, 0, "folds_central") == 0.0 && Value(table, 0, "folds_digital") == 0.0);
  DC_CHECK(Value(table, 0, "ndv") == 0.0);
}

void TestUniformFold()
{
  const GridSpec grid = Cube(10);
  vtkSmartPointer<vtkImageData> field =
    MakeField(grid, [](const Vec3d& x) { return Vec3d(-1.5 * x.x, 0.0, 0.0); });
  vtkSmartPointer<vtkImageData> mask = Integers(grid,
    [](int i, int j, int k) { return i > 0 && i < 9 && j > 0 && j < 9 && k > 0 && k < 9 ? 1 : 0; });
  vtkSmartPointer<vtkTable> table = Statistics(field, mask);
  DC_CHECK(table->GetValueByName(0, "region").ToString() == "mask");
  const double voxels = 8.0 * 8.0 * 8.0;
  DC_CHECK_NEAR(Value(table, 0, "voxels"), voxels, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "folds_central_percent"), 100.0, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "folds_digital_percent"), 100.0, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "ndv"), 0.5 * voxels, 1e-9);
  DC_CHECK_NEAR(Value(table, 0, "ndv_percent"), 50.0, 1e-9);
  DC_CHECK(std::isnan(Value(table, 0, "sdlogj")));
  DC_CHECK_NEAR(Value(table, 0, "sdlogj_excluded"), voxels, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "volume_change_percent"), -150.0, 1e-9);
  DC_CHECK_NEAR(Value(table, 0, "det_mean"), -0.5, 1e-9);
}

/// u_x = +-0.6 voxels alternating with i + j + k inside [4, 11]^3 of 16^3.
vtkSmartPointer<vtkImageData> Checkerboard()
{
  const GridSpec grid = Cube(16);
  vtkSmartPointer<vtkImageData> field = MakeField(grid,
    [](const Vec3d& x)
    {
      const int i = static_cast<int>(std::lround(x.x)), j = static_cast<int>(std::lround(x.y)),
                k = static_cast<int>(std::lround(x.z));
      const bool inside = i >= 4 && i <= 11 && j >= 4 && j <= 11 && k >= 4 && k <= 11;
      return Vec3d(inside ? ((i + j + k) % 2 ? 0.6 : -0.6) : 0.0, 0.0, 0.0);
    });
  return field;
}

void TestCheckerboard()
{
  vtkSmartPointer<vtkTable> table = Statistics(Checkerboard());
  std::cout << "checkerboard: folds central " << Value(table, 0, "folds_central") << ", digital "
            << Value(table, 0, "folds_digital") << ", NDV " << Value(table, 0, "ndv") << "\n";
  // Inside the block the central differences cancel; on its faces they see
  // half a jump, 0.3, never enough to fold.
  DC_CHECK(Value(table, 0, "folds_central") == 0.0);
  // det of a one-sided stencil is 1 + the x-step of u_x: 1 - 1.2 towards a
  // neighbour of the other sign, so the 6 x 8 x 8 voxels between i = 5 and
  // 10 fold, and of the faces i = 4 and 11 the half whose outer neighbour,
  // across the block's own jump, is of the other sign: 448 voxels. J1* =
  // 2 - d1 - d2 + d3 (d the steps of u_x) is at least 0.2: none folds. Each
  // folded voxel has four stencils at -0.2: NDV 4 x 0.2 / 12 each.
  DC_CHECK_NEAR(Value(table, 0, "folds_digital"), 448.0, 0.0);
  DC_CHECK_NEAR(Value(table, 0, "ndv"), 448.0 * 0.8 / 12.0, 1e-9);
}

void TestRotatedTwin()
{
  // 30 degrees about (1, 1, 1) / sqrt(3), spacing 0.7 x 1.3 x 2.1 mm.
  GridSpec grid = Cube(14);
  const double rotation[9] = { 0.9106836025229591, -0.2440169358562924, 0.3333333333333333,
    0.3333333333333333, 0.9106836025229591, -0.2440169358562924, -0.2440169358562924,
    0.3333333333333333, 0.9106836025229591 };
  std::copy(rotation, rotation + 9, grid.Direction);
  const double spacing[3] = { 0.7, 1.3, 2.1 };
  std::copy(spacing, spacing + 3, grid.Spacing);
  grid.Origin[0] = 5.0;
  grid.Origin[2] = -8.0;
  vtkSmartPointer<vtkImageData> physical = MakeImage(grid);
  // A field with folds: a swirl and a compression, defined in voxel units.
  const auto inVoxels = [](int i, int j, int k)
  {
    const double x = i - 6.5, y = j - 6.5, z = k - 6.5;
    const double falloff = std::exp(-(x * x + y * y + z * z) / 18.0);
    return Vec3d(-2.5 * x * falloff + 0.3 * std::sin(0.9 * j), 1.8 * z * falloff,
      -1.2 * y * falloff + 0.2 * std::cos(0.7 * i));
  };
  const GridSpec unit = Cube(14);
  vtkSmartPointer<vtkImageData> twin = MakeImage(unit);
  vtkNew<vtkDoubleArray> millimetres, voxels;
  for (vtkDoubleArray* array : { millimetres.Get(), voxels.Get() })
  {
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(physical->GetNumberOfPoints());
  }
  for (int k = 0; k < 14; ++k)
  {
    for (int j = 0; j < 14; ++j)
    {
      for (int i = 0; i < 14; ++i)
      {
        const vtkIdType id = i + 14 * (j + 14 * k);
        const Vec3d v = inVoxels(i, j, k);
        // u = D S v: the voxel-unit displacement in mm.
        const double scaled[3] = { spacing[0] * v.x, spacing[1] * v.y, spacing[2] * v.z };
        double u[3];
        for (int row = 0; row < 3; ++row)
        {
          u[row] = rotation[3 * row] * scaled[0] + rotation[3 * row + 1] * scaled[1] +
            rotation[3 * row + 2] * scaled[2];
        }
        voxels->SetTuple3(id, v.x, v.y, v.z);
        millimetres->SetTuple3(id, u[0], u[1], u[2]);
      }
    }
  }
  physical->GetPointData()->SetVectors(millimetres);
  twin->GetPointData()->SetVectors(voxels);
  vtkSmartPointer<vtkTable> inMillimetres = Statistics(physical);
  vtkSmartPointer<vtkTable> inVoxelUnits = Statistics(twin);
  std::cout << "rotated twin: folds central " << Value(inMillimetres, 0, "folds_central")
            << ", digital " << Value(inMillimetres, 0, "folds_digital") << ", NDV "
            << Value(inMillimetres, 0, "ndv") << ", SDlogJ (L2R) "
            << Value(inMillimetres, 0, "sdlogj_l2r") << "\n";
  DC_CHECK(Value(inMillimetres, 0, "folds_digital") > 0.0);
  for (const char* column : { "voxels", "det_min", "det_max", "det_mean", "det_std", "det_p01",
         "det_p50", "det_p99", "folds_central", "folds_digital", "ndv", "ndv_percent", "sdlogj",
         "sdlogj_excluded", "sdlogj_l2r", "volume_change_percent" })
  {
    const double a = Value(inMillimetres, 0, column), b = Value(inVoxelUnits, 0, column);
    if (!(std::abs(a - b) <= 1e-5 * (1.0 + std::abs(b))))
    {
      std::cerr << column << ": " << a << " in mm, " << b << " in voxel units\n";
      ++deformcast_testing::FailureCount();
    }
  }
  const double voxelVolume = 0.7 * 1.3 * 2.1;
  DC_CHECK_NEAR(Value(inMillimetres, 0, "ndv_mm3"), Value(inVoxelUnits, 0, "ndv") * voxelVolume,
    1e-6 * (1.0 + Value(inVoxelUnits, 0, "ndv")));
}

void TestRegions()
{
  const GridSpec grid = Cube(12);
  vtkSmartPointer<vtkImageData> field =
    MakeField(grid, [](const Vec3d& x) { return Vec3d(0.02 * x.x * x.x, 0.0, 0.0); });
  // Labels 1 (i < 4), 2 (4 <= i < 8) and 5 (k >= 10); the mask leaves out k >= 10.
  vtkSmartPointer<vtkImageData> labels = Integers(grid,
    [](int i, int, int k) {
      return k >= 10 ? 5 : i < 4 ? 1 : i < 8 ? 2 : 0;
    });
  vtkSmartPointer<vtkImageData> mask = Integers(grid, [](int, int, int k) { return k < 10; });
  vtkSmartPointer<vtkTable> table = Statistics(field, mask, labels);
  // Labels 3 and 4, absent from the map, get no row.
  DC_CHECK(table->GetNumberOfRows() == 4);
  DC_CHECK(table->GetValueByName(1, "region").ToString() == "label 1");
  DC_CHECK(table->GetValueByName(3, "label").ToInt() == 5);
  DC_CHECK_NEAR(Value(table, 0, "voxels"), 12.0 * 12.0 * 10.0, 0.0);
  DC_CHECK_NEAR(Value(table, 1, "voxels"), 4.0 * 12.0 * 10.0, 0.0);
  DC_CHECK_NEAR(Value(table, 2, "voxels"), 4.0 * 12.0 * 10.0, 0.0);
  // Label 5 lies outside the mask: no voxels, no numbers.
  DC_CHECK_NEAR(Value(table, 3, "voxels"), 0.0, 0.0);
  DC_CHECK(std::isnan(Value(table, 3, "det_mean")) && std::isnan(Value(table, 3, "sdlogj")));
  // Label 1 (x in 0..3) shrinks nowhere and grows less than label 2 (4..7).
  DC_CHECK(Value(table, 1, "volume_change_percent") < Value(table, 2, "volume_change_percent"));

  // A mask on a coarser grid over the same box: resampled with a warning.
  GridSpec coarse = Cube(6);
  for (double& spacing : coarse.Spacing)
  {
    spacing = 2.2;
  }
  vtkSmartPointer<vtkImageData> coarseMask =
    Integers(coarse, [](int, int, int k) { return k < 4; });
  vtkNew<vtkDeformationStatistics> resampling;
  vtkNew<vtkTest::ErrorObserver> warnings;
  resampling->AddObserver(vtkCommand::WarningEvent, warnings);
  resampling->SetInputData(field);
  resampling->SetMaskData(coarseMask);
  resampling->Update();
  DC_CHECK(warnings->GetWarningMessage().find("resampled nearest-neighbour") != std::string::npos);
  // Field voxel k lies nearest to coarse voxel round(k / 2.2): k <= 7 are in.
  DC_CHECK_NEAR(Value(resampling->GetOutput(), 0, "voxels"), 12.0 * 12.0 * 8.0, 0.0);

  // A mask of nothing.
  vtkNew<vtkDeformationStatistics> empty;
  vtkNew<vtkTest::ErrorObserver> errors;
  empty->AddObserver(vtkCommand::ErrorEvent, errors);
  empty->SetInputData(field);
  empty->SetMaskData(Integers(grid, [](int, int, int) { return 0; }));
  empty->Update();
  DC_CHECK(errors->GetErrorMessage().find("the mask selects no voxel") != std::string::npos);
}

void TestPieces()
{
  vtkNew<vtkSyntheticDeformationSource> source;
  source->SetPreset("fig2");
  vtkNew<vtkDeformationStatistics> whole;
  whole->SetInputConnection(source->GetOutputPort());
  whole->Update();
  vtkTable* expected = whole->GetOutput();
  DC_CHECK(expected->GetNumberOfRows() == 1);
  DC_CHECK_NEAR(Value(expected, 0, "voxels"), 64.0 * 64.0 * 64.0, 0.0);
  for (int piece = 0; piece < 2; ++piece)
  {
    vtkNew<vtkDeformationStatistics> statistics;
    statistics->SetInputConnection(source->GetOutputPort());
    statistics->UpdatePiece(piece, 2, 1);
    vtkTable* table = statistics->GetOutput();
    DC_CHECK(table->GetNumberOfColumns() == expected->GetNumberOfColumns());
    DC_CHECK(table->GetNumberOfRows() == (piece == 0 ? 1 : 0));
    // The same numbers but the threads' order of merging their sums.
    for (vtkIdType column = 2; piece == 0 && column < table->GetNumberOfColumns(); ++column)
    {
      const char* name = expected->GetColumnName(column);
      const double value = Value(expected, 0, name);
      DC_CHECK_NEAR(Value(table, 0, name), value, 1e-12 * (1.0 + std::abs(value)));
    }
  }
}
}

int TestDeformationStatistics(int, char*[])
{
  TestQuadratic();
  TestUniformFold();
  TestCheckerboard();
  TestRotatedTwin();
  TestRegions();
  TestPieces();
  return deformcast_testing::Result();
}
