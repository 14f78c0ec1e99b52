/**
 * @class vtkDeformationGrowthMeasure
 * @brief Where the focus gets its growth (vtkDeformationVolumeProperty's
 * GrowthStorage): live central differences (growth_central_differences.glsl:
 * a scale uniform, nothing uploaded) or a one-channel measure texture of
 * det J - 1 in float or half (growth_measure_texture.glsl), computed by
 * vtkDeformationMeasures with central differences or Gaussian derivatives
 * whenever the field, the method or its parameter changes.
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

class vtkDeformationMeasures;
class vtkDeformationVolumeProperty;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationGrowthMeasure
{
public:
  vtkDeformationGrowthMeasure();
  ~vtkDeformationGrowthMeasure();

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
  /// What a texture was computed from: method, h or sigma, precision.
  using Parameters = std::array<double, 6>;
  static Parameters Describe(vtkDeformationVolumeProperty* property);
  bool Compute(vtkImageData* field, vtkDeformationVolumeProperty* property, bool half);
  bool Upload(vtkOpenGLRenderWindow* window, std::string& error);

  vtkNew<vtkDeformationMeasures> Filter;
  vtkDeformationTexture Texture;
  // Kept for a new context (another window), which needs a new upload.
  std::vector<float> Values;
  std::vector<std::uint16_t> HalfValues;
  int Dimensions[3] = { 0, 0, 0 };
  vtkImageData* ComputedField = nullptr;
  vtkTimeStamp ComputeTime;
  Parameters ComputedParameters = {};
  bool Uploaded = false;
  int Computations = 0;
  double ComputeSeconds = 0.0;
  double UploadSeconds = 0.0;
};

#endif
