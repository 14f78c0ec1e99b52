/**
 * @class vtkDeformationSumTransform
 * @brief The transforms' displacements added: x + sum_i (T_i(x) - x), with
 * Jacobian I + sum_i (J_i(x) - I), each T_i taken at x itself.
 *
 * elastix's HowToCombineTransforms "Add" (its AdvancedCombinationTransform
 * with UseAddition: T(x) = T_current(x) + T_initial(x) - x) is this sum of
 * two. Composition, the other way transforms combine, is VTK's own
 * vtkGeneralTransform::Concatenate.
 */
#ifndef vtkDeformationSumTransform_h
#define vtkDeformationSumTransform_h

#include "DeformCastModule.h" // For export macro
#include "vtkDeformationDisplacementTransform.h"
#include "vtkSmartPointer.h" // For the terms

#include <vector> // For the terms

class DEFORMCAST_EXPORT vtkDeformationSumTransform : public vtkDeformationDisplacementTransform
{
public:
  static vtkDeformationSumTransform* New();
  vtkTypeMacro(vtkDeformationSumTransform, vtkDeformationDisplacementTransform);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The terms whose displacements add up (none: the identity).
  void AddTransform(vtkAbstractTransform* transform);
  void RemoveAllTransforms();
  int GetNumberOfTransforms() const { return static_cast<int>(this->Terms.size()); }
  vtkAbstractTransform* GetTransform(int index);
  ///@}

  void EvaluateDisplacement(const double x[3], double u[3], double gradient[3][3]) override;

  vtkAbstractTransform* MakeTransform() override;
  vtkMTimeType GetMTime() override;

protected:
  vtkDeformationSumTransform();
  ~vtkDeformationSumTransform() override;

  void InternalUpdate() override;
  void InternalDeepCopy(vtkAbstractTransform* transform) override;

private:
  vtkDeformationSumTransform(const vtkDeformationSumTransform&) = delete;
  void operator=(const vtkDeformationSumTransform&) = delete;

  std::vector<vtkSmartPointer<vtkAbstractTransform>> Terms;
};

#endif
