#include "vtkDeformationSkipGrid.h"

#include "DeformationInterval.h"
#include "DeformationMath.h"
#include "DeformationOpenGL.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkDataArray.h"
#include "vtkDeformationGrowthMeasure.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

using FocusKind = vtkDeformationShaderVariant::FocusKind;
using deformcast::Interval;

namespace
{
// Growth of determinantMinusOne's d above -1, where it increases with d.
double GrowthAbove(double d)
{
  return d < 0.0 ? d : d / (1.0 + d);
}

// The range of |v| for v in [low, high].
void AbsoluteRange(double low, double high, double& absLow, double& absHigh)
{
  absHigh = std::max(std::abs(low), std::abs(high));
  absLow = low <= 0.0 && high >= 0.0 ? 0.0 : std::min(std::abs(low), std::abs(high));
}

/**
 * The range of |g| over det J - 1 in @a d, for du/dx whose entries are at
 * most @a largest in size: false where det J may be 0 or less (or not
 * finite), which only a fold flag shows.
 */
bool GrowthRange(Interval d, double largest, double& low, double& high)
{
  // Float round-off on the GPU, far beyond its size.
  const double slack = 1e-4 * (largest + largest * largest + largest * largest * largest) + 1e-7;
  d = { d.Low - slack, d.High + slack };
  if (!(d.Low > -1.0) || !std::isfinite(d.High))
  {
    return false;
  }
  AbsoluteRange(GrowthAbove(d.Low), GrowthAbove(d.High), low, high);
  return true;
}

/// The largest |entry| over du/dx in the nine intervals @a m.
double LargestEntry(const Interval m[3][3])
{
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    for (int j = 0; j < 3; ++j)
    {
      largest = std::max({ largest, std::abs(m[c][j].Low), std::abs(m[c][j].High) });
    }
  }
  return largest;
}

/// GrowthRange over du/dx in the nine intervals @a m.
bool GrowthRange(const Interval m[3][3], double& low, double& high)
{
  return GrowthRange(deformcast::DeterminantMinusOne(m), LargestEntry(m), low, high);
}

/// The growth range of live central differences whose nine forward
/// differences (component c along index axis k at 3 k + c) lie in
/// @a differences, through the physical-to-index map; false where it has
/// no bound.
template <typename Ranges>
bool CentralDifferenceGrowthRange(
  const Ranges& differences, const float physicalToIndex[9], double& low, double& high)
{
  Interval m[3][3];
  // M = A P: entry (c, j) = sum over k of dU_c/di_k di_k/dx_j.
  for (int c = 0; c < 3; ++c)
  {
    for (int j = 0; j < 3; ++j)
    {
      Interval sum = { 0.0, 0.0 };
      for (int k = 0; k < 3; ++k)
      {
        const auto& d = differences[3 * k + c];
        // No difference along an axis (one voxel thick): none in the shader either.
        const Interval difference =
          d.Low <= d.High ? Interval{ d.Low, d.High } : Interval{ 0.0, 0.0 };
        sum = sum + Scaled(difference, physicalToIndex[3 * j + k]);
      }
      m[c][j] = sum;
    }
  }
  return GrowthRange(m, low, high);
}

/**
 * The range of |g| over the positions of block @a block of a field of
 * @a dimensions, from bounds of du/dx over pieces of it (a fold's
 * determinant is bounded far tighter over small boxes than over their
 * union): false where det J may be 0 or less in any piece.
 */
bool GrowthRangeOfBlock(const vtkDeformationSkipGrid::GradientBound& bound,
  const std::array<int, 3>& dimensions, const int block[3], double& low, double& high)
{
  constexpr int size = vtkDeformationSkipGrid::BlockSize;
  constexpr int piece = vtkDeformationSkipGrid::SubBlockSize;
  low = HUGE_VAL;
  high = 0.0;
  int first[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    first[axis] = block[axis] * size;
  }
  for (int pz = 0; pz < size / piece; ++pz)
    for (int py = 0; py < size / piece; ++py)
      for (int px = 0; px < size / piece; ++px)
      {
        // Positions in the piece and up to a voxel beyond it, inside the field.
        const int offset[3] = { px * piece, py * piece, pz * piece };
        int from[3], to[3];
        for (int axis = 0; axis < 3; ++axis)
        {
          from[axis] = std::max(first[axis] + offset[axis] - 1, 0);
          to[axis] = std::min(first[axis] + offset[axis] + piece, dimensions[axis] - 1);
        }
        if (from[0] > to[0] || from[1] > to[1] || from[2] > to[2])
        {
          continue;
        }
        double lowest[9], highest[9], determinant[2];
        bound(from, to, lowest, highest, determinant);
        Interval m[3][3];
        for (int i = 0; i < 9; ++i)
        {
          m[i / 3][i % 3] = { lowest[i], highest[i] };
        }
        // Both bound det J - 1 there: the tighter of the two, each side.
        const Interval fromEntries = deformcast::DeterminantMinusOne(m);
        const Interval d = { std::max(fromEntries.Low, determinant[0]),
          std::min(fromEntries.High, determinant[1]) };
        double pieceLow, pieceHigh;
        if (!GrowthRange(d, LargestEntry(m), pieceLow, pieceHigh))
        {
          return false;
        }
        low = std::min(low, pieceLow);
        high = std::max(high, pieceHigh);
      }
  low = std::min(low, high);
  return true;
}

