// The skip grid against brute force: on a field with a growing blob, a fold
// and faint noise (44 x 40 x 36 voxels, anisotropic spacing, partial blocks
// at the far sides), every block where some position shows something, as
// the shader computes it there (the CPU twins in DeformationMath.h on
// trilinear samples, clamped central differences, the opacity table read
// between texel centres), must be marked visible, and every block where
// some position folds must be marked as possibly folding; checked at 1,000
// positions per block, for growth at h = 1 and h = 3, for |u| and for the
// Gaussian measure texture. The empty radii must be the chessboard
// distances to the nearest visible block, and the grid must not be
// vacuous: at least half of it empty, the fold's blocks the only fold ones
// within two blocks.
#include "DeformCastTesting.h"
#include "DeformationMath.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationSkipGrid.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace
{
using glm::dmat3;
using glm::dvec3;
using FocusKind = vtkDeformationShaderVariant::FocusKind;
constexpr int B = vtkDeformationSkipGrid::BlockSize;
const int Dimensions[3] = { 44, 40, 36 };
const double Spacing[3] = { 1.0, 1.2, 0.8 };

struct Grid
{
  std::vector<float> Values;
  int Components;

  double At(int c, int x, int y, int z) const
  {
    return this
      ->Values[size_t(Components) * (x + Dimensions[0] * (y + size_t(Dimensions[1]) * z)) + c];
  }

  // Trilinear, clamped to the edge, as a texture with texel centres at voxels.
  double Trilinear(int c, dvec3 p) const
  {
    const dvec3 top(Dimensions[0] - 1, Dimensions[1] - 1, Dimensions[2] - 1);
    p = glm::clamp(p, dvec3(0.0), top);
    const glm::ivec3 i = glm::min(glm::ivec3(glm::floor(p)), glm::ivec3(top) - 1);
    const dvec3 f = p - dvec3(i);
    double value = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::ivec3 o(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
      value += w * this->At(c, i.x + o.x, i.y + o.y, i.z + o.z);
    }
    return value;
  }

  dvec3 Vector(dvec3 p) const
  {
    return dvec3(this->Trilinear(0, p), this->Trilinear(1, p), this->Trilinear(2, p));
  }
};

// A growing blob, a folding spot and faint noise, in physical units.
Grid MakeField()
{
  Grid field{ std::vector<float>(3 * size_t(Dimensions[0]) * Dimensions[1] * Dimensions[2]), 3 };
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-1e-4f, 1e-4f);
  size_t i = 0;
  for (int z = 0; z < Dimensions[2]; ++z)
  {
    for (int y = 0; y < Dimensions[1]; ++y)
    {
      for (int x = 0; x < Dimensions[0]; ++x)
      {
        const dvec3 p(x * Spacing[0], y * Spacing[1], z * Spacing[2]);
        const dvec3 blob = p - dvec3(10.0, 12.0, 9.0);
        const dvec3 fold = p - dvec3(34.0, 34.0, 20.0);
        dvec3 u = 0.4 * blob * std::exp(-glm::dot(blob, blob) / 16.0);
        u.x += -3.0 * fold.x * std::exp(-glm::dot(fold, fold) / 4.0);
        for (int c = 0; c < 3; ++c)
        {
          field.Values[i++] = static_cast<float>(u[c]) + noise(random);
        }
      }
    }
  }
  return field;
}

// The opacity table as transfer_table.glsl reads it.
struct Table
{
  std::vector<float> Values = std::vector<float>(1024);
  double Domain[2];

  Table(vtkPiecewiseFunction* function, double low, double high)
    : Domain{ low, high }
  {
    function->GetTable(low, high, 1024, this->Values.data());
  }

  double Opacity(double value) const
  {
    const double position =
      std::clamp((value - this->Domain[0]) / (this->Domain[1] - this->Domain[0]), 0.0, 1.0) * 1023;
    const int i = std::min(static_cast<int>(position), 1022);
    return this->Values[i] + (position - i) * (this->Values[i + 1] - this->Values[i]);
  }

  bool CanShow(double low, double high) const
  {
    // Brute force over the range, finer than the table.
    for (int i = 0; i <= 4096; ++i)
    {
      if (this->Opacity(low + (high - low) * i / 4096.0) > 0.0)
      {
        return true;
      }
    }
    return false;
  }
};

// What the shader computes at index position p: opacity and whether it folds.
using Sample = std::function<void(dvec3 p, double& opacity, bool& folded)>;

Sample CentralGrowth(const Grid& field, const Table& table, double h)
{
  return [&field, &table, h](dvec3 p, double& opacity, bool& folded)
  {
    dmat3 indexGradient;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double forward = std::clamp(Dimensions[axis] - 1 - p[axis], 0.0, h);
      const double backward = std::clamp(p[axis], 0.0, h);
      dvec3 step(0.0);
      step[axis] = 1.0;
      indexGradient[axis] = deformcast::centralDifference(
        field.Vector(p + forward * step), field.Vector(p - backward * step), forward + backward);
    }
    const dmat3 physicalToIndex(
      dvec3(1.0 / Spacing[0], 0, 0), dvec3(0, 1.0 / Spacing[1], 0), dvec3(0, 0, 1.0 / Spacing[2]));
    const double d =
      deformcast::determinantMinusOne(deformcast::physicalGradient(indexGradient, physicalToIndex));
    folded = deformcast::isFolded(d);
    opacity = table.Opacity(std::abs(deformcast::growthFromDeterminantMinusOne(d)));
  };
}

