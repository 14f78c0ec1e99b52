/**
 * @class vtkDeformationContextMode
 * @brief The context modes and their integration with the focus on the GPU
 * (static_context.glsl, overlay.glsl, dynamic_context.glsl, interest.glsl,
 * deformation_sample_context.glsl; the smear's noise is vtkDeformationSmearMode's): the contour opacity table and the
 * sharpness, colour, camera, morph, overlay, interest and weight uniforms, all of them bound each
 * frame, so changing any of them rebuilds no shader and uploads no volume.
 */
#ifndef vtkDeformationContextMode_h
#define vtkDeformationContextMode_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTransferTable.h" // For members

class vtkDeformationVolumeProperty;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationContextMode
{
public:
  vtkDeformationContextMode();
  ~vtkDeformationContextMode();

  /// Upload the contour opacity table if the variant has contours and it changed.
  void Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);

  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfTableUploads() const { return this->ContourTable.GetNumberOfUploads(); }

private:
  vtkDeformationTransferTable ContourTable;
  bool Bound = false;
};

#endif
