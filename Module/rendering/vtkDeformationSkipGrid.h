/**
 * @class vtkDeformationSkipGrid
 * @brief Empty-space skipping for the focus (empty_space_skipping.glsl): a
 * coarse grid of blocks of BlockSize^3 field voxels, each holding how far,
 * in blocks, the space around it is certainly empty, so that rays jump
 * over it by whole steps.
 *
 * A block is empty when no sample position in it can show anything: the
 * focus measure's range there (|g| or |u|), bounded from the voxels the
 * shader can read at those positions, meets only zeros of the opacity
 * table, and no fold (or non-finite value) can occur there. The bounds are
 * conservative, not sampled:
 * - the trilinear reads of a position in a block stay within the block
 *   grown by one voxel, and a convex combination of voxel values stays in
 *   their range (|u| in the magnitude focus, growth and fold mask of the
 *   measure texture);
 * - a live central difference at scale h over [x1, x2] of a piecewise
 *   linear u is an average of its one-voxel forward differences there, so
 *   each entry of the displacement gradient lies in the range of those
 *   differences over the block grown by ceil(h) + 1 voxels; interval
 *   arithmetic carries the nine ranges through the physical-to-index map
 *   and det(I + A) - 1 to a range of growth (widened for float round-off).
 * Each block keeps two radii, R for anything visible and one for folds
 * alone (what a saturated ray still gathers, fold_evidence.glsl): every
 * block within chessboard distance R - 1 is empty, 0 where the block itself
 * may show something. The grid covers the field; outside it the focus has
 * nothing to show. Where VTK also draws the scalar, a block is visible too
 * where the scalar may show (SetScalarVisibleBlocks); where VTK's binary
 * mask is zero over a block's reach, nothing there is.
 *
 * The voxel pass (ranges per block) runs when the field or the measure
 * texture changes; a change of h, of the opacity function or of the fold
 * flag only re-dilates and re-classifies the blocks.
 */
#ifndef vtkDeformationSkipGrid_h
#define vtkDeformationSkipGrid_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTexture.h"       // For members
#include "vtkTimeStamp.h"                // For members
#include "vtkType.h"                     // For vtkIdType

#include <array>      // For members
#include <functional> // For the opacity test and the measure texture
#include <vector>     // For members

class vtkDataArray;
class vtkDeformationGrowthMeasure;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationSkipGrid
{
public:
  static constexpr int BlockSize = 8;
  /// The voxel pass keeps ranges per sub-block, so that a block's reach
  /// (the block grown by the voxels its positions read) costs at most
  /// SubBlockSize - 1 voxels of over-estimate per side.
  static constexpr int SubBlockSize = 4;

  /// Whether the opacity table can be non-zero anywhere on [low, high].
  using OpacityTest = std::function<bool(double low, double high)>;

  /**
   * Bounds of du/dx (row-major, 3 i + j) and of det(I + du/dx) - 1 over the
   * field's voxels low to high (index, inclusive): what the exact B-spline
   * focus reads there (vtkDeformationBSplineTexture::BoundGradient).
   */
  using GradientBound = std::function<void(const int low[3], const int high[3], double lowest[9],
    double highest[9], double determinantMinusOne[2])>;

  vtkDeformationSkipGrid();
  ~vtkDeformationSkipGrid();

  /// The exact focus's bounds (GrowthBSpline), set before Prepare.
  void SetGradientBound(const GradientBound& bound) { this->BoundOfGradient = bound; }

  ///@{
  /**
   * The voxel pass: ranges per block of what the focus @a kind reads.
   * @a displacement: xyz floats, x fastest, on a grid of @a dimensions;
   * @a determinantMinusOne: the measure texture's det J - 1 per voxel.
   */
  void ComputeFromDisplacement(vtkDeformationShaderVariant::FocusKind kind,
    const float* displacement, const int dimensions[3]);
  void ComputeFromDeterminants(
    const std::function<float(vtkIdType)>& determinantMinusOne, const int dimensions[3]);
  ///@}

  /**
   * Classify the blocks and compute both radii. @a physicalToIndex (column
   * major, the shader's dc_physicalToIndex) and @a scale (h) serve the
   * central-difference focus only.
   */
  void Classify(const float physicalToIndex[9], double scale, const OpacityTest& canShow);

  ///@{
  /// Results, for the shader and for tests.
  const std::array<int, 3>& GetBlockCounts() const { return this->Blocks; }
  /// Per block, x fastest: may anything show there / may a fold.
  const std::vector<unsigned char>& GetVisible() const { return this->Visible; }
  const std::vector<unsigned char>& GetMayFold() const { return this->MayFold; }
  /// Whether any block may fold: where none can, a saturated ray has no
  /// fold evidence to gather and ends as VTK ends it.
  bool GetFoldsPossible() const { return this->FoldsPossible; }
  /// Per block two floats: the empty radius for anything, for folds alone.
  const std::vector<float>& GetRadii() const { return this->Radii; }
  ///@}