// Checks @a grid against @a sample at 1,000 positions per block; returns the
// number of blocks brute force finds visible.
int CheckConservative(const vtkDeformationSkipGrid& grid, const Sample& sample, int& foldBlocks)
{
  const std::array<int, 3>& blocks = grid.GetBlockCounts();
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int visibleBlocks = 0;
  foldBlocks = 0;
  for (int bz = 0; bz < blocks[2]; ++bz)
  {
    for (int by = 0; by < blocks[1]; ++by)
    {
      for (int bx = 0; bx < blocks[0]; ++bx)
      {
        const size_t index = (size_t(bz) * blocks[1] + by) * blocks[0] + bx;
        bool visible = false, folds = false;
        for (int n = 0; n < 1000; ++n)
        {
          dvec3 p;
          const int b[3] = { bx, by, bz };
          for (int axis = 0; axis < 3; ++axis)
          {
            // A lattice of half voxels plus random positions, inside the
            // texel-centre box where the shader samples.
            const double offset =
              n < 512 ? ((n >> (3 * axis)) & 7) + ((n & 1) ? 0.5 : 0.0) : B * unit(random);
            p[axis] = std::min(b[axis] * B + offset, Dimensions[axis] - 1.0);
          }
          double opacity;
          bool folded;
          sample(p, opacity, folded);
          visible = visible || folded || opacity > 0.0;
          folds = folds || folded;
        }
        visibleBlocks += visible ? 1 : 0;
        foldBlocks += folds ? 1 : 0;
        if (visible && !grid.GetVisible()[index])
        {
          std::cerr << "block " << bx << " " << by << " " << bz << " shows but is empty\n";
          DC_CHECK(false);
        }
        if (folds && !grid.GetMayFold()[index])
        {
          std::cerr << "block " << bx << " " << by << " " << bz << " folds but is not flagged\n";
          DC_CHECK(false);
        }
      }
    }
  }
  return visibleBlocks;
}

void CheckRadii(const vtkDeformationSkipGrid& grid)
{
  const std::array<int, 3>& n = grid.GetBlockCounts();
  for (int channel = 0; channel < 2; ++channel)
  {
    const std::vector<unsigned char>& shows = channel == 0 ? grid.GetVisible() : grid.GetMayFold();
    bool anyShows = std::any_of(shows.begin(), shows.end(), [](unsigned char v) { return v; });
    for (int z = 0; z < n[2]; ++z)
    {
      for (int y = 0; y < n[1]; ++y)
      {
        for (int x = 0; x < n[0]; ++x)
        {
          int nearest = std::max({ n[0], n[1], n[2] }) + 1;
          for (size_t i = 0; i < shows.size(); ++i)
          {
            if (shows[i])
            {
              const int ix = int(i % n[0]), iy = int(i / n[0] % n[1]), iz = int(i / n[0] / n[1]);
              nearest = std::min(
                nearest, std::max({ std::abs(ix - x), std::abs(iy - y), std::abs(iz - z) }));
            }
          }
          const float radius = grid.GetRadii()[2 * ((size_t(z) * n[1] + y) * n[0] + x) + channel];
          DC_CHECK(radius == float(nearest) || (!anyShows && radius >= nearest));
        }
      }
    }
  }
}

int Count(const std::vector<unsigned char>& flags)
{
  return static_cast<int>(std::count(flags.begin(), flags.end(), 1));
}
}

