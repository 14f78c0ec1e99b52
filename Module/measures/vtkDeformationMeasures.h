/**
 * @class vtkDeformationMeasures
 * @brief Growth, Jacobian determinant, magnitude and fold mask of a
 * displacement field: the CPU reference of DeformCast's GPU measures.
 *
 * Input: a vtkImageData with a 3-component point array u(x) of any numeric
 * type, in physical units, x + u(x) being the point in the moving image
 * (elastix / ITK). The array is the one named with SetInputArrayToProcess(0,
 * ...) if any (an explicit choice wins; an empty name is none), else the
 * active point vectors, else the first 3-component point array. Spacing, origin and direction
 * matrix are honoured: the Jacobian J = I + grad u is taken in physical coordinates.
 *
 * Output: the input's geometry and point data, plus point arrays
 *   Magnitude       |u|
 *   Determinant     det J
 *   Growth          paper eq. 1 (negated with ReverseSemantics)
 *   FoldMask        1 where det J <= 0 or not finite, else 0 (unsigned char)
 *   LogDeterminant  ln det J, NaN where det J <= 0 or not finite
 *   Jacobian        J, 9 components, row-major
 *   NonDiffeomorphicVolume
 *                   under the DIGITAL fold criterion only (with FoldMask):
 *                   Liu et al.'s non-diffeomorphic volume of the voxel, in
 *                   voxels (DeformationDigitalJacobians.h)
 * each with its switch (ComputeMagnitude, ComputeDeterminant, ...; the first
 * four on by default, LogDeterminant and Jacobian off), in float or double
 * (OutputPrecision). An output that is off is neither computed nor
 * allocated, as with vtkGradientFilter's ComputeX switches (Magnitude
 * alone takes no derivatives at all). The input's
 * active attributes stay active. Determinant is 1 + (det J - 1), so in
 * float it cannot show |J| - 1 below float round-off, while Growth can, and
 * so can LogDeterminant, log1p(det J - 1): tensor-based morphometry's
 * statistic, as ANTs' CreateJacobianDeterminantImage offers it.
 *
 * A transform (SetTransform: the chains vtkDeformationTransformReader reads
 * from registration tools' files) takes the place of the input's array:
 * the input then gives the grid alone (a reference image), u(x) = T(x) - x
 * is sampled at its points and output as Displacement (the active vectors,
 * where ComputeDisplacement is on; an input array of that name is
 * replaced), and the derivatives are the
 * transform's own (ANALYTIC, the default with a transform) or those of the
 * sampled field (CENTRAL_DIFFERENCES, GAUSSIAN), for comparison with the
 * dense route.
 *
 * Derivatives:
 * - ANALYTIC (with a transform only): the transform's derivative at each
 *   point, exact for linear and B-spline pieces and by the chain rule for a
 *   chain of them (a dense field piece's is vtkDeformationFieldTransform's:
 *   these central differences at h = 1, interpolated).
 * - CENTRAL_DIFFERENCES at scale h (Scale, voxels, h >= 1): samples at
 *   i +- h along each index axis; a fractional h interpolates linearly
 *   between voxels (trilinear interpolation restricted to one axis). Near a
 *   boundary the sample positions are clamped into the grid and the
 *   difference is divided by the distance actually spanned (one-sided,
 *   first order at the very edge); an axis one voxel thick has zero
 *   derivative.
 * - GAUSSIAN: separable convolution with the derivative of a Gaussian along
 *   one axis and the Gaussian along the other two, per-axis sigma (Sigma,
 *   voxels; anisotropic allowed; sigma 0 along an axis means central
 *   differences at h = 1 there). Kernels are truncated at
 *   ceil(KernelRadiusFactor * sigma) voxels (default factor 3) and normalised
 *   (the Gaussian to sum 1, its derivative to first moment -1). Boundary:
 *   the edge voxel is replicated. The paper's "kernel radius" r corresponds
 *   to sigma = r / KernelRadiusFactor. Cost per voxel grows linearly with
 *   the radius (eight 1-D passes per component); taps beyond the grid read
 *   the edge voxel and are summed onto it, so no kernel outgrows the grid.
 *
 * Non-finite input (NaN / Inf components) yields NaN determinant and growth
 * at every voxel whose derivative stencil touches it, and FoldMask = 1
 * there; nothing else is affected and nothing aborts.
 *
 * Pieces and sub-extents: each output voxel's derivatives reach
 * GetStencilReach voxels along each index axis (ceil(Scale) for central
 * differences, the kernel radius for Gaussian). The filter asks its input
 * for that many more voxels around the requested extent (clamped to the
 * whole extent) and that many more ghost levels, and its output is the
 * input less the layers whose stencils would reach past it, where the input
 * stops short of the whole extent: every value it outputs is the one the
 * whole grid gives. Without pieces or a sub-extent request it computes the
 * whole grid, as before.
 *
 * Bad input (no vtkImageData, no 3-component point array, a selected array
 * with another component count or tuple count, an empty extent, spacing not
 * positive and finite, a singular direction matrix, with GAUSSIAN a negative
 * or non-finite Sigma or KernelRadiusFactor * Sigma above 2^20 voxels, or
 * memory exhausted) is reported with vtkErrorMacro and fails the request.
 *
 * Threaded with vtkSMPTools; fires progress events from the thread that
 * called Update.
 *
 * Like vtkImageData::AllocateScalars, the filter writes an execution's
 * measures into the arrays of the last one where nothing else holds them
 * any more. Fresh arrays cost a page fault and a page of zeroes per page:
 * at h = 1 on a 181 x 217 x 181 grid a fifth more time at best, and up to
 * ten times as much in the virtual machine measured, where the memory was
 * new to it. The filter keeps the arrays for that until it is destroyed
 * or their output is switched off; with ReleaseDataFlag on it keeps
 * nothing.
 */
