/**
 * @class vtkDeformationSmearMode
 * @brief Smeared noise, dynamic context on the volume (paper 3.2, fig. 3c;
 * smear.glsl): the seeded spot noise, made on the CPU and uploaded once per
 * seed and density, and the length, sample count, colour and opacity
 * uniforms, bound each frame, so changing them rebuilds no shader and
 * uploads nothing.
 *
 * The noise is a NoiseSize^3 tile of spots (texels of 1 among 0s, a
 * SmearDensity fraction of them, chosen by a Mersenne twister from
 * SmearSeed, so one seed gives the same noise everywhere), repeated over
 * physical space with cubic texels of half the field's smallest spacing:
 * round spots on anisotropic grids too, and small enough beside a voxel's
 * displacement that a smear reads as a streak.
 */
#ifndef vtkDeformationSmearMode_h
#define vtkDeformationSmearMode_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTexture.h"       // For members

#include <vector> // For the noise

class vtkDeformationVolumeProperty;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationSmearMode
{
public:
  static constexpr int NoiseSize = 64;

  /// The noise for @a seed and @a density, NoiseSize^3 values, x fastest.
  static std::vector<float> MakeNoise(int seed, double density);

  /// Make and upload the noise if the variant smears and it is not there yet.
  bool Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property, vtkImageData* field);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfNoiseUploads() const { return this->Uploads; }

private:
  vtkDeformationTexture Noise;
  int Seed = 0;
  double Density = -1.0;
  int Uploads = 0;
  /// Physical coordinates to noise texture coordinates.
  double NoiseScale = 1.0;
};

#endif