void Include(float value, float& low, float& high)
{
  low = std::min(low, value);
  high = std::max(high, value);
}

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

vtkDeformationSkipGrid::vtkDeformationSkipGrid() = default;
vtkDeformationSkipGrid::~vtkDeformationSkipGrid() = default;

std::array<int, 3> vtkDeformationSkipGrid::BlockCounts(const int dimensions[3])
{
  std::array<int, 3> blocks;
  for (int axis = 0; axis < 3; ++axis)
  {
    blocks[axis] = (std::max(dimensions[axis], 1) + BlockSize - 1) / BlockSize;
  }
  return blocks;
}

void vtkDeformationSkipGrid::StartVoxelPass(FocusKind kind, const int dimensions[3])
{
  this->Kind = kind;
  std::copy(dimensions, dimensions + 3, this->Dimensions.begin());
  this->Blocks = BlockCounts(dimensions);
  for (int axis = 0; axis < 3; ++axis)
  {
    this->SubBlocks[axis] = (std::max(dimensions[axis], 1) + SubBlockSize - 1) / SubBlockSize;
  }
  this->Ranges.assign(
    size_t(this->SubBlocks[0]) * this->SubBlocks[1] * this->SubBlocks[2], BlockRanges());
}

void vtkDeformationSkipGrid::ComputeFromDisplacement(
  FocusKind kind, const float* displacement, const int dimensions[3])
{
  const auto start = std::chrono::steady_clock::now();
  this->StartVoxelPass(kind, dimensions);
  const int nx = dimensions[0], ny = dimensions[1], nz = dimensions[2];
  const vtkIdType strides[3] = { 3, 3 * vtkIdType(nx), 3 * vtkIdType(nx) * ny };
  // One slab of sub-blocks per task: no two tasks touch the same ranges.
  vtkSMPTools::For(0, this->SubBlocks[2],
    [&](int firstSlab, int endSlab)
    {
      for (int z = firstSlab * SubBlockSize; z < std::min(endSlab * SubBlockSize, nz); ++z)
      {
        for (int y = 0; y < ny; ++y)
        {
          BlockRanges* row =
            &this->Ranges[(size_t(z / SubBlockSize) * this->SubBlocks[1] + y / SubBlockSize) *
              this->SubBlocks[0]];
          const float* u = displacement + strides[2] * z + strides[1] * y;
          for (int x = 0; x < nx; ++x, u += 3)
          {
            BlockRanges& block = row[x / SubBlockSize];
            if (!(std::isfinite(u[0]) && std::isfinite(u[1]) && std::isfinite(u[2])))
            {
              block.Flagged = true;
              continue;
            }
            if (kind == FocusKind::Magnitude)
            {
              for (int c = 0; c < 3; ++c)
              {
                Include(u[c], block.Components[c].Low, block.Components[c].High);
              }
              const float magnitude = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
              Include(magnitude, block.Measure.Low, block.Measure.High);
              continue;
            }
            // Forward differences to the next voxel along each axis; a
            // non-finite neighbour has flagged its own sub-block, which every
            // position reading this pair also reaches.
            const int position[3] = { x, y, z };
            for (int k = 0; k < 3; ++k)
            {
              if (position[k] + 1 < dimensions[k])
              {
                const float* next = u + strides[k];
                for (int c = 0; c < 3; ++c)
                {
                  Range& range = block.Differences[3 * k + c];
                  Include(next[c] - u[c], range.Low, range.High);
                }
              }
            }
          }
        }
      }
    });
  ++this->VoxelPasses;
  this->VoxelPassSeconds = Seconds(start);
}

