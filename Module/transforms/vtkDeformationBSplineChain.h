/**
 * @class vtkDeformationBSplineChain
 * @brief A transform chain in the form the ray caster evaluates exactly:
 * T(x) = L_post(y + b(y)), y = L_pre(x), with L_pre and L_post linear
 * (any number of linear pieces, composed) and b one B-spline
 * (vtkDeformationBSplineTransform). elastix's affine then B-spline, ITK's
 * composite of an affine and a B-spline, and a B-spline alone all take it.
 *
 * SetTransform() splits a transform (a vtkGeneralTransform concatenation,
 * nested or not, of vtkLinearTransform and vtkDeformationBSplineTransform
 * pieces) into that form, or says why it cannot (GetReason(): a dense
 * field, elastix's addition, a second or inverted B-spline). The chain then
 * evaluates u = T(x) - x and du/dx = M_post (I + db/dy) M_pre - I as
 * bspline_chain.glsl does, function for function (its CPU twin), in double.
 */
#ifndef vtkDeformationBSplineChain_h
#define vtkDeformationBSplineChain_h

#include "DeformCastModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For the pieces

#include <string> // For the reason

class vtkAbstractTransform;
class vtkDeformationBSplineTransform;
class vtkMatrix4x4;

class DEFORMCAST_EXPORT vtkDeformationBSplineChain : public vtkObject
{
public:
  static vtkDeformationBSplineChain* New();
  vtkTypeMacro(vtkDeformationBSplineChain, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Split @a transform (after its Update). True when it takes the form;
   * false, with GetReason() set and the chain empty, when it does not.
   */
  bool SetTransform(vtkAbstractTransform* transform);

  /// Why the last SetTransform failed ("" after one that succeeded).
  const char* GetReason() const { return this->Reason.c_str(); }

  /// The B-spline (null before a successful SetTransform).
  vtkDeformationBSplineTransform* GetBSpline();

  ///@{
  /// L_pre and L_post, the linear pieces before and after the B-spline.
  vtkMatrix4x4* GetPreMatrix();
  vtkMatrix4x4* GetPostMatrix();
  ///@}

  ///@{
  /// u and du/dx (row i: du_i/dx) at physical point @a x.
  void ChainDisplacement(const double x[3], double u[3]);
  void ChainDisplacementGradient(const double x[3], double gradient[3][3]);
  ///@}

protected:
  vtkDeformationBSplineChain();
  ~vtkDeformationBSplineChain() override;

private:
  vtkDeformationBSplineChain(const vtkDeformationBSplineChain&) = delete;
  void operator=(const vtkDeformationBSplineChain&) = delete;

  /// Appends @a transform's pieces to the chain; false with Reason set.
  bool AddPiece(vtkAbstractTransform* transform);

  vtkSmartPointer<vtkDeformationBSplineTransform> BSpline;
  vtkSmartPointer<vtkMatrix4x4> Pre;
  vtkSmartPointer<vtkMatrix4x4> Post;
  std::string Reason;
};

#endif
