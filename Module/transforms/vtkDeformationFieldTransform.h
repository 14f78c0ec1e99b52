/**
 * @class vtkDeformationFieldTransform
 * @brief A dense displacement field as a transform: x + u(x), u read as
 * DeformCast's field path reads it, with the same derivatives.
 *
 * The field is a vtkImageData with a 3-component point array (the active
 * vectors, else the first 3-component array; float, double or any numeric
 * type), physical LPS displacements on a grid with its own origin, spacing
 * and direction. Between the grid's points u is trilinear (LINEAR, the
 * default) or the nearest point's (NEAREST, elastix's
 * DeformationFieldInterpolationOrder 0), as
 * vtkDeformationMeasures::InterpolateDisplacement reads it; its derivatives
 * are vtkDeformationMeasures' central differences at h = 1 voxel (one-sided
 * at the faces), interpolated the same way, so that at the grid's own points
 * the Jacobian is the measures' one. Within half a voxel beyond the outermost
 * points the outermost values hold; farther out the transform is the
 * identity, as ITK's DisplacementFieldTransform and elastix's
 * DeformationFieldTransform return the point unchanged there.
 *
 * (vtkGridTransform, VTK's own, knows no direction matrix and differentiates
 * its interpolant instead.) The inverse is VTK's Newton iteration.
 */
#ifndef vtkDeformationFieldTransform_h
#define vtkDeformationFieldTransform_h

#include "DeformCastModule.h" // For export macro
#include "vtkDeformationDisplacementTransform.h"
#include "vtkSmartPointer.h" // For the field

class vtkDataArray;
class vtkImageData;

class DEFORMCAST_EXPORT vtkDeformationFieldTransform : public vtkDeformationDisplacementTransform
{
public:
  static vtkDeformationFieldTransform* New();
  vtkTypeMacro(vtkDeformationFieldTransform, vtkDeformationDisplacementTransform);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The displacement field (see the class comment); null is the identity.
  void SetDisplacementField(vtkImageData* field);
  vtkImageData* GetDisplacementField();
  ///@}

  enum Interpolations
  {
    LINEAR = 0,
    NEAREST = 1
  };
  ///@{
  /// How u is read between the grid's points (default LINEAR).
  vtkSetClampMacro(Interpolation, int, LINEAR, NEAREST);
  vtkGetMacro(Interpolation, int);
  ///@}

  void EvaluateDisplacement(const double x[3], double u[3], double gradient[3][3]) override;

  vtkAbstractTransform* MakeTransform() override;
  vtkMTimeType GetMTime() override;

protected:
  vtkDeformationFieldTransform();
  ~vtkDeformationFieldTransform() override;

  void InternalUpdate() override;
  void InternalDeepCopy(vtkAbstractTransform* transform) override;

private:
  vtkDeformationFieldTransform(const vtkDeformationFieldTransform&) = delete;
  void operator=(const vtkDeformationFieldTransform&) = delete;

  /// The cell of the grid that holds @a x, and the weights in it; false
  /// where @a x lies beyond half a voxel past the outermost points.
  bool Locate(const double x[3], int base[3], double weight[3]) const;
  /// @a weight times u at grid point @a index into @a u, and times its
  /// central-difference index gradient into @a indexGradient where it is not null.
  void AddPointValue(
    const int index[3], double weight, double u[3], double indexGradient[3][3]) const;

  vtkSmartPointer<vtkImageData> Field;
  int Interpolation = LINEAR;

  // What InternalUpdate derives from the field.
  vtkSmartPointer<vtkDataArray> Values; // the field's array, or a double copy
  const float* FloatValues = nullptr;
  const double* DoubleValues = nullptr;
  int Size[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 };
  double PhysicalToIndex[3][3] = { { 0 } }; // row-major, to index from the first point
  double FirstIndex[3] = { 0, 0, 0 };
};

#endif
