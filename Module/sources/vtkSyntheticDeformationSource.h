/**
 * @class vtkSyntheticDeformationSource
 * @brief Synthetic displacement fields with their analytic Jacobian: sums of
 * flow primitives after Wejchert & Haumann [WH91], as in the paper's figures.
 *
 * Each primitive has a centre c, a strength s, a Gaussian falloff
 * w(x) = exp(-|x - c|^2 / (2 R^2)) of radius R (R <= 0: no falloff, w = 1)
 * and, where it needs one, a unit axis a. With r = x - c:
 *   TRANSLATION          u = s w a
 *   SOURCE               u = s w r          (SINK: u = -s w r)
 *   ROTATION             u = Rot(a, s w) r - r, the exact rotation by the
 *                        angle s w (radians); det J = 1 everywhere
 *   LINEARIZED_ROTATION  u = s w (a x r), whose det J is 1 + s^2 (w = 1)
 *   SADDLE               u = s w (P r), P = diag(1, -1, 0) in the frame
 *                        (e1, e2, a), e2 = a x (the coordinate axis least
 *                        aligned with a, normalised), e1 = e2 x a: for
 *                        a = z, stretch along x and squeeze along y
 *   SHEAR                u = s w (e1 . r) a, e1 as for SADDLE: sliding
 *                        along a that grows along e1 (for a = x, e1 = y);
 *                        det J = 1 where w = 1
 * s is a length for TRANSLATION, an angle in radians for the rotations and
 * dimensionless otherwise (a SOURCE without falloff has det J = (1 + s)^3).
 * The field is the sum of the primitives (additive, [WH91]); the analytic
 * Jacobian is the sum of theirs, and determinant and growth follow from it
 * exactly (growth through DeformationMath.h).
 *
 * Output point arrays: Displacement (3 components, the active vectors),
 * AnalyticDeterminant, AnalyticGrowth, and with ComputeJacobian the
 * 9-component AnalyticJacobian J = I + grad u (row-major), in float or
 * double (OutputPrecision).
 *
 * Presets reproduce the paper's synthetic scenes on grids of spacing 1 and
 * origin 0: "fig2" (64^3: a source, a sink, an exact rotation and a weak,
 * broad translation, well apart in the plane z = 32; growth from -0.58 to
 * 0.49, magnitude up to 2 voxels) and "fig6" (128^3: a saddle with an exact
 * rotation about its axis; growth from -0.27 to 0.24, magnitude up to 11
 * voxels); "knee" (paper fig. 4) lies on vtkSyntheticKneeSource's box on a
 * coarser grid of its own (49 x 49 x 40 at 3.175 x 3.175 x 4 mm): a growth
 * blob in the muscle beside the joint and a shear, a translation with a
 * Gaussian falloff around the femur. The parameters are in the .cxx beside
 * their reasons.
 *
 * A request for part of the grid (a ParaView rank's piece) evaluates only
 * that part, at the same positions as the whole grid's.
 *
 * Threaded with vtkSMPTools; the arithmetic is double either way.
 */
#ifndef vtkSyntheticDeformationSource_h
#define vtkSyntheticDeformationSource_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For presets
#include <vector> // For primitives

class DEFORMCAST_EXPORT vtkSyntheticDeformationSource : public vtkImageAlgorithm
{
public:
  static vtkSyntheticDeformationSource* New();
  vtkTypeMacro(vtkSyntheticDeformationSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PrimitiveTypes
  {
    TRANSLATION = 0,
    SOURCE,
    SINK,
    ROTATION,
    LINEARIZED_ROTATION,
    SADDLE,
    SHEAR
  };

  ///@{
  /// The grid (default 64^3, spacing 1, origin 0, identity direction).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  /// Row-major 3x3 direction matrix, as vtkImageData::SetDirectionMatrix.
  void SetDirectionMatrix(const double direction[9]);
  const double* GetDirectionMatrix() const { return this->Direction; }
  ///@}

  /**
   * Add a primitive; @a axis (normalised here) may be null for SOURCE and
   * SINK. Returns its index, or -1 (with an error) for an unknown type, a
   * non-finite parameter or a missing or zero axis.
   */
  int AddPrimitive(
    int type, const double center[3], double strength, double falloffRadius, const double axis[3]);
  void RemoveAllPrimitives();
  int GetNumberOfPrimitives() const { return static_cast<int>(this->Primitives.size()); }

  /// Replace grid and primitives with a named preset; false for an unknown name.
  bool ApplyPreset(const std::string& name);
  /// ApplyPreset for string properties (ParaView's, Python's); an unknown name is an error.
  void SetPreset(const char* name);
  /// The names ApplyPreset accepts.
  static std::vector<std::string> GetPresetNames();

  ///@{
  /// Also output AnalyticJacobian (default off).
  vtkSetMacro(ComputeJacobian, vtkTypeBool);
  vtkGetMacro(ComputeJacobian, vtkTypeBool);
  vtkBooleanMacro(ComputeJacobian, vtkTypeBool);
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION arrays.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  static const char* DisplacementArrayName() { return "Displacement"; }
  static const char* DeterminantArrayName() { return "AnalyticDeterminant"; }
  static const char* GrowthArrayName() { return "AnalyticGrowth"; }
  static const char* JacobianArrayName() { return "AnalyticJacobian"; }

  struct Primitive
  {
    int Type;
    double Center[3];
    double Strength;
    double FalloffRadius;
    double Axis[3];
  };
  const std::vector<Primitive>& GetPrimitives() const { return this->Primitives; }

protected:
  vtkSyntheticDeformationSource();
  ~vtkSyntheticDeformationSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 64, 64, 64 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::vector<Primitive> Primitives;
  vtkTypeBool ComputeJacobian = false;
  int OutputPrecision = SINGLE_PRECISION;

private:
  vtkSyntheticDeformationSource(const vtkSyntheticDeformationSource&) = delete;
  void operator=(const vtkSyntheticDeformationSource&) = delete;
};

#endif
