/**
 * @class vtkDeformationBSplineTransform
 * @brief A B-spline transform as ITK and elastix define it: x + u(x), u a
 * tensor-product B-spline of order 1 to 3 over a coefficient grid with its
 * own origin, spacing and direction, evaluated exactly with its derivatives.
 *
 * The coefficients are a vtkImageData with a 3-component point array (the
 * first 3-component array; any numeric type, read as double): one
 * displacement coefficient per grid node, in physical (LPS) units, the
 * image's origin, spacing, direction matrix and extent being the grid's
 * (extent start = ITK's GridIndex). A point x lies at continuous grid index
 * c = (D diag(spacing))^-1 (x - origin); where the support of c lies wholly
 * on the grid (DeformationBSpline.h), u(x) is the B-spline sum, and the
 * Jacobian I + du/dx follows from the kernels' derivatives. Elsewhere the
 * transform is the identity, as ITK's and elastix's return the point
 * unchanged there. InclusiveUpperFace chooses between the two tools'
 * treatment of a point on the grid's upper face: ITK's BSplineTransform
 * counts it inside (on), elastix and ITK's older BSplineDeformableTransform
 * do not (off, the default). BorderMode CLAMP is NiftyReg's rule instead:
 * a node beyond the grid takes its border node's coefficient, so the
 * transform is defined everywhere.
 *
 * This is what ITK's BSplineTransform, BSplineDeformableTransform and
 * elastix's BSplineTransform and RecursiveBSplineTransform and NiftyReg's
 * reg_f3d control-point grids compute
 * (vtkBSplineTransform, VTK's own, is cubic only and knows no direction
 * matrix). The inverse is VTK's Newton iteration (vtkWarpTransform).
 */
#ifndef vtkDeformationBSplineTransform_h
#define vtkDeformationBSplineTransform_h

#include "DeformCastModule.h" // For export macro
#include "vtkDeformationDisplacementTransform.h"
#include "vtkSmartPointer.h" // For the coefficients

#include <vector> // For the coefficients

class vtkImageData;

class DEFORMCAST_EXPORT vtkDeformationBSplineTransform : public vtkDeformationDisplacementTransform
{
public:
  static vtkDeformationBSplineTransform* New();
  vtkTypeMacro(vtkDeformationBSplineTransform, vtkDeformationDisplacementTransform);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The coefficient grid (see the class comment); null is the identity.
  void SetCoefficients(vtkImageData* coefficients);
  vtkImageData* GetCoefficients();
  ///@}

  ///@{
  /// The spline order, 1 to 3 (default 3, cubic).
  vtkSetClampMacro(SplineOrder, int, 1, 3);
  vtkGetMacro(SplineOrder, int);
  ///@}

  ///@{
  /// Whether a point on the grid's upper face is inside (default off).
  vtkSetMacro(InclusiveUpperFace, vtkTypeBool);
  vtkGetMacro(InclusiveUpperFace, vtkTypeBool);
  vtkBooleanMacro(InclusiveUpperFace, vtkTypeBool);
  ///@}

  enum BorderModes
  {
    ZERO = 0, ///< the identity where the support leaves the grid (ITK, elastix)
    CLAMP = 1 ///< nodes beyond the grid take the border's coefficient (NiftyReg)
  };
  ///@{
  /// What the transform is where a point's support leaves the grid (default ZERO).
  vtkSetClampMacro(BorderMode, int, ZERO, CLAMP);
  vtkGetMacro(BorderMode, int);
  void SetBorderModeToZero() { this->SetBorderMode(ZERO); }
  void SetBorderModeToClamp() { this->SetBorderMode(CLAMP); }
  ///@}

  /**
   * Whether physical point @a x lies where the support is wholly on the
   * grid (elsewhere the transform is the identity).
   */
  bool IsInside(const double x[3]);

  /// Bytes the evaluation holds (the coefficients, as double).
  size_t GetMemorySize() const;

  void EvaluateDisplacement(const double x[3], double u[3], double gradient[3][3]) override;

  vtkAbstractTransform* MakeTransform() override;
  vtkMTimeType GetMTime() override;

protected:
  vtkDeformationBSplineTransform();
  ~vtkDeformationBSplineTransform() override;

  void InternalUpdate() override;
  void InternalDeepCopy(vtkAbstractTransform* transform) override;

private:
  vtkDeformationBSplineTransform(const vtkDeformationBSplineTransform&) = delete;
  void operator=(const vtkDeformationBSplineTransform&) = delete;

  /// u and, when @a gradient is given, du/dx at @a x; false (zeros) outside.
  bool Evaluate(const double x[3], double u[3], double gradient[3][3]) const;

  vtkSmartPointer<vtkImageData> Coefficients;
  int SplineOrder = 3;
  vtkTypeBool InclusiveUpperFace = false;
  int BorderMode = ZERO;

  // What InternalUpdate derives from the coefficient image.
  std::vector<double> Values; // interleaved x, y, z per node, x fastest
  int Size[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 };
  double PhysicalToIndex[3][3] = { { 0 } }; // row-major, to index from the first node
  double FirstIndex[3] = { 0, 0, 0 };
};

#endif
