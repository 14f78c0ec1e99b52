/**
 * @class vtkDeformationLighting
 * @brief Phong lighting of the focus and the contours (paper 3.4;
 * lighting.glsl): the renderer's first switched-on light, taken each frame
 * into the volume's dataset frame (where the shader's normals live), so the
 * lighting follows the light, and the property's coefficients.
 *
 * A directional light shines along its focal point minus its position; a
 * positional light from its position (its cone is not modelled). Headlights
 * and camera lights are where the renderer put them for this frame. With no
 * light switched on, only the ambient part remains.
 */
#ifndef vtkDeformationLighting_h
#define vtkDeformationLighting_h

#include "vtkDeformationShaderVariant.h" // For variants

class vtkDeformationVolumeProperty;
class vtkRenderer;
class vtkShaderProgram;
class vtkVolume;

class vtkDeformationLighting
{
public:
  /// Take this frame's light into @a volume's dataset frame.
  void Prepare(vtkRenderer* renderer, vtkVolume* volume);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property) const;

private:
  /// Direction towards a directional light, or a positional light's position.
  float Light[3] = { 0.0f, 0.0f, 1.0f };
  int Positional = 0;
  /// Colour times intensity; zero without a light.
  float Color[3] = { 0.0f, 0.0f, 0.0f };
};

#endif