  /**
   * Blocks that must count as folded whatever the focus's own bounds say:
   * where the digital criterion (vtkDeformationDigitalFolds) marks them,
   * per block, x fastest; null for none. @a version changes with them.
   */
  void SetDigitalFoldBlocks(const std::vector<unsigned char>* blocks, int version);

  /**
   * Blocks where VTK's own rendering of the scalar may show
   * (vtkDeformationScalarVisibility), which rays must not skip; null where
   * the scalar is not drawn. Blocks where VTK's binary mask skips every
   * sample (@a maskOpen 0) are empty whatever else may show; null where
   * there is no such mask. @a version changes with them.
   */
  void SetScalarVisibleBlocks(const std::vector<unsigned char>* blocks,
    const std::vector<unsigned char>* maskOpen, int version);
  /// The grid's blocks over a field of @a dimensions.
  static std::array<int, 3> BlockCounts(const int dimensions[3]);

  /**
   * Rebuild what the frame's state makes stale and upload it, when the
   * variant skips or flags folds (held rays skip by the fold radius in
   * every variant, contours included). @a measures: the measure texture
   * (texture focus), @a measureVersion changes whenever it is recomputed
   * (or, for the B-spline focus, whenever its chain changes).
   */
  bool Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkImageData* field, vtkDataArray* displacement, const vtkDeformationGrowthMeasure& measures,
    int measureVersion, const float physicalToIndex[9], double scale, const OpacityTest& canShow,
    int opacityVersion);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant);
  void Unbind();
  void ReleaseGraphicsResources();

  ///@{
  /// Voxel passes and classifications so far, and the seconds the last took.
  int GetNumberOfVoxelPasses() const { return this->VoxelPasses; }
  int GetNumberOfClassifications() const { return this->Classifications; }
  double GetLastVoxelPassSeconds() const { return this->VoxelPassSeconds; }
  double GetLastClassifySeconds() const { return this->ClassifySeconds; }
  ///@}

private:
  /// A closed range, empty while low > high.
  struct Range
  {
    float Low = 1.0f;
    float High = -1.0f;
  };
  /// What the voxels of one block give: ranges of nine forward differences
  /// (component c along axis k at 3 k + c), of u's components, of |u| or of
  /// growth (in Measure), and whether any value there is non-finite or folded.
  struct BlockRanges
  {
    std::array<Range, 9> Differences;
    std::array<Range, 3> Components;
    Range Measure;
    bool Flagged = false;
  };

  void StartVoxelPass(vtkDeformationShaderVariant::FocusKind kind, const int dimensions[3]);
  /// The ranges over the voxels [b B - reach, (b + 1) B + reach] per axis.
  BlockRanges Reached(const int block[3], int reach) const;
  static std::vector<float> EmptyRadii(
    const std::vector<unsigned char>& visible, const std::array<int, 3>& blocks);
  /// The focus measure's range over block @a position's reach, as the
  /// focus kind reads it; false where a fold, a non-finite value or no
  /// bound is possible there.
  bool FocusRange(const int position[3], int reach, const float physicalToIndex[9], double& low,
    double& high) const;
  /// The radii of Visible and MayFold, for the shader.
  void StoreRadii();

  vtkDeformationShaderVariant::FocusKind Kind =
    vtkDeformationShaderVariant::FocusKind::GrowthCentralDifferences;
  std::array<int, 3> Dimensions = { 0, 0, 0 };
  std::array<int, 3> Blocks = { 0, 0, 0 };
  std::array<int, 3> SubBlocks = { 0, 0, 0 };
  /// Per sub-block.
  std::vector<BlockRanges> Ranges;
  std::vector<unsigned char> Visible;
  std::vector<unsigned char> MayFold;
  bool FoldsPossible = true;
  std::vector<float> Radii;

  vtkDeformationTexture Texture;
  // What the current grid was built from.
  vtkImageData* BuiltField = nullptr;
  vtkTimeStamp VoxelPassTime;
  vtkDeformationShaderVariant::FocusKind BuiltKind = Kind;
  int BuiltMeasureVersion = -1;
  double BuiltScale = -1.0;
  int BuiltOpacityVersion = -1;
  const std::vector<unsigned char>* DigitalFoldBlocks = nullptr;
  int DigitalFoldVersion = -1;
  int BuiltDigitalFoldVersion = -1;
  const std::vector<unsigned char>* ScalarVisibleBlocks = nullptr;
  const std::vector<unsigned char>* MaskOpenBlocks = nullptr;
  int ScalarVisibleVersion = -1;
  int BuiltScalarVisibleVersion = -1;
  bool Uploaded = false;
  GradientBound BoundOfGradient;

  int VoxelPasses = 0;
  int Classifications = 0;
  double VoxelPassSeconds = 0.0;
  double ClassifySeconds = 0.0;
};

#endif
