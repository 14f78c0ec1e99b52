/**
 * @class vtkDeformationTransformSampler
 * @brief A transform sampled onto a reference grid as a dense displacement
 * field: u(x) = T(x) - x at every point of the input's grid.
 *
 * Input: a vtkImageData whose geometry (extent, spacing, origin, direction)
 * is the reference grid; its arrays are not read. Output: that grid with
 * the point array Displacement (3 components, float or double by
 * OutputPrecision) as its active vectors: the field transformix writes
 * with -def all for an elastix transform, and antsApplyTransforms with
 * -o [field,1] for an ANTs chain. (vtkTransformToGrid, VTK's own, knows no
 * direction matrix.)
 *
 * Threaded with vtkSMPTools. Without a transform, or on memory exhausted,
 * the request fails with an error.
 */
#ifndef vtkDeformationTransformSampler_h
#define vtkDeformationTransformSampler_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For the transform

class vtkAbstractTransform;

class DEFORMCAST_EXPORT vtkDeformationTransformSampler : public vtkImageAlgorithm
{
public:
  static vtkDeformationTransformSampler* New();
  vtkTypeMacro(vtkDeformationTransformSampler, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The transform to sample.
  void SetTransform(vtkAbstractTransform* transform);
  vtkAbstractTransform* GetTransform();
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkDeformationTransformSampler();
  ~vtkDeformationTransformSampler() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkDeformationTransformSampler(const vtkDeformationTransformSampler&) = delete;
  void operator=(const vtkDeformationTransformSampler&) = delete;

  vtkSmartPointer<vtkAbstractTransform> Transform;
  int OutputPrecision = SINGLE_PRECISION;
};

#endif
