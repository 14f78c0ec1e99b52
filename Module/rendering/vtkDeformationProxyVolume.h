/**
 * @class vtkDeformationProxyVolume
 * @brief A zero volume on a displacement field's grid: what VTK's ray caster
 * casts through when there is no scalar volume, so a field alone renders its
 * focus without context.
 *
 * It has the field's extent, spacing, origin and direction because VTK
 * derives both the ray box and the sample distance from its input; one byte
 * per voxel is the price (a twelfth of the field's own texture).
 */
#ifndef vtkDeformationProxyVolume_h
#define vtkDeformationProxyVolume_h

#include "vtkImageAlgorithm.h"

class vtkDeformationProxyVolume : public vtkImageAlgorithm
{
public:
  static vtkDeformationProxyVolume* New();
  vtkTypeMacro(vtkDeformationProxyVolume, vtkImageAlgorithm);

protected:
  vtkDeformationProxyVolume() = default;
  ~vtkDeformationProxyVolume() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkDeformationProxyVolume(const vtkDeformationProxyVolume&) = delete;
  void operator=(const vtkDeformationProxyVolume&) = delete;
};

#endif
