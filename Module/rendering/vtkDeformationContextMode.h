/**
 * @class vtkDeformationContextMode
 * @brief The context modes and their integration with the focus on the GPU
 * (static_context.glsl, overlay.glsl, dynamic_context.glsl, interest.glsl,
 * deformation_sample_context.glsl, scalar_texture.glsl; the smear's noise is
 * vtkDeformationSmearMode's): the contour opacity table and the scalar's
 * renormalisation, sharpness, colour, camera, morph, overlay, interest and
 * weight uniforms, all of them bound each frame, so changing any of them
 * rebuilds no shader and uploads no volume.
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

  /**
   * Upload the contour opacity table if the variant has contours and it
   * changed; @a renormalisation is the scalar's map to the context's range
   * (vtkDeformationVolumeMapper::GetScalarContextRenormalisation).
   */
  void Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property, const double renormalisation[2]);

  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfTableUploads() const { return this->ContourTable.GetNumberOfUploads(); }

private:
  vtkDeformationTransferTable ContourTable;
  float Renormalisation[2] = { 1.0f, 0.0f };
  bool Bound = false;
};

#endif
