/**
 * @file DeformationLinearTransforms.h
 * @brief ITK's linear transform types, from their parameters to a VTK
 * transform, computed as ITK computes their matrices (private to the
 * module; the ITK and elastix readers share it).
 *
 * Every one maps x to A (x - c) + c + t: A from the type's parameters, c the
 * centre (the fixed parameters; 0 where there are none), t the translation.
 * ITK's rules (its sources, 5.2 to 5.4):
 * - MatrixOffsetTransformBase, AffineTransform: A row-major (9), then t (3).
 * - TranslationTransform: t (3), A = I.
 * - Euler3DTransform: angles about x, y, z (radians), then t; A = Rz Rx Ry,
 *   or Rz Ry Rx where the fourth fixed parameter (elastix: ComputeZYX) is not 0.
 * - VersorTransform (3), VersorRigid3DTransform (3 + t): the versor's vector
 *   part v (scaled to just below unit length where |v| >= 1 - 1e-10), w =
 *   sqrt(1 - |v|^2), A its rotation matrix.
 * - Similarity3DTransform: versor, t, scale s: A = s R.
 * - ScaleVersor3DTransform: versor, t, scales: A = R + diag(s - 1) (ITK's
 *   own formula, not R diag(s)).
 * - ScaleSkewVersor3DTransform: versor, t, scales, six skews k:
 *   A = R + diag(s - 1) + [0 k0 k1; k2 0 k3; k4 k5 0].
 * - IdentityTransform: no parameters.
 */
#ifndef DeformationLinearTransforms_h
#define DeformationLinearTransforms_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkTransform;

namespace deformcast
{
/// Whether @a type (ITK's class name, without precision and dimensions) is linear.
bool IsLinearTransformType(const std::string& type);

/**
 * The transform of linear ITK type @a type, or null with @a problem set: a
 * parameter count the type does not take, a parameter that is not finite,
 * a singular matrix.
 */
vtkSmartPointer<vtkTransform> MakeLinearTransform(const std::string& type,
  const std::vector<double>& parameters, const std::vector<double>& fixedParameters,
  std::string& problem);
}

#endif
