/**
 * @class vtkDeformationGrowthMeasure
 * @brief Where the focus gets its growth: live central differences
 * (growth_central_differences.glsl: a scale uniform, nothing uploaded) or a
 * measure texture of Gaussian-derivative growth and fold mask
 * (growth_measure_texture.glsl), computed by vtkDeformationMeasures once per
 * field and sigma.
 */
#ifndef vtkDeformationGrowthMeasure_h
#define vtkDeformationGrowthMeasure_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTexture.h"       // For members
#include "vtkNew.h"                      // For members
#include "vtkTimeStamp.h"                // For members

#include <string> // For errors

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

  /// Compute and upload the measure texture if the variant needs one.
  bool Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkImageData* field, vtkDeformationVolumeProperty* property, std::string& error);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfComputations() const { return this->Computations; }
  /// The measures the texture holds (growth, fold mask), once computed.
  vtkImageData* GetMeasures() const;

private:
  bool Upload(vtkOpenGLRenderWindow* window, vtkImageData* measures, std::string& error);

  vtkNew<vtkDeformationMeasures> Filter;
  vtkDeformationTexture Texture;
  vtkImageData* ComputedField = nullptr;
  vtkTimeStamp ComputeTime;
  int Computations = 0;
};

#endif
