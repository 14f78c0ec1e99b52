/**
 * @class vtkDeformationDigitalFolds
 * @brief The digital fold criterion on the GPU (fold_criterion_digital.glsl):
 * the voxels that any of Liu et al.'s ten finite-difference stencils folds
 * (DeformationDigitalJacobians.h), computed on the CPU once per field and
 * uploaded as a one-channel half-float mask (1 folded, 0 not) that the
 * shader reads with linear filtering, a position being folded where the
 * mask reads at least 1/2: the voxels' own cells, as the measures' FoldMask
 * marks them.
 *
 * For the skip grid and the early-termination hold it also marks the
 * blocks of vtkDeformationSkipGrid whose positions can read a folded voxel,
 * so that no ray skips one and a saturated ray is held where one lies
 * behind it.
 */
#ifndef vtkDeformationDigitalFolds_h
#define vtkDeformationDigitalFolds_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTexture.h"       // For members
#include "vtkTimeStamp.h"                // For members
#include "vtkType.h"                     // For vtkIdType

#include <cstdint> // For half floats
#include <vector>  // For members

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationDigitalFolds
{
public:
  vtkDeformationDigitalFolds();
  ~vtkDeformationDigitalFolds();

  /// Compute the mask where the field changed, and upload it, when the
  /// variant draws digital folds. False when the GPU refuses the texture.
  bool Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkImageData* field, vtkDataArray* displacement);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant);
  void Unbind();
  void ReleaseGraphicsResources();

  /// Per skip-grid block (x fastest): whether a position in it can read a
  /// folded voxel. Empty until a mask is computed.
  const std::vector<unsigned char>& GetFoldedBlocks() const { return this->FoldedBlocks; }
  /// Changes whenever the mask is recomputed.
  int GetNumberOfComputations() const { return this->Computations; }
  /// Folded voxels in the last mask.
  vtkIdType GetNumberOfFoldedVoxels() const { return this->FoldedVoxels; }

  /// GPU bytes the mask holds now, and would hold for @a field.
  vtkIdType GetTextureBytes() const { return this->Texture.GetBytes(); }
  static vtkIdType TextureBytes(const vtkDeformationShaderVariant& variant, vtkImageData* field);

private:
  void Compute(vtkImageData* field, vtkDataArray* displacement);

  std::vector<unsigned char> FoldedBlocks;
  std::vector<std::uint16_t> Mask;
  vtkIdType FoldedVoxels = 0;
  vtkDeformationTexture Texture;
  vtkImageData* BuiltField = nullptr;
  vtkTimeStamp BuiltTime;
  int Computations = 0;
  bool Uploaded = false;
};

#endif
