/**
 * @class vtkDeformationStripes
 * @brief Stripes along the field on the focus's surfaces (paper 3.5, fig. 6;
 * stripes.glsl): the width, colouring and colour uniforms, bound each frame,
 * so changing them rebuilds no shader and uploads nothing.
 */
#ifndef vtkDeformationStripes_h
#define vtkDeformationStripes_h

#include "vtkDeformationShaderVariant.h" // For variants

class vtkDeformationVolumeProperty;
class vtkShaderProgram;

class vtkDeformationStripes
{
public:
  /// @a maximumMagnitude, the field's largest |u|, tops the magnitude ramp
  /// unless the property names its own.
  static void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property, double maximumMagnitude);
};

#endif
