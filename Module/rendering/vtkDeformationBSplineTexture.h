/**
 * @class vtkDeformationBSplineTexture
 * @brief A linear + B-spline chain on the GPU (bspline_chain.glsl): the
 * B-spline's coefficients as an RGBA float 3D texture, one texel per node,
 * and the chain's linear pieces as uniforms composed in double with the
 * field grid's texture frame, so that the shader evaluates u and du/dx
 * exactly at any sample (growth_bspline.glsl).
 *
 * It also bounds du/dx over boxes of the field's voxels for the skip grid
 * (vtkDeformationBSplineBounds).
 *
 * Uploads only when the chain's B-spline changes or the context is new.
 */
#ifndef vtkDeformationBSplineTexture_h
#define vtkDeformationBSplineTexture_h

#include "vtkDeformationBSplineBounds.h" // For members
#include "vtkDeformationTexture.h"       // For members
#include "vtkSmartPointer.h"             // For members
#include "vtkTimeStamp.h"                // For members

#include <string> // For errors
#include <vector> // For members

class vtkDeformationBSplineChain;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationBSplineTexture
{
public:
  /// What bspline_chain.glsl's uniforms hold, and the same in double for the bounds.
  struct ChainUniforms
  {
    // Column-major, as the shader's uniforms.
    float FieldTextureToIndex[16];
    float IndexPerPhysical[9];
    float PostMatrix[9];
    float LinearGradient[9];
    float LinearDisplacement[16];
    /// The same maps in double, for the bounds.
    vtkDeformationBSplineBounds::ChainRows Rows;
  };

  /// The uniforms of @a chain (split successfully) drawn over @a field's grid.
  static void ComposeUniforms(
    vtkDeformationBSplineChain* chain, vtkImageData* field, ChainUniforms& uniforms);

  vtkDeformationBSplineTexture();
  ~vtkDeformationBSplineTexture();

  /**
   * Upload @a chain's coefficients if needed and compose its uniforms with
   * @a field's grid (whose texture coordinates the shader passes); false
   * with @a error when the GPU cannot hold them.
   */
  bool Prepare(vtkOpenGLRenderWindow* window, vtkDeformationBSplineChain* chain,
    vtkImageData* field, std::string& error);
  void Bind(vtkShaderProgram* program);
  void Unbind();
  void ReleaseGraphicsResources();

  /// GPU bytes the coefficients hold now, and would hold for @a chain.
  vtkIdType GetTextureBytes() const { return this->Texture.GetBytes(); }
  static vtkIdType TextureBytes(vtkDeformationBSplineChain* chain);
  int GetNumberOfUploads() const { return this->Uploads; }
  /// Changes whenever the chain or the field grid it is composed with does.
  int GetVersion() const { return this->Version; }
  int GetSplineOrder() const { return this->Order; }

  /**
   * Compute the bounds below for @a chain as Prepare last composed it, if
   * they are stale: only where the skip grid reads them, since they
   * evaluate du/dx at every voxel.
   */
  void PrepareBounds(vtkDeformationBSplineChain* chain);

  /**
   * Bounds of du/dx (row-major: 3 i + j is du_i/dx_j) and of det J - 1
   * over the field's voxels @a low to @a high (index, inclusive), valid
   * after PrepareBounds (vtkDeformationBSplineBounds).
   */
  void BoundGradient(const int low[3], const int high[3], double lowest[9], double highest[9],
    double determinantMinusOne[2]) const;

private:
  bool Upload(vtkOpenGLRenderWindow* window, vtkDeformationBSplineChain* chain, std::string& error);

  vtkDeformationTexture Texture;
  vtkTimeStamp UploadTime;
  void* UploadedBSpline = nullptr;
  std::vector<float> Values; // xyz per node, x fastest
  int Size[3] = { 0, 0, 0 };
  int Order = 3;
  bool Clamp = false;
  int Uploads = 0;
  int Version = 0;
  // What the uniforms were composed from.
  vtkMTimeType ComposedChainTime = 0;
  vtkImageData* ComposedField = nullptr;
  vtkMTimeType ComposedFieldTime = 0;
  int ComposedDimensions[3] = { 0, 0, 0 };
  int BoundsVersion = -1;
  ChainUniforms Uniforms;
  vtkDeformationBSplineBounds Bounds;
};

#endif
