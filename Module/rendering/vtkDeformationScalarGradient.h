/**
 * @class vtkDeformationScalarGradient
 * @brief The contours' scalar and its gradient in one texture
 * (vtkDeformationVolumeProperty's ScalarGradientStorage,
 * scalar_gradient_texture.glsl): R the scalar normalised to the context's
 * range as sampleScalar() normalises it, GBA grad s in physical
 * coordinates by the rule of scalar_gradient.glsl at the voxels
 * (deformcast::scalarGradient), in half floats on the scalar's own grid, so
 * that its texture coordinates are VTK's. Computed once per scalar and
 * context range, in one vtkSMPTools pass.
 */
#ifndef vtkDeformationScalarGradient_h
#define vtkDeformationScalarGradient_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTexture.h"       // For members
#include "vtkTimeStamp.h"                // For members
#include "vtkType.h"                     // For vtkIdType

#include <array>   // For members
#include <cstdint> // For half floats
#include <string>  // For errors
#include <vector>  // For members

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationScalarGradient
{
public:
  vtkDeformationScalarGradient();
  ~vtkDeformationScalarGradient();

  /// Why the texture cannot serve @a scalars on @a scalar's grid (cell
  /// data, no values), or empty.
  static std::string DescribeUnservable(
    vtkImageData* scalar, vtkDataArray* scalars, bool cellScalars);
  /// GPU bytes the texture would hold for @a scalar in @a variant.
  static vtkIdType TextureBytes(const vtkDeformationShaderVariant& variant, vtkImageData* scalar);

  /**
   * Compute and upload the texture if the variant reads it: the first
   * component of @a scalars, normalised from its finite range (VTK's) and
   * then by @a renormalisation (scale, offset; sampleScalar's).
   */
  bool Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkImageData* scalar, vtkDataArray* scalars, const double renormalisation[2],
    std::string& error);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfComputations() const { return this->Computations; }
  vtkIdType GetTextureBytes() const { return this->Texture.GetBytes(); }
  double GetComputeSeconds() const { return this->ComputeSeconds; }
  double GetUploadSeconds() const { return this->UploadSeconds; }
  /// The texels, without a GPU (Prepare calls it; tests read GetTexel).
  void Compute(vtkImageData* scalar, vtkDataArray* scalars, const double renormalisation[2]);
  /// s and grad s at voxel @a i as the shader reads them (half floats widened).
  std::array<float, 4> GetTexel(vtkIdType i) const;

private:
  vtkDeformationTexture Texture;
  // Kept for a new context (another window), which needs a new upload.
  std::vector<std::uint16_t> Texels;
  int Dimensions[3] = { 0, 0, 0 };
  vtkDataArray* ComputedScalars = nullptr;
  vtkImageData* ComputedGrid = nullptr;
  vtkTimeStamp ComputeTime;
  std::array<double, 2> ComputedRenormalisation = { 0.0, 0.0 };
  bool Uploaded = false;
  int Computations = 0;
  double ComputeSeconds = 0.0;
  double UploadSeconds = 0.0;
};

#endif