void vtkDeformationSkipGrid::ComputeFromDeterminants(
  const std::function<float(vtkIdType)>& determinantMinusOne, const int dimensions[3])
{
  const auto start = std::chrono::steady_clock::now();
  this->StartVoxelPass(FocusKind::GrowthMeasureTexture, dimensions);
  const int nx = dimensions[0], ny = dimensions[1], nz = dimensions[2];
  vtkSMPTools::For(0, this->SubBlocks[2],
    [&](int firstSlab, int endSlab)
    {
      for (int z = firstSlab * SubBlockSize; z < std::min(endSlab * SubBlockSize, nz); ++z)
      {
        for (int y = 0; y < ny; ++y)
        {
          BlockRanges* row =
            &this->Ranges[(size_t(z / SubBlockSize) * this->SubBlocks[1] + y / SubBlockSize) *
              this->SubBlocks[0]];
          vtkIdType i = (vtkIdType(z) * ny + y) * nx;
          for (int x = 0; x < nx; ++x, ++i)
          {
            BlockRanges& block = row[x / SubBlockSize];
            // The shader interpolates d and folds where it is not above -1:
            // only a voxel there (or NaN) can make one. Elsewhere growth is
            // monotone in d, so the voxels' growths bound the interpolated one.
            const float d = determinantMinusOne(i);
            if (!(d > -1.0f))
            {
              block.Flagged = true;
              continue;
            }
            Include(
              deformcast::growthFromDeterminantMinusOne(d), block.Measure.Low, block.Measure.High);
          }
        }
      }
    });
  ++this->VoxelPasses;
  this->VoxelPassSeconds = Seconds(start);
}

vtkDeformationSkipGrid::BlockRanges vtkDeformationSkipGrid::Reached(
  const int block[3], int reach) const
{
  int first[3], last[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    first[axis] = std::max((block[axis] * BlockSize - reach) / SubBlockSize, 0);
    last[axis] =
      std::min(((block[axis] + 1) * BlockSize + reach) / SubBlockSize, this->SubBlocks[axis] - 1);
  }
  BlockRanges merged;
  auto merge = [](Range& into, const Range& from)
  {
    into.Low = std::min(into.Low, from.Low);
    into.High = std::max(into.High, from.High);
  };
  for (int z = first[2]; z <= last[2]; ++z)
  {
    for (int y = first[1]; y <= last[1]; ++y)
    {
      for (int x = first[0]; x <= last[0]; ++x)
      {
        const BlockRanges& sub =
          this->Ranges[(size_t(z) * this->SubBlocks[1] + y) * this->SubBlocks[0] + x];
        for (int i = 0; i < 9; ++i)
        {
          merge(merged.Differences[i], sub.Differences[i]);
        }
        for (int c = 0; c < 3; ++c)
        {
          merge(merged.Components[c], sub.Components[c]);
        }
        merge(merged.Measure, sub.Measure);
        merged.Flagged = merged.Flagged || sub.Flagged;
      }
    }
  }
  return merged;
}

