/**
 * @class vtkDeformationFocusMode
 * @brief The focus mode on the GPU (focus_growth.glsl, focus_magnitude.glsl,
 * limb_darkening.glsl, fold_flag.glsl, opacity_correction.glsl): the opacity
 * tables and the colour, sign, rim and fold uniforms the variant declares.
 */
#ifndef vtkDeformationFocusMode_h
#define vtkDeformationFocusMode_h

#include "vtkDeformationShaderVariant.h" // For variants
#include "vtkDeformationTransferTable.h" // For members
#include "vtkNew.h"                      // For members

class vtkDeformationVolumeProperty;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkShaderProgram;

class vtkDeformationFocusMode
{
public:
  vtkDeformationFocusMode();
  ~vtkDeformationFocusMode();

  /// Upload the opacity table the variant uses, if it changed.
  void Prepare(vtkOpenGLRenderWindow* window, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property, double maximumMagnitude);
  void Bind(vtkShaderProgram* program, const vtkDeformationShaderVariant& variant,
    vtkDeformationVolumeProperty* property);
  void Unbind();
  void ReleaseGraphicsResources();

  int GetNumberOfTableUploads() const;

  /// The opacity table the variant reads (for the skip grid's classification).
  vtkDeformationTransferTable& ActiveTable(const vtkDeformationShaderVariant& variant);

private:
  vtkDeformationTransferTable GrowthTable;
  vtkDeformationTransferTable MagnitudeTable;
  /// MagnitudeOpacity's default, which depends on the field.
  vtkNew<vtkPiecewiseFunction> AutomaticMagnitudeOpacity;
  vtkDeformationTransferTable* BoundTable = nullptr;
};

#endif