int TestSkipGrid(int, char*[])
{
  const Grid field = MakeField();
  vtkNew<vtkPiecewiseFunction> growthOpacity;
  growthOpacity->AddPoint(0.0, 0.0);
  growthOpacity->AddPoint(0.1, 0.0);
  growthOpacity->AddPoint(0.3, 0.5);
  growthOpacity->AddPoint(1.0, 0.5);
  const Table growthTable(growthOpacity, 0.0, 1.0);
  auto growthCanShow = [&growthTable](double low, double high)
  { return growthTable.CanShow(low, high); };
  const float physicalToIndex[9] = { float(1.0 / Spacing[0]), 0, 0, 0, float(1.0 / Spacing[1]), 0,
    0, 0, float(1.0 / Spacing[2]) };

  vtkDeformationSkipGrid grid;
  grid.ComputeFromDisplacement(
    FocusKind::GrowthCentralDifferences, field.Values.data(), Dimensions);
  DC_CHECK(grid.GetBlockCounts()[0] == 6 && grid.GetBlockCounts()[1] == 5 &&
    grid.GetBlockCounts()[2] == 5);
  for (double h : { 1.0, 3.0 })
  {
    grid.Classify(physicalToIndex, h, growthCanShow);
    int foldBlocks = 0;
    const int visible = CheckConservative(grid, CentralGrowth(field, growthTable, h), foldBlocks);
    std::cout << "growth h=" << h << ": " << visible << " blocks show by brute force, "
              << Count(grid.GetVisible()) << " of " << grid.GetVisible().size() << " marked; folds "
              << foldBlocks << ", marked " << Count(grid.GetMayFold()) << "\n";
    // At h = 3 the differences span the small fold and no longer see it.
    DC_CHECK(visible > 0 && (foldBlocks > 0 || h > 1.0));
    DC_CHECK(2 * Count(grid.GetVisible()) <= int(grid.GetVisible().size()));
    // The fold at (34, 34, 20) mm, voxel (34, 28, 25), block (4, 3, 3): only
    // blocks within two of it may fold.
    const std::array<int, 3>& n = grid.GetBlockCounts();
    for (size_t i = 0; i < grid.GetMayFold().size(); ++i)
    {
      const int x = int(i % n[0]), y = int(i / n[0] % n[1]), z = int(i / n[0] / n[1]);
      DC_CHECK(!grid.GetMayFold()[i] ||
        std::max({ std::abs(x - 4), std::abs(y - 3), std::abs(z - 3) }) <= 2);
    }
    CheckRadii(grid);
    // No ray is held past early termination where no block may fold.
    DC_CHECK(grid.GetFoldsPossible() == (Count(grid.GetMayFold()) > 0));
  }

  // |u| through a ramp from 30 % to 100 % of its largest value.
  double largest = 0.0;
  for (size_t i = 0; i < field.Values.size(); i += 3)
  {
    largest = std::max(largest,
      double(glm::length(glm::vec3(field.Values[i], field.Values[i + 1], field.Values[i + 2]))));
  }
  vtkNew<vtkPiecewiseFunction> magnitudeOpacity;
  magnitudeOpacity->AddPoint(0.0, 0.0);
  magnitudeOpacity->AddPoint(0.3 * largest, 0.0);
  magnitudeOpacity->AddPoint(largest, 0.5);
  const Table magnitudeTable(magnitudeOpacity, 0.0, largest);
  grid.ComputeFromDisplacement(FocusKind::Magnitude, field.Values.data(), Dimensions);
  grid.Classify(physicalToIndex, 1.0,
    [&magnitudeTable](double low, double high) { return magnitudeTable.CanShow(low, high); });
  int foldBlocks = 0;
  const int magnitudeVisible = CheckConservative(
    grid,
    [&](dvec3 p, double& opacity, bool& folded)
    {
      folded = false;
      opacity = magnitudeTable.Opacity(glm::length(field.Vector(p)));
    },
    foldBlocks);
  std::cout << "magnitude: " << magnitudeVisible << " blocks show, " << Count(grid.GetVisible())
            << " marked\n";
  DC_CHECK(magnitudeVisible > 0 && Count(grid.GetMayFold()) == 0);
  DC_CHECK(2 * Count(grid.GetVisible()) <= int(grid.GetVisible().size()));
  CheckRadii(grid);

  // The Gaussian measure texture: det J - 1, trilinear, growth and folds
  // from the interpolated value as the shader reads them.
  vtkNew<vtkImageData> image;
  image->SetDimensions(Dimensions[0], Dimensions[1], Dimensions[2]);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  vtkNew<vtkFloatArray> vectors;
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(image->GetNumberOfPoints());
  std::copy(field.Values.begin(), field.Values.end(), vectors->GetPointer(0));
  image->GetPointData()->SetVectors(vectors);
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(image);
  measures->SetDerivativeMethodToGaussian();
  measures->ComputeDeterminantOn();
  measures->Update();
  Grid texture{ std::vector<float>(size_t(image->GetNumberOfPoints())), 1 };
  vtkDataArray* determinant =
    measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::DeterminantArrayName());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    texture.Values[i] = float(determinant->GetComponent(i, 0) - 1.0);
  }
  grid.ComputeFromDeterminants([&](vtkIdType i) { return texture.Values[i]; }, Dimensions);
  grid.Classify(physicalToIndex, 1.0, growthCanShow);
  const int textureVisible = CheckConservative(
    grid,
    [&](dvec3 p, double& opacity, bool& folded)
    {
      const double d = texture.Trilinear(0, p);
      folded = deformcast::isFolded(d);
      opacity = growthTable.Opacity(std::abs(deformcast::growthFromDeterminantMinusOne(d)));
    },
    foldBlocks);
  std::cout << "measure texture: " << textureVisible << " blocks show, " << Count(grid.GetVisible())
            << " marked, folds " << foldBlocks << ", marked " << Count(grid.GetMayFold()) << "\n";
  DC_CHECK(textureVisible > 0 && foldBlocks > 0);
  DC_CHECK(2 * Count(grid.GetVisible()) <= int(grid.GetVisible().size()));
  CheckRadii(grid);
  return deformcast_testing::Result();
}