void vtkDeformationSkipGrid::Classify(
  const float physicalToIndex[9], double scale, const OpacityTest& canShow)
{
  const auto start = std::chrono::steady_clock::now();
  // Positions in a block, and up to a voxel beyond it (round-off in the
  // shader's block of a position), read one voxel further for
  // interpolation; the central differences' stencil reaches ceil(h) more,
  // their forward differences then start one voxel before the last read.
  const int reach =
    this->Kind == FocusKind::GrowthCentralDifferences ? static_cast<int>(std::ceil(scale)) + 1 : 1;
  const size_t count = size_t(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  this->Visible.assign(count, 0);
  this->MayFold.assign(count, 0);
  const unsigned char* digitalFolds =
    this->DigitalFoldBlocks && this->DigitalFoldBlocks->size() == count
    ? this->DigitalFoldBlocks->data()
    : nullptr;
  // A mask of another size (a grid changed under it) hides nothing.
  const bool scalarShown = this->ScalarVisibleBlocks != nullptr;
  const unsigned char* scalarVisible = scalarShown && this->ScalarVisibleBlocks->size() == count
    ? this->ScalarVisibleBlocks->data()
    : nullptr;
  const unsigned char* maskOpen = this->MaskOpenBlocks && this->MaskOpenBlocks->size() == count
    ? this->MaskOpenBlocks->data()
    : nullptr;
  vtkSMPTools::For(0, this->Blocks[2],
    [&](int firstBz, int endBz)
    {
      for (int bz = firstBz; bz < endBz; ++bz)
      {
        for (int by = 0; by < this->Blocks[1]; ++by)
        {
          for (int bx = 0; bx < this->Blocks[0]; ++bx)
          {
            const size_t index = (size_t(bz) * this->Blocks[1] + by) * this->Blocks[0] + bx;
            const int position[3] = { bx, by, bz };
            double low = 0.0, high = 0.0;
            bool flagged = !this->FocusRange(position, reach, physicalToIndex, low, high);
            flagged = flagged || (digitalFolds && digitalFolds[index]);
            // Where VTK's binary mask skips every sample, folds too.
            const bool open = !maskOpen || maskOpen[index];
            this->MayFold[index] = open && flagged ? 1 : 0;
            const bool scalar = scalarShown && (!scalarVisible || scalarVisible[index]);
            this->Visible[index] = open && (flagged || scalar || canShow(low, high)) ? 1 : 0;
          }
        }
      }
    });
  this->StoreRadii();
  ++this->Classifications;
  this->ClassifySeconds = Seconds(start);
}

bool vtkDeformationSkipGrid::FocusRange(
  const int position[3], int reach, const float physicalToIndex[9], double& low, double& high) const
{
  using FocusKind = vtkDeformationShaderVariant::FocusKind;
  const BlockRanges block = this->Reached(position, reach);
  low = high = 0.0;
  if (this->Kind == FocusKind::GrowthCentralDifferences)
  {
    return CentralDifferenceGrowthRange(block.Differences, physicalToIndex, low, high) &&
      !block.Flagged;
  }
  if (this->Kind == FocusKind::GrowthBSpline)
  {
    return GrowthRangeOfBlock(this->BoundOfGradient, this->Dimensions, position, low, high) &&
      !block.Flagged;
  }
  if (!(block.Measure.Low <= block.Measure.High))
  {
    // Every voxel was flagged (or none read): nothing to bound.
    return false;
  }
  if (this->Kind == FocusKind::Magnitude)
  {
    // |u| of a convex combination: at most the largest |u|, at least the
    // distance of the components' box from 0.
    double nearest = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const Range& range = block.Components[c];
      const double gap = std::max({ 0.0, double(range.Low), -double(range.High) });
      nearest += gap * gap;
    }
    low = std::sqrt(nearest);
    high = block.Measure.High;
  }
  else
  {
    AbsoluteRange(block.Measure.Low, block.Measure.High, low, high);
  }
  const double slack = 1e-4 * high + 1e-7;
  low = std::max(low - slack, 0.0);
  high += slack;
  return !block.Flagged;
}

void vtkDeformationSkipGrid::StoreRadii()
{
  const size_t count = this->Visible.size();
  const std::vector<float> all = EmptyRadii(this->Visible, this->Blocks);
  const std::vector<float> folds = EmptyRadii(this->MayFold, this->Blocks);
  this->FoldsPossible =
    std::find(this->MayFold.begin(), this->MayFold.end(), 1) != this->MayFold.end();
  this->Radii.resize(2 * count);
  for (size_t i = 0; i < count; ++i)
  {
    this->Radii[2 * i] = all[i];
    this->Radii[2 * i + 1] = folds[i];
  }
}

std::vector<float> vtkDeformationSkipGrid::EmptyRadii(
  const std::vector<unsigned char>& visible, const std::array<int, 3>& blocks)
{
  // Chessboard distance to the nearest visible block: two raster passes,
  // each taking the minimum over the 13 neighbours already passed, are
  // exact for this metric (Rosenfeld and Pfaltz); without any visible
  // block, as far as the grid reaches.
  const float unreached = static_cast<float>(std::max({ blocks[0], blocks[1], blocks[2] }) + 1);
  std::vector<float> radii(visible.size());
  for (size_t i = 0; i < visible.size(); ++i)
  {
    radii[i] = visible[i] ? 0.0f : unreached;
  }
  auto pass = [&](int direction)
  {
    const int n = static_cast<int>(radii.size());
    for (int step = 0; step < n; ++step)
    {
      const int i = direction > 0 ? step : n - 1 - step;
      const int x = i % blocks[0], y = i / blocks[0] % blocks[1], z = i / blocks[0] / blocks[1];
      float& radius = radii[i];
      for (int dz = -1; dz <= 1; ++dz)
      {
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            // Neighbours before this block in the pass's order.
            const int order = (dz * 3 + dy) * 3 + dx;
            const int nx = x + dx, ny = y + dy, nz = z + dz;
            if (order * direction >= 0 || nx < 0 || ny < 0 || nz < 0 || nx >= blocks[0] ||
              ny >= blocks[1] || nz >= blocks[2])
            {
              continue;
            }
            radius = std::min(radius, radii[(size_t(nz) * blocks[1] + ny) * blocks[0] + nx] + 1.0f);
          }
        }
      }
    }
  };
  pass(1);
  pass(-1);
  return radii;
}

