/**
 * @class vtkDeformationScalarVisibility
 * @brief Per block of the skip grid (vtkDeformationSkipGrid), whether VTK's
 * own rendering of the scalar (ScalarTransferFunction) may show anything
 * there, so that rays skip the blocks where neither the focus nor the
 * scalar can.
 *
 * A block's sample positions (its field voxels, grown by one for the
 * shader's round-off) are mapped onto the scalar's grid (the ray coverage's
 * output, the volume VTK samples); the trilinear reads there stay within
 * the bounding box of those positions grown to whole voxels and clamped to
 * the grid (VTK's clamp to edge), and a convex combination of voxel values
 * stays in their range. The block is hidden when VTK's scalar opacity
 * function is zero over that range, widened by two thousandths of its width on
 * each side for VTK's own opacity table, which interpolates between its
 * entries. Where that cannot be bounded (no values, cell data, several
 * components, a 2D transfer function, a label map mask, a non-finite value)
 * every block counts as visible.
 *
 * With VTK's binary mask (on the scalar's grid), a block whose reach holds
 * only zeros of the mask is closed: VTK skips every sample there, the
 * focus's and its folds' too, so that nothing at all can show.
 */
#ifndef vtkDeformationScalarVisibility_h
#define vtkDeformationScalarVisibility_h

#include "vtkType.h" // For vtkMTimeType

#include <array>  // For members
#include <vector> // For members

class vtkDataArray;
class vtkImageData;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class vtkDeformationScalarVisibility
{
public:
  /**
   * Recompute the mask for blocks of @a blocks over @a field when the
   * field's grid, the scalar, its values or the volume property changed
   * since the last time. @a binaryMask: VTK's binary mask, or null.
   * @a boundable: false where the mapper knows of something the visibility
   * cannot bound (a label map mask).
   */
  void Prepare(vtkImageData* field, const std::array<int, 3>& blocks, vtkImageData* scalar,
    vtkDataArray* scalars, bool cellScalars, vtkVolumeProperty* property, vtkImageData* binaryMask,
    bool boundable);

  /// Per block, x fastest: may the scalar show there.
  const std::vector<unsigned char>& GetVisibleBlocks() const { return this->Visible; }
  /// Per block, x fastest: may the binary mask let a sample through there
  /// (all 1 without one).
  const std::vector<unsigned char>& GetMaskOpenBlocks() const { return this->MaskOpen; }
  /// Changes whenever the mask is recomputed.
  int GetNumberOfComputations() const { return this->Computations; }
  double GetComputeSeconds() const { return this->ComputeSeconds; }

private:
  void ComputeMaskOpen(vtkImageData* field, const std::array<int, 3>& blocks, vtkImageData* scalar,
    vtkDataArray* maskValues);
  void ComputeVisible(vtkImageData* field, const std::array<int, 3>& blocks, vtkImageData* scalar,
    vtkDataArray* scalars, vtkPiecewiseFunction* opacity);

  std::vector<unsigned char> Visible;
  std::vector<unsigned char> MaskOpen;
  std::array<int, 3> Blocks = { 0, 0, 0 };
  vtkImageData* ComputedField = nullptr;
  vtkImageData* ComputedScalar = nullptr;
  vtkDataArray* ComputedScalars = nullptr;
  vtkVolumeProperty* ComputedProperty = nullptr;
  vtkImageData* ComputedMask = nullptr;
  vtkMTimeType ComputedTime = 0;
  bool ComputedBoundable = false;
  int Computations = 0;
  double ComputeSeconds = 0.0;
};

#endif
