/**
 * @class vtkDeformationDisplacementTransform
 * @brief A transform x + u(x) whose displacement u and its derivative one
 * function of the subclass gives: the common part of DeformCast's nonlinear
 * transforms (B-spline, dense field, sum).
 *
 * Subclasses implement EvaluateDisplacement, thread-safe after Update();
 * this class turns it into VTK's forward point and derivative (in float and
 * double). The inverse is VTK's Newton iteration (vtkWarpTransform).
 */
#ifndef vtkDeformationDisplacementTransform_h
#define vtkDeformationDisplacementTransform_h

#include "DeformCastModule.h" // For export macro
#include "vtkWarpTransform.h"

class DEFORMCAST_EXPORT vtkDeformationDisplacementTransform : public vtkWarpTransform
{
public:
  vtkTypeMacro(vtkDeformationDisplacementTransform, vtkWarpTransform);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * u at physical point @a x and, where @a gradient is not null, du/dx
   * (row-major: gradient[i][j] = d u_i / d x_j), as the transform is now
   * (call Update() first); thread-safe.
   */
  virtual void EvaluateDisplacement(const double x[3], double u[3], double gradient[3][3]) = 0;

protected:
  vtkDeformationDisplacementTransform();
  ~vtkDeformationDisplacementTransform() override;

  void ForwardTransformPoint(const float in[3], float out[3]) override;
  void ForwardTransformPoint(const double in[3], double out[3]) override;
  void ForwardTransformDerivative(const float in[3], float out[3], float derivative[3][3]) override;
  void ForwardTransformDerivative(
    const double in[3], double out[3], double derivative[3][3]) override;

  /// The inverse tolerance, iterations and inverse flag of @a source.
  void CopyWarpSettings(vtkWarpTransform* source);

private:
  vtkDeformationDisplacementTransform(const vtkDeformationDisplacementTransform&) = delete;
  void operator=(const vtkDeformationDisplacementTransform&) = delete;
};

#endif
