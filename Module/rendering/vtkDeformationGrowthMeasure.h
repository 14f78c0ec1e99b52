/**
 * @class vtkDeformationGrowthMeasure
 * @brief Where the focus gets its growth (vtkDeformationVolumeProperty's
 * GrowthStorage): live central differences (growth_central_differences.glsl:
 * a scale uniform, nothing uploaded) or a measure texture of det J - 1 in
 * float or half (growth_measure_texture.glsl), computed by
 * vtkDeformationMeasures with central differences or Gaussian derivatives
 * whenever the field, the method or its parameter changes. Where the
 * focus's surfaces are lit or striped, the texture is RGBA and also holds
 * the gradient of |g| in physical coordinates (focus_gradient_texture.glsl),
 * computed in the same pass at the voxels as the shader's differences
 * would find it there, so that a sample reads its normal with its growth
 * in one fetch instead of six more.
 */
#ifndef vtkDeformationGrowthMeasure_h
#define vtkDeformationGrowthMeasure_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTexture.h"       // For members
#include "vtkNew.h"                      // For members
#include "vtkTimeStamp.h"                // For members

#include <array>   // For members
#include <cstdint> // For half floats
#include <string>  // For errors
#include <vector>  // For members

class vtkAbstractTransform;
class vtkDataArray;
class vtkDeformationMeasures;
class vtkDeformationVolumeProperty;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPointData;
class vtkShaderProgram;

class vtkDeformationGrowthMeasure
{
public:
  vtkDeformationGrowthMeasure();
  ~vtkDeformationGrowthMeasure();

  /**
   * The transform whose exact Jacobian ANALYTIC computes at the texels
   * (vtkDeformationMeasures' ANALYTIC); null: none, and ANALYTIC reads
   * central differences of the field.
   */
  void SetTransform(vtkAbstractTransform* transform) { this->Transform = transform; }

  /// Compute and upload the measure texture if the variant reads one.
  bool Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkImageData* field, vtkDeformationVolumeProperty* property, std::string& error);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfComputations() const { return this->Computations; }
  /// GPU bytes the measure texture holds now, and would hold for @a field.
  vtkIdType GetTextureBytes() const { return this->Texture.GetBytes(); }
  static vtkIdType TextureBytes(const vtkDeformationShaderVariant& variant, vtkImageData* field,
    vtkDeformationVolumeProperty* property);
  /// Seconds of the last computation (CPU) and of the last upload.
  double GetComputeSeconds() const { return this->ComputeSeconds; }
  double GetUploadSeconds() const { return this->UploadSeconds; }
  /// Voxel @a i of the texture as the shader reads it: det J - 1 (half
  /// floats widened). Valid once a texture is computed.
  float GetDeterminantMinusOne(vtkIdType i) const;

private:
  /// What a texture was computed from: method, h or sigma, precision,
  /// gradient, the transform's modification time.
  using Parameters = std::array<double, 8>;
  Parameters Describe(vtkDeformationVolumeProperty* property, bool withGradient) const;
  /// The property's method, central differences for ANALYTIC without a transform.
  int MethodInUse(vtkDeformationVolumeProperty* property) const;
  bool Compute(
    vtkImageData* field, vtkDeformationVolumeProperty* property, bool half, bool withGradient);
  /// The measures filter's growth and fold mask for @a property's method.
  vtkPointData* RunFilter(vtkImageData* field, vtkDeformationVolumeProperty* property);
  /// The texels from them: det J - 1, and the gradient of |g| where lit.
  void FillTexels(
    vtkDataArray* growth, vtkDataArray* folds, vtkImageData* field, bool half, bool withGradient);
  bool Upload(vtkOpenGLRenderWindow* window, std::string& error);

  vtkNew<vtkDeformationMeasures> Filter;
  vtkAbstractTransform* Transform = nullptr;
  vtkDeformationTexture Texture;
  // Kept for a new context (another window), which needs a new upload.
  std::vector<float> Values;
  std::vector<std::uint16_t> HalfValues;
  int Dimensions[3] = { 0, 0, 0 };
  /// 1 (d) or 4 (d and the gradient of |g|) per voxel.
  int Components = 1;
  vtkImageData* ComputedField = nullptr;
  vtkTimeStamp ComputeTime;
  Parameters ComputedParameters = {};
  bool Uploaded = false;
  int Computations = 0;
  double ComputeSeconds = 0.0;
  double UploadSeconds = 0.0;
};

#endif