#ifndef vtkDeformationMeasures_h
#define vtkDeformationMeasures_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For Transform

#include <memory> // For LastOutputs
#include <string> // For SelectDisplacement

class vtkAbstractTransform;
class vtkDataArray;
class vtkImageData;
namespace deformcast
{
struct MeasureOutputs;
}

class DEFORMCAST_EXPORT vtkDeformationMeasures : public vtkImageAlgorithm
{
public:
  static vtkDeformationMeasures* New();
  vtkTypeMacro(vtkDeformationMeasures, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DerivativeMethods
  {
    CENTRAL_DIFFERENCES = 0,
    GAUSSIAN = 1,
    ANALYTIC = 2
  };

  ///@{
  /// How derivatives are taken (default CENTRAL_DIFFERENCES; SetTransform
  /// makes it ANALYTIC).
  vtkSetClampMacro(DerivativeMethod, int, CENTRAL_DIFFERENCES, ANALYTIC);
  vtkGetMacro(DerivativeMethod, int);
  void SetDerivativeMethodToCentralDifferences() { this->SetDerivativeMethod(CENTRAL_DIFFERENCES); }
  void SetDerivativeMethodToGaussian() { this->SetDerivativeMethod(GAUSSIAN); }
  void SetDerivativeMethodToAnalytic() { this->SetDerivativeMethod(ANALYTIC); }
  ///@}

  ///@{
  /// The transform whose field is measured on the input's grid (default
  /// none: the input's own field). Setting one selects ANALYTIC.
  void SetTransform(vtkAbstractTransform* transform);
  vtkAbstractTransform* GetTransform();
  ///@}

  /// "central", "gaussian" or "analytic", as the command line names the methods.
  static const char* GetDerivativeMethodName(int method);

  ///@{
  /// Central-difference sample spacing h in voxels (default 1, at least 1).
  vtkSetClampMacro(Scale, double, 1.0, 1.0e6);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// Gaussian standard deviation per index axis, in voxels (default 1,1,1).
  vtkSetVector3Macro(Sigma, double);
  vtkGetVector3Macro(Sigma, double);
  ///@}

  ///@{
  /// Gaussian kernels reach ceil(KernelRadiusFactor * sigma) voxels (default 3).
  vtkSetClampMacro(KernelRadiusFactor, double, 1.0, 10.0);
  vtkGetMacro(KernelRadiusFactor, double);
  ///@}

  ///@{
  /// Negate growth: read the field as moving -> fixed (paper 3.1). Default off.
  vtkSetMacro(ReverseSemantics, vtkTypeBool);
  vtkGetMacro(ReverseSemantics, vtkTypeBool);
  vtkBooleanMacro(ReverseSemantics, vtkTypeBool);
  ///@}

  ///@{
  /// Output |u| as Magnitude (default on).
  vtkSetMacro(ComputeMagnitude, vtkTypeBool);
  vtkGetMacro(ComputeMagnitude, vtkTypeBool);
  vtkBooleanMacro(ComputeMagnitude, vtkTypeBool);
  ///@}

  ///@{
  /// Output det J as Determinant (default on).
  vtkSetMacro(ComputeDeterminant, vtkTypeBool);
  vtkGetMacro(ComputeDeterminant, vtkTypeBool);
  vtkBooleanMacro(ComputeDeterminant, vtkTypeBool);
  ///@}

  ///@{
  /// Output paper eq. 1 as Growth (default on).
  vtkSetMacro(ComputeGrowth, vtkTypeBool);
  vtkGetMacro(ComputeGrowth, vtkTypeBool);
  vtkBooleanMacro(ComputeGrowth, vtkTypeBool);
  ///@}

  ///@{
  /// Output the fold flag as FoldMask (default on).
  vtkSetMacro(ComputeFoldMask, vtkTypeBool);
  vtkGetMacro(ComputeFoldMask, vtkTypeBool);
  vtkBooleanMacro(ComputeFoldMask, vtkTypeBool);
  ///@}

  /**
   * What FoldMask calls a fold. CENTRAL (default): det J <= 0 (or not
   * finite) by the derivatives above. DIGITAL: any of the ten
   * finite-difference stencils of Liu, Chen, Wei, Carass & Prince (IJCV
   * 2024) has det <= 0, which finds folds that central differences, blind
   * to a voxel moving against both its neighbours, cannot see; the
   * stencils take one voxel on each side whatever the derivative method,
   * and replicate the displacement beyond the faces. DIGITAL also outputs
   * NonDiffeomorphicVolume.
   */
  enum FoldCriteria
  {
    FOLD_CENTRAL = 0,
    FOLD_DIGITAL = 1
  };
  vtkSetClampMacro(FoldCriterion, int, FOLD_CENTRAL, FOLD_DIGITAL);
  vtkGetMacro(FoldCriterion, int);

  ///@{
  /// Output ln det J as LogDeterminant (default off).
  vtkSetMacro(ComputeLogDeterminant, vtkTypeBool);
  vtkGetMacro(ComputeLogDeterminant, vtkTypeBool);
  vtkBooleanMacro(ComputeLogDeterminant, vtkTypeBool);
  ///@}

  ///@{
  /// With a transform, output its u as Displacement (default on; off, u is
  /// still sampled where the DIGITAL fold criterion needs it, but not output).
  vtkSetMacro(ComputeDisplacement, vtkTypeBool);
  vtkGetMacro(ComputeDisplacement, vtkTypeBool);
  vtkBooleanMacro(ComputeDisplacement, vtkTypeBool);
  ///@}

  ///@{
  /// Output the 9-component Jacobian (default off).
  vtkSetMacro(ComputeJacobian, vtkTypeBool);
  vtkGetMacro(ComputeJacobian, vtkTypeBool);
  vtkBooleanMacro(ComputeJacobian, vtkTypeBool);
  ///@}

  ///@{
  /// vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION output
  /// arrays; the arithmetic is double either way.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  /**
   * Voxels each output voxel's derivatives reach along each index axis
   * with the current settings; 0 where no switched-on output takes
   * derivatives (Magnitude alone).
   */
  void GetStencilReach(int reach[3]) const;

  /// Output array names.
  static const char* MagnitudeArrayName() { return "Magnitude"; }
  static const char* DeterminantArrayName() { return "Determinant"; }
  static const char* GrowthArrayName() { return "Growth"; }
  static const char* FoldMaskArrayName() { return "FoldMask"; }
  static const char* LogDeterminantArrayName() { return "LogDeterminant"; }
  static const char* JacobianArrayName() { return "Jacobian"; }
  static const char* NonDiffeomorphicVolumeArrayName() { return "NonDiffeomorphicVolume"; }

  /// "central" or "digital", as the command line names the criteria.
  static const char* GetFoldCriterionName(int criterion);

  /// Liu et al.'s ten stencils, in the order ComputeDigitalDeterminants
  /// gives them: "+++", "++-", ..., "---", "J1*", "J2*".
  static const char* GetDigitalStencilName(int stencil);

  /**
   * The ten stencils' det J at voxel (i, j, k) of @a field's @a displacement
   * (point indices from 0, in index units: 1 for the identity, 2 for J1*
   * and J2*). False, and nothing written, for an index off the grid.
   */
  static bool ComputeDigitalDeterminants(
    vtkImageData* field, vtkDataArray* displacement, int i, int j, int k, double determinants[10]);

  /**
   * @a field's @a displacement at a continuous index (as
   * vtkImageData::TransformPhysicalPointToContinuousIndex gives it),
   * trilinear within the cell that holds it; clamped to the grid, so half a
   * voxel beyond its outermost points reads the outermost cell's face.
   */
  static void InterpolateDisplacement(
    vtkImageData* field, vtkDataArray* displacement, const double continuousIndex[3], double u[3]);

protected:
  vtkDeformationMeasures();
  ~vtkDeformationMeasures() override;

  vtkMTimeType GetMTime() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int DerivativeMethod = CENTRAL_DIFFERENCES;
  double Scale = 1.0;
  double Sigma[3] = { 1.0, 1.0, 1.0 };
  double KernelRadiusFactor = 3.0;
  vtkTypeBool ReverseSemantics = false;
  vtkTypeBool ComputeMagnitude = true;
  vtkTypeBool ComputeDeterminant = true;
  vtkTypeBool ComputeGrowth = true;
  vtkTypeBool ComputeFoldMask = true;
  vtkTypeBool ComputeLogDeterminant = false;
  vtkTypeBool ComputeJacobian = false;
  vtkTypeBool ComputeDisplacement = true;
  int OutputPrecision = SINGLE_PRECISION;
  int FoldCriterion = FOLD_CENTRAL;

private:
  /// The displacement array (see the class comment), or null with @a problem set.
  vtkDataArray* SelectDisplacement(
    vtkInformationVector** inputVector, vtkImageData* input, std::string& problem);
  /// What the measures are of: the selected array, or the transform's u on
  /// the input's grid; null with @a problem set.
  vtkSmartPointer<vtkDataArray> DisplacementToMeasure(
    vtkInformationVector** inputVector, vtkImageData* input, std::string& problem);
  /// Why the parameters cannot be used, or an empty string.
  std::string DescribeParameterProblem() const;

  /// The arrays of the last execution, written again where only this holds them.
  std::unique_ptr<deformcast::MeasureOutputs> LastOutputs;
  vtkSmartPointer<vtkAbstractTransform> Transform;

  vtkDeformationMeasures(const vtkDeformationMeasures&) = delete;
  void operator=(const vtkDeformationMeasures&) = delete;
};

#endif
