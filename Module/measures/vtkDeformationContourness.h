/**
 * @class vtkDeformationContourness
 * @brief Contourness of a scalar volume (paper eq. 2, as SPEC reads it): the
 * CPU reference of the static-context mode, bright where a boundary surface
 * is seen edge-on, i.e. silhouettes.
 *
 *   c = s |grad s| (1 - min(1, |n . e|))^kappa,   n = grad s / |grad s|
 *
 * s is the input scalar normalised to its range ([min, max] to [0, 1]; a
 * constant volume has s = 0), grad s its gradient in physical coordinates,
 * e the unit vector from the sample towards the camera and kappa >= 1 the
 * Sharpness (higher: thinner contours). c = 0 where grad s = 0.
 *
 * Camera: with ParallelProjection off (default) e points from every sample
 * towards CameraPosition, as a perspective camera sees it; with it on, e is
 * the constant -ViewDirection. Positions are physical: origin, spacing and
 * direction matrix of the input are honoured.
 *
 * Gradient: central differences of the normalised scalar between the two
 * neighbours along each index axis, mapped to physical coordinates with the
 * inverse of D diag(spacing); at the boundary the samples are clamped into
 * the grid and the difference is divided by the distance spanned
 * (one-sided), an axis one voxel thick has zero derivative: the rule of
 * vtkDeformationMeasures at scale 1 (DeformationMath.h).
 *
 * Input: a vtkImageData with a one-component point array of any numeric type
 * (the active scalars, or the array chosen with SetInputArrayToProcess; an
 * empty name chooses the active scalars).
 * Output: the input with an added float point array "Contourness" (the
 * input's active scalars stay active). Empty input, no or a multi-component
 * array, a zero or non-finite spacing, a singular direction matrix or a zero
 * view direction (parallel projection) fail the request with an error.
 *
 * The per-sample arithmetic is deformcast::contourness, whose GLSL twin in
 * Shaders/contourness.glsl the ray caster evaluates. Threaded with
 * vtkSMPTools.
 */
#ifndef vtkDeformationContourness_h
#define vtkDeformationContourness_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For CheckInput

class vtkDataArray;

class DEFORMCAST_EXPORT vtkDeformationContourness : public vtkImageAlgorithm
{
public:
  static vtkDeformationContourness* New();
  vtkTypeMacro(vtkDeformationContourness, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Camera position in physical coordinates, for perspective (default 0, 0, 1).
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  ///@}

  ///@{
  /// Direction the camera looks in, for parallel projection (default 0, 0, -1).
  vtkSetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewDirection, double);
  ///@}

  ///@{
  /// Parallel projection: e = -ViewDirection everywhere (default off: perspective).
  vtkSetMacro(ParallelProjection, vtkTypeBool);
  vtkGetMacro(ParallelProjection, vtkTypeBool);
  vtkBooleanMacro(ParallelProjection, vtkTypeBool);
  ///@}

  ///@{
  /// The exponent kappa (default 1).
  vtkSetClampMacro(Sharpness, double, 1.0, 1.0e3);
  vtkGetMacro(Sharpness, double);
  ///@}

  static const char* ContournessArrayName() { return "Contourness"; }

protected:
  vtkDeformationContourness();
  ~vtkDeformationContourness() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CameraPosition[3] = { 0.0, 0.0, 1.0 };
  double ViewDirection[3] = { 0.0, 0.0, -1.0 };
  vtkTypeBool ParallelProjection = false;
  double Sharpness = 1.0;

private:
  vtkDeformationContourness(const vtkDeformationContourness&) = delete;
  void operator=(const vtkDeformationContourness&) = delete;

  /// Why the input cannot be processed; empty when it can.
  std::string CheckInput(vtkImageData* input, vtkDataArray* scalars, int association) const;
};

#endif
