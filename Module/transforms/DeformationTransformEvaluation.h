/**
 * @file DeformationTransformEvaluation.h
 * @brief A transform's displacement and its derivative at a point, for the
 * filters that sample transforms on a grid (private to the module).
 */
#ifndef DeformationTransformEvaluation_h
#define DeformationTransformEvaluation_h

#include "vtkAbstractTransform.h"
#include "vtkDeformationDisplacementTransform.h"

#include <glm/glm.hpp>

namespace deformcast
{
/**
 * u = T(x) - x and du/dx of a transform, after its Update(); thread-safe. A
 * displacement transform gives du/dx itself, so that a small deformation's
 * derivative is not J - I of a J near I.
 */
class TransformEvaluator
{
public:
  explicit TransformEvaluator(vtkAbstractTransform* transform)
    : Transform(transform)
    , Displacement(vtkDeformationDisplacementTransform::SafeDownCast(transform))
  {
    transform->Update();
  }

  /// u at @a x, and du/dx into @a gradient (GLM: column j along x_j) where it is not null.
  glm::dvec3 operator()(const glm::dvec3& x, glm::dmat3* gradient) const
  {
    const double point[3] = { x.x, x.y, x.z };
    double u[3], rows[3][3] = { { 0 } };
    if (this->Displacement)
    {
      this->Displacement->EvaluateDisplacement(point, u, gradient ? rows : nullptr);
    }
    else
    {
      double moved[3];
      if (gradient)
      {
        this->Transform->InternalTransformDerivative(point, moved, rows);
      }
      else
      {
        this->Transform->InternalTransformPoint(point, moved);
      }
      for (int i = 0; i < 3; ++i)
      {
        u[i] = moved[i] - point[i];
        rows[i][i] -= gradient ? 1.0 : 0.0;
      }
    }
    for (int row = 0; gradient && row < 3; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        (*gradient)[column][row] = rows[row][column];
      }
    }
    return glm::dvec3(u[0], u[1], u[2]);
  }

private:
  vtkAbstractTransform* Transform;
  vtkDeformationDisplacementTransform* Displacement;
};
}

#endif
