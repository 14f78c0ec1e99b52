/**
 * @class vtkDeformationBSplineBounds
 * @brief Bounds of an exact linear + B-spline chain's du/dx over boxes of
 * the field grid's voxels, for the skip grid (vtkDeformationSkipGrid's
 * GrowthBSpline focus), rigorous rather than sampled.
 *
 * Where the B-spline is of order 2 or 3 and a box lies wholly where its
 * support is on the grid, the bound is the range of the exact du/dx at the
 * box's voxels (evaluated once per chain and grid, kept per sub-block of
 * vtkDeformationSkipGrid::SubBlockSize voxels), widened by how far du/dx
 * can move in half a voxel: its derivative along each index axis is
 * bounded from the second differences of the coefficients (a spline's
 * second derivative lies within their range, B-spline weights being
 * positive and summing to 1), carried through the linear pieces in
 * absolute values. There det J - 1 is bounded too, as the union over the
 * voxels of its interval over each voxel's du/dx widened by that margin:
 * a fold is excluded where det J stays positive near every voxel, not
 * only where it does over the corners of the sub-block's du/dx box. Elsewhere (order 1, whose du/dx jumps at the knots, or
 * a box the support leaves) it falls back to the first differences:
 * db/dc_a lies between the smallest and largest difference of neighbouring
 * coefficients along a over the box's support, and 0 joins them where the
 * support leaves the grid.
 */
#ifndef vtkDeformationBSplineBounds_h
#define vtkDeformationBSplineBounds_h

#include <array>   // For members
#include <cstddef> // For size_t
#include <vector>  // For members

class vtkDeformationBSplineChain;

class vtkDeformationBSplineBounds
{
public:
  /// The chain's maps, row-major: field voxel index to grid index and to
  /// physical, dc/dx, M_post and M_post M_pre - I.
  struct ChainRows
  {
    double FieldIndexToIndex[3][4];
    double FieldIndexToPhysical[3][4];
    double IndexPerPhysical[3][3];
    double Post[3][3];
    double LinearGradient[3][3];
  };

  /**
   * Recompute for @a chain over a field grid of @a dimensions voxels, with
   * the coefficients as the GPU has them (@a values: xyz per node of a grid
   * of @a size nodes, x fastest).
   */
  void Compute(vtkDeformationBSplineChain* chain, const int dimensions[3], const ChainRows& rows,
    const std::vector<float>& values, const int size[3], int order, bool clamp);

  /**
   * du/dx (row-major, 3 i + j) over the voxels @a low to @a high
   * (inclusive), and det(I + du/dx) - 1 there (infinite where only the
   * coefficients bound it).
   */
  void BoundGradient(const int low[3], const int high[3], double lowest[9], double highest[9],
    double determinantMinusOne[2]) const;

private:
  void CoefficientBound(
    const int low[3], const int high[3], double lowest[9], double highest[9]) const;
  void DifferenceRange(int axis, int component, const int first[3], const int last[3],
    double& lowest, double& highest) const;
  bool InsideSupport(const double fieldIndex[3]) const;
  void SampleVoxels(vtkDeformationBSplineChain* chain);
  /// Widens sub-block @a block's det J - 1 by a voxel's du/dx and its margin.
  void IncludeDeterminant(std::size_t block, const double gradient[3][3]);
  void ComputeMargins();
  /// One sub-block's margins, from the nodes' |second differences| (27 per node).
  void ComputeMargin(long long block, const std::vector<float>& second);
  /// The nodes the supports of the voxels @a low to @a high read, clamped to the grid.
  void SupportNodes(const int low[3], const int high[3], int first[3], int last[3]) const;

  ChainRows Rows = {};
  std::vector<float> Values;
  int Size[3] = { 0, 0, 0 };
  int Order = 3;
  bool Clamp = false;
  int Dimensions[3] = { 0, 0, 0 };
  int SubBlocks[3] = { 0, 0, 0 };
  /// Per sub-block: the lowest and highest exact du/dx at its voxels, and
  /// whether every voxel lies where the support is on the grid.
  std::vector<std::array<float, 18>> Ranges;
  std::vector<unsigned char> Inside;
  /// Per sub-block: how far du/dx can move from a voxel within half a voxel.
  std::vector<std::array<float, 9>> Margins;
  /// Per sub-block: det J - 1 within half a voxel of its voxels.
  std::vector<std::array<double, 2>> Determinants;
  bool SampledBounds = false;
};

#endif