void vtkDeformationSkipGrid::SetDigitalFoldBlocks(
  const std::vector<unsigned char>* blocks, int version)
{
  this->DigitalFoldBlocks = blocks;
  this->DigitalFoldVersion = blocks ? version : -1;
}

void vtkDeformationSkipGrid::SetScalarVisibleBlocks(
  const std::vector<unsigned char>* blocks, const std::vector<unsigned char>* maskOpen, int version)
{
  this->ScalarVisibleBlocks = blocks;
  this->MaskOpenBlocks = maskOpen;
  this->ScalarVisibleVersion = blocks || maskOpen ? version : -1;
}

bool vtkDeformationSkipGrid::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkImageData* field, vtkDataArray* displacement,
  const vtkDeformationGrowthMeasure& measures, int measureVersion, const float physicalToIndex[9],
  double scale, const OpacityTest& canShow, int opacityVersion)
{
  if (!variant.Skipping && !variant.FoldFlag)
  {
    return true;
  }
  const bool fieldCurrent = field == this->BuiltField && field->GetMTime() <= this->VoxelPassTime &&
    displacement->GetMTime() <= this->VoxelPassTime && variant.Focus == this->BuiltKind &&
    ((variant.Focus != FocusKind::GrowthMeasureTexture &&
       variant.Focus != FocusKind::GrowthBSpline) ||
      measureVersion == this->BuiltMeasureVersion);
  if (!fieldCurrent)
  {
    int dimensions[3];
    field->GetDimensions(dimensions);
    if (variant.Focus == FocusKind::GrowthMeasureTexture)
    {
      this->ComputeFromDeterminants(
        [&measures](vtkIdType i) { return measures.GetDeterminantMinusOne(i); }, dimensions);
    }
    else
    {
      using FloatArray = vtkAOSDataArrayTemplate<float>;
      vtkSmartPointer<FloatArray> values = FloatArray::FastDownCast(displacement);
      if (!values)
      {
        values = vtkSmartPointer<FloatArray>::New();
        values->DeepCopy(displacement);
      }
      this->ComputeFromDisplacement(variant.Focus, values->GetPointer(0), dimensions);
    }
    this->BuiltField = field;
    this->BuiltKind = variant.Focus;
    this->BuiltMeasureVersion = measureVersion;
    this->VoxelPassTime.Modified();
    this->BuiltOpacityVersion = -1;
  }
  if (!fieldCurrent || scale != this->BuiltScale || opacityVersion != this->BuiltOpacityVersion ||
    this->DigitalFoldVersion != this->BuiltDigitalFoldVersion ||
    this->ScalarVisibleVersion != this->BuiltScalarVisibleVersion)
  {
    this->Classify(physicalToIndex, scale, canShow);
    this->BuiltScale = scale;
    this->BuiltOpacityVersion = opacityVersion;
    this->BuiltDigitalFoldVersion = this->DigitalFoldVersion;
    this->BuiltScalarVisibleVersion = this->ScalarVisibleVersion;
    this->Uploaded = false;
  }
  if (!this->Uploaded || !this->Texture.IsCurrent(window))
  {
    const int size[3] = { this->Blocks[0], this->Blocks[1], this->Blocks[2] };
    this->Uploaded = this->Texture.Create(window, GL_RG32F, size, 2, this->Radii.data());
  }
  return this->Uploaded;
}

void vtkDeformationSkipGrid::Bind(
  vtkShaderProgram* program, const vtkDeformationShaderVariant& variant)
{
  if (!variant.Skipping && !variant.FoldFlag)
  {
    return;
  }
  this->Texture.Bind(program, "dc_skipGrid");
  program->SetUniformf("dc_skipBlockSize", static_cast<float>(BlockSize));
}

void vtkDeformationSkipGrid::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationSkipGrid::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->Uploaded = false;
}
