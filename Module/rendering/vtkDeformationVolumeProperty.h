/**
 * @class vtkDeformationVolumeProperty
 * @brief Every parameter of vtkDeformationVolumeMapper's modes, in one place
 * shared by applications, the command line and the ParaView plugin.
 *
 * Focus (paper 3.1): features of the displacement field.
 * - FocusMeasure GROWTH (fig. 2b): opacity from |g| through
 *   GrowthOpacity (a function on [0, 1]), colour ShrinkageColor for g < 0,
 *   GrowthColor for g > 0; MAGNITUDE (fig. 2a): opacity from |u| (physical
 *   units) through MagnitudeOpacity, colour MagnitudeColor.
 * - Growth from central differences at scale Scale (voxels, h >= 1), or
 *   from Gaussian derivatives with per-axis Sigma (voxels), read live or
 *   from a texture computed by vtkDeformationMeasures (GrowthStorage).
 * - ReverseSemantics negates growth (moving -> fixed).
 * - ShowFolds: det J <= 0 (and non-finite input) drawn in FoldColor with
 *   FoldOpacity.
 * - LimbDarkening in [0, 1] (paper 3.4): rims of features darken where
 *   their transfer function is soft; 0 compiles it out.
 *
 * Context (paper 3.2), with a scalar volume on the mapper's port 0:
 * - StaticContext (fig. 3b): contours where the scalar's boundaries are seen
 *   edge-on, contourness c = s |grad s| (1 - min(1, |n . e|))^kappa
 *   (vtkDeformationContourness) with kappa = ContourSharpness, drawn in
 *   ContourColor with opacity ContourOpacity(c). The scalar is read from
 *   VTK's texture with the vtkVolume property's interpolation: set it to
 *   linear (VTK's default is nearest, which makes contours blocky).
 * - Morph (dynamic context): the context is sampled at p + t u(p), t free;
 *   outside [0, 1] it exaggerates the deformation (caricature).
 * - Overlay (dynamic context, the static alternative to morphing): the
 *   contours at t = OverlayMorph drawn in OverlayColor in the same frame as
 *   those at t = Morph, as a mode of their own.
 * - Smear (dynamic context on the volume, fig. 3c): a seeded sparse spot
 *   noise (SmearSeed, SmearDensity spots per noise texel) sampled at
 *   p + lambda u(p) for SmearSamples values of lambda evenly spread over
 *   [0, SmearLength], the maximum of them the smear value s; drawn in
 *   SmearColor with opacity SmearOpacity * s, shaded as lines along u
 *   (paper 3.4). Overlay and smear are the two dynamic context styles,
 *   either or both: where both are on, the more opaque of the two shows.
 * - ScalarTransferFunction: VTK's own rendering of the scalar with the
 *   vtkVolume's transfer functions, composited after DeformCast's sample
 *   (off by default: the contours are the context).
 *
 * Integration (paper 3.3): each mode has an interest function, the ramp
 * I = clamp((d - a) / (b - a), 0, 1) over its thresholds (a, b), with d = |g|
 * for focus (|u| for the MAGNITUDE focus), d = c for static context and
 * d = |u| for dynamic context (overlay, smear); per sample the mode of highest
 * Weight * I supplies colour and opacity (ties go to static context, then
 * focus). Defaults: static context above focus above dynamic context.
 * FocusInterest starting below the focus opacity ramp leaves an empty shell
 * around features, where no contour shows.
 *
 * Texture and lighting (paper 3.4, 3.5, fig. 6), on the focus's surfaces,
 * whose normal is the gradient of the focus's domain value (|g|, or |u|):
 * - Stripes: u projected onto the axis-aligned plane closest to the tangent
 *   plane; stripes StripeWidth wide (physical units, with gaps as wide) run
 *   along the projected vector, fixed to the sample's 3-D position. Their
 *   colour is StripeColor (STRIPE_COLOR), or ramps blue (low) to orange
 *   (high) with the angle between u and the surface (STRIPE_ANGLE, 0 to 90
 *   degrees) or with |u| (STRIPE_MAGNITUDE, 0 to StripeMagnitudeMaximum;
 *   0 takes the field's largest |u|).
 * - Lighting: Phong shading by the renderer's first switched-on light, with
 *   Ambient, Diffuse, Specular and SpecularPower, on the focus (normal from
 *   its measure) and on the contours and the overlay (normal from the
 *   scalar's gradient at the context's position); the smear keeps its own
 *   line shading. Limb darkening is the cheap alternative; the two combine.
 * The focus's gradient costs six extra samples of its measure (for growth
 * by central differences, 36 field fetches), taken only where the focus
 * shows.
 *
 * Opacities are per OpacityUnitDistance of ray length, as VTK's scalar
 * opacity unit distance.
 *
 * Changing a colour, opacity, Scale, ReverseSemantics, ContourSharpness, an
 * interest threshold or weight, Morph, OverlayMorph, SmearLength,
 * SmearSamples (a loop bound uniform, not a define), SmearColor or
 * SmearOpacity re-uploads at most a small table (an opacity function's;
 * with skipping, a change of Scale or of the focus opacity also re-classifies
 * and re-uploads the skip grid, tens of milliseconds at 181 x 217 x 181);
 * changing SmearSeed or SmearDensity re-makes and re-uploads the noise once;
 * changing FocusMeasure, DerivativeMethod, ShowFolds, FoldCriterion, StaticContext, Overlay, Smear,
 * ScalarTransferFunction, Stripes, Lighting, EmptySpaceSkipping or whether
 * LimbDarkening is zero selects another shader variant (stripe and lighting
 * parameters are uniforms), and so does the growth storage in use
 * (GrowthStorage, Interacting); with a texture in use, changing Sigma, or
 * Scale with central differences, recomputes it.
 *
 * A NaN or infinite value (the clamping setters let NaN through) makes
 * vtkDeformationVolumeMapper refuse the frame with an error naming the
 * parameter; its list of them is DescribeNonFiniteParameter, in
 * vtkDeformationVolumeMapper.cxx, where a new double-valued one goes too.
 */
#ifndef vtkDeformationVolumeProperty_h
#define vtkDeformationVolumeProperty_h

#include "DeformCastModule.h"       // For export macro
#include "vtkDeformationMeasures.h" // For DerivativeMethods
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For members

class vtkPiecewiseFunction;

class DEFORMCAST_EXPORT vtkDeformationVolumeProperty : public vtkObject
{
public:
  static vtkDeformationVolumeProperty* New();
  vtkTypeMacro(vtkDeformationVolumeProperty, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FocusMeasures
  {
    GROWTH = 0,
    MAGNITUDE = 1
  };

  enum StripeColorings
  {
    STRIPE_COLOR = 0,
    STRIPE_ANGLE = 1,
    STRIPE_MAGNITUDE = 2
  };

  ///@{
  /// The measure the focus mode shows (default GROWTH).
  vtkSetClampMacro(FocusMeasure, int, GROWTH, MAGNITUDE);
  vtkGetMacro(FocusMeasure, int);
  void SetFocusMeasureToGrowth() { this->SetFocusMeasure(GROWTH); }
  void SetFocusMeasureToMagnitude() { this->SetFocusMeasure(MAGNITUDE); }
  ///@}

  ///@{
  /**
   * vtkDeformationMeasures::CENTRAL_DIFFERENCES (default), GAUSSIAN or
   * ANALYTIC: the Jacobian of the mapper's field transform itself
   * (vtkDeformationVolumeMapper::SetFieldTransform, which selects it),
   * evaluated at every sample in the shader where the transform is a linear
   * + B-spline chain, else exactly at the measure texture's texels. Without
   * a transform, ANALYTIC is central differences (so it can be every
   * field's default, as ParaView's representation has it).
   */
  vtkSetClampMacro(DerivativeMethod, int, vtkDeformationMeasures::CENTRAL_DIFFERENCES,
    vtkDeformationMeasures::ANALYTIC);
  vtkGetMacro(DerivativeMethod, int);
  ///@}

  ///@{
  /**
   * How the exact focus reads a cubic B-spline's coefficients: off (the
   * default), node by node (64 exact reads per sample); on, by the GPU's
   * trilinear filtering (Sigg & Hadwiger: 24 reads for du/dx), whose
   * weights most GPUs keep to 8 bits (README: the exact transform).
   */
  vtkSetMacro(BSplineFiltering, vtkTypeBool);
  vtkGetMacro(BSplineFiltering, vtkTypeBool);
  vtkBooleanMacro(BSplineFiltering, vtkTypeBool);
  ///@}

  ///@{
  /// Central-difference sample spacing h in voxels (default 1).
  vtkSetClampMacro(Scale, double, 1.0, 1.0e3);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// Gaussian sigma per field index axis, voxels (default 1,1,1; each >= 0).
  void SetSigma(double x, double y, double z);
  void SetSigma(const double sigma[3]) { this->SetSigma(sigma[0], sigma[1], sigma[2]); }
  vtkGetVector3Macro(Sigma, double);
  ///@}

  ///@{
  /// Negate growth: read the field as moving -> fixed (default off).
  vtkSetMacro(ReverseSemantics, vtkTypeBool);
  vtkGetMacro(ReverseSemantics, vtkTypeBool);
  vtkBooleanMacro(ReverseSemantics, vtkTypeBool);
  ///@}

  /**
   * Where the focus reads growth (vtkDeformationGrowthMeasure). LIVE:
   * central differences from six field fetches per sample, so Scale costs
   * nothing to change. FLOAT_TEXTURE, HALF_TEXTURE: det J - 1 computed on
   * the CPU once per field, method and Scale or Sigma (at 181 x 217 x 181
   * that is a compute and an upload, see BenchmarkScaleChange), then one
   * fetch per sample; half (DeformationHalfFloat.h) errs in growth by at
   * most 4.9e-4 |g| + 3e-8 and keeps folds exact at voxels. AUTOMATIC
   * (default): the half texture, the cheapest per frame, except while
   * Interacting with central differences, when the live path shows each
   * new Scale at the cost of a frame alone. Gaussian derivatives have no
   * live path: LIVE reads a float texture for them. ANALYTIC chooses as
   * central differences do, except that the mapper draws a linear +
   * B-spline chain live (in the shader) under AUTOMATIC and LIVE.
   */
  enum GrowthStorages
  {
    GROWTH_AUTOMATIC = 0,
    GROWTH_LIVE,
    GROWTH_FLOAT_TEXTURE,
    GROWTH_HALF_TEXTURE
  };
  vtkSetClampMacro(GrowthStorage, int, GROWTH_AUTOMATIC, GROWTH_HALF_TEXTURE);
  vtkGetMacro(GrowthStorage, int);

  ///@{
  /**
   * On while the user drags Scale or Sigma (an application sets it on the
   * slider's start and off on its end, as vtkSliderWidget's
   * StartInteraction and EndInteraction events): AUTOMATIC storage then
   * renders live instead of recomputing the texture for every value.
   */
  vtkSetMacro(Interacting, vtkTypeBool);
  vtkGetMacro(Interacting, vtkTypeBool);
  vtkBooleanMacro(Interacting, vtkTypeBool);
  ///@}

  /// The storage the next frame uses: LIVE, FLOAT_TEXTURE or HALF_TEXTURE.
  int GetGrowthStorageInUse() const;

  /**
   * The shape of the opacity functions: 0 up to @a start (from 0, or from
   * @a start where it is negative), rising linearly to @a opacity at
   * @a full, held to @a end.
   */
  static vtkSmartPointer<vtkPiecewiseFunction> OpacityRamp(
    double start, double full, double opacity, double end);

  ///@{
  /// Opacity per unit length as a function of |g| on [0, 1]; null restores
  /// the default (none below 0.1, rising to 0.5 at 0.3).
  void SetGrowthOpacity(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetGrowthOpacity();
  ///@}

  ///@{
  /// Opacity per unit length as a function of |u| in physical units. Null
  /// (the default) ramps from 30% to 100% of the field's largest |u|.
  void SetMagnitudeOpacity(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetMagnitudeOpacity();
  ///@}

  ///@{
  /// Colours (defaults: yellow shrinkage, blue growth, orange magnitude).
  vtkSetVector3Macro(ShrinkageColor, double);
  vtkGetVector3Macro(ShrinkageColor, double);
  vtkSetVector3Macro(GrowthColor, double);
  vtkGetVector3Macro(GrowthColor, double);
  vtkSetVector3Macro(MagnitudeColor, double);
  vtkGetVector3Macro(MagnitudeColor, double);
  ///@}

  ///@{
  /// Rim darkening strength in [0, 1] (default 0.6; 0 disables it).
  vtkSetClampMacro(LimbDarkening, double, 0.0, 1.0);
  vtkGetMacro(LimbDarkening, double);
  ///@}

  ///@{
  /// Flag folding and non-finite input (default on, magenta, opacity 0.8).
  vtkSetMacro(ShowFolds, vtkTypeBool);
  vtkGetMacro(ShowFolds, vtkTypeBool);
  vtkBooleanMacro(ShowFolds, vtkTypeBool);
  vtkSetVector3Macro(FoldColor, double);
  vtkGetVector3Macro(FoldColor, double);
  vtkSetClampMacro(FoldOpacity, double, 0.0, 1.0);
  vtkGetMacro(FoldOpacity, double);

  /**
   * What the fold flag calls a fold (vtkDeformationMeasures' criteria).
   * FOLD_CENTRAL (default): det J <= 0 by the focus's own derivatives.
   * FOLD_DIGITAL: a voxel that any of the ten finite-difference stencils of
   * Liu et al. (IJCV 2024) folds, from a mask computed on the CPU once per
   * field (one half-float texture more); it also sees a voxel that moves
   * against both its neighbours, which central differences cannot. Either
   * way the skip grid and the early-termination hold keep every fold
   * visible.
   */
  enum FoldCriteria
  {
    FOLD_CENTRAL = vtkDeformationMeasures::FOLD_CENTRAL,
    FOLD_DIGITAL = vtkDeformationMeasures::FOLD_DIGITAL
  };
  vtkSetClampMacro(FoldCriterion, int, FOLD_CENTRAL, FOLD_DIGITAL);
  vtkGetMacro(FoldCriterion, int);
  ///@}

  ///@{
  /// Contours of the scalar as static context (default on; needs a scalar).
  vtkSetMacro(StaticContext, vtkTypeBool);
  vtkGetMacro(StaticContext, vtkTypeBool);
  vtkBooleanMacro(StaticContext, vtkTypeBool);
  ///@}

  /**
   * Where the contours (and the overlay's, and their lighting) read the
   * normalised scalar s and its gradient. LIVE: six more fetches of VTK's
   * scalar texture at each position. TEXTURE: s and grad s computed on the
   * CPU once per scalar and context range (vtkDeformationScalarGradient,
   * the rule of scalar_gradient.glsl at the voxels), stored as RGBA half
   * floats, 8 bytes a voxel, and read with one fetch. AUTOMATIC (default):
   * the texture where it fits the GPU memory left beside the field's
   * textures and VTK's scalar (vtkDeformationGPUMemory) and the scalar is
   * point data in one block, live otherwise. TEXTURE: the same, with a
   * warning where the texture cannot serve.
   */
  enum ScalarGradientStorages
  {
    SCALAR_GRADIENT_AUTOMATIC = 0,
    SCALAR_GRADIENT_LIVE,
    SCALAR_GRADIENT_TEXTURE
  };
  vtkSetClampMacro(ScalarGradientStorage, int, SCALAR_GRADIENT_AUTOMATIC, SCALAR_GRADIENT_TEXTURE);
  vtkGetMacro(ScalarGradientStorage, int);

  ///@{
  /// Contourness exponent kappa, higher is thinner (default 8).
  vtkSetClampMacro(ContourSharpness, double, 1.0, 1.0e3);
  vtkGetMacro(ContourSharpness, double);
  ///@}

  ///@{
  /// Contour colour (default near-black: thin dark silhouettes).
  vtkSetVector3Macro(ContourColor, double);
  vtkGetVector3Macro(ContourColor, double);
  ///@}

  ///@{
  /// Opacity per unit length as a function of contourness; null restores
  /// the default (none below 0.01, rising to 0.3 at 0.05).
  void SetContourOpacity(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetContourOpacity();
  ///@}

  ///@{
  /// The morph's t: context sampled at p + t u(p) (default 0).
  vtkSetClampMacro(Morph, double, -1.0e3, 1.0e3);
  vtkGetMacro(Morph, double);
  ///@}

  ///@{
  /// Deformed-contour overlay (default off), its t1 (default 1) and colour
  /// (default orange-red).
  vtkSetMacro(Overlay, vtkTypeBool);
  vtkGetMacro(Overlay, vtkTypeBool);
  vtkBooleanMacro(Overlay, vtkTypeBool);
  vtkSetClampMacro(OverlayMorph, double, -1.0e3, 1.0e3);
  vtkGetMacro(OverlayMorph, double);
  vtkSetVector3Macro(OverlayColor, double);
  vtkGetVector3Macro(OverlayColor, double);
  ///@}

  ///@{
  /// Smeared noise as dynamic context (default off; with StaticContext
  /// only, as the overlay): lambda over [0, SmearLength] in units of u
  /// (default 1), SmearSamples values of it (default 8), the noise's seed
  /// and density (spots per noise texel, a cube of half the field's
  /// smallest spacing; default 0.004), colour (default
  /// grey-green) and opacity per unit length at s = 1 (default 0.6).
  vtkSetMacro(Smear, vtkTypeBool);
  vtkGetMacro(Smear, vtkTypeBool);
  vtkBooleanMacro(Smear, vtkTypeBool);
  vtkSetClampMacro(SmearLength, double, 0.0, 1.0e3);
  vtkGetMacro(SmearLength, double);
  vtkSetClampMacro(SmearSamples, int, 1, 64);
  vtkGetMacro(SmearSamples, int);
  vtkSetMacro(SmearSeed, int);
  vtkGetMacro(SmearSeed, int);
  vtkSetClampMacro(SmearDensity, double, 0.0, 1.0);
  vtkGetMacro(SmearDensity, double);
  vtkSetVector3Macro(SmearColor, double);
  vtkGetVector3Macro(SmearColor, double);
  vtkSetClampMacro(SmearOpacity, double, 0.0, 1.0e6);
  vtkGetMacro(SmearOpacity, double);
  ///@}

  ///@{
  /// VTK's own transfer-function rendering of the scalar (default off).
  vtkSetMacro(ScalarTransferFunction, vtkTypeBool);
  vtkGetMacro(ScalarTransferFunction, vtkTypeBool);
  vtkBooleanMacro(ScalarTransferFunction, vtkTypeBool);
  ///@}

  ///@{
  /// Interest thresholds (a, b) of the focus on |g| (or |u|) (default 0.1,
  /// 0.3, the default opacity ramp) and of static context on contourness
  /// (default 0.01, 0.05).
  vtkSetVector2Macro(FocusInterest, double);
  vtkGetVector2Macro(FocusInterest, double);
  vtkSetVector2Macro(StaticContextInterest, double);
  vtkGetVector2Macro(StaticContextInterest, double);
  ///@}

  ///@{
  /// Interest thresholds of dynamic context on |u|, physical units
  /// (default 0.5, 2).
  vtkSetVector2Macro(DynamicContextInterest, double);
  vtkGetVector2Macro(DynamicContextInterest, double);
  ///@}

  ///@{
  /// Interest weights (defaults: static context 1 above focus 0.8 above
  /// dynamic context 0.6).
  vtkSetClampMacro(DynamicContextWeight, double, 0.0, 1.0e6);
  vtkGetMacro(DynamicContextWeight, double);
  vtkSetClampMacro(FocusWeight, double, 0.0, 1.0e6);
  vtkGetMacro(FocusWeight, double);
  vtkSetClampMacro(StaticContextWeight, double, 0.0, 1.0e6);
  vtkGetMacro(StaticContextWeight, double);
  ///@}

  ///@{
  /// Stripes along u's projection on the focus (default off), their width
  /// in physical units (default 2), what colours them (default
  /// STRIPE_COLOR), their fixed colour (default near-black) and the |u| at
  /// the top of the magnitude ramp (default 0: the field's largest |u|).
  vtkSetMacro(Stripes, vtkTypeBool);
  vtkGetMacro(Stripes, vtkTypeBool);
  vtkBooleanMacro(Stripes, vtkTypeBool);
  vtkSetClampMacro(StripeWidth, double, 1.0e-6, 1.0e6);
  vtkGetMacro(StripeWidth, double);
  vtkSetClampMacro(StripeColoring, int, STRIPE_COLOR, STRIPE_MAGNITUDE);
  vtkGetMacro(StripeColoring, int);
  void SetStripeColoringToColor() { this->SetStripeColoring(STRIPE_COLOR); }
  void SetStripeColoringToAngle() { this->SetStripeColoring(STRIPE_ANGLE); }
  void SetStripeColoringToMagnitude() { this->SetStripeColoring(STRIPE_MAGNITUDE); }
  vtkSetVector3Macro(StripeColor, double);
  vtkGetVector3Macro(StripeColor, double);
  vtkSetClampMacro(StripeMagnitudeMaximum, double, 0.0, 1.0e12);
  vtkGetMacro(StripeMagnitudeMaximum, double);
  ///@}

  ///@{
  /// Phong lighting of focus and contexts (default off) and its
  /// coefficients (defaults: ambient 0.3, diffuse 0.7, specular 0.3,
  /// specular power 20).
  vtkSetMacro(Lighting, vtkTypeBool);
  vtkGetMacro(Lighting, vtkTypeBool);
  vtkBooleanMacro(Lighting, vtkTypeBool);
  vtkSetClampMacro(Ambient, double, 0.0, 1.0);
  vtkGetMacro(Ambient, double);
  vtkSetClampMacro(Diffuse, double, 0.0, 1.0);
  vtkGetMacro(Diffuse, double);
  vtkSetClampMacro(Specular, double, 0.0, 1.0);
  vtkGetMacro(Specular, double);
  vtkSetClampMacro(SpecularPower, double, 1.0, 128.0);
  vtkGetMacro(SpecularPower, double);
  ///@}

  ///@{
  /// Rays jump over blocks where the focus can show nothing
  /// (vtkDeformationSkipGrid; default on). Only the focus alone skips: with
  /// contours or VTK's own transfer functions the scalar may show anywhere.
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  ///@}

  ///@{
  /// Ray length over which the opacities above apply (default 1).
  vtkSetClampMacro(OpacityUnitDistance, double, 1.0e-6, 1.0e6);
  vtkGetMacro(OpacityUnitDistance, double);
  ///@}

  /// Includes the opacity functions' changes.
  vtkMTimeType GetMTime() override;

protected:
  vtkDeformationVolumeProperty();
  ~vtkDeformationVolumeProperty() override;

  int FocusMeasure = GROWTH;
  int DerivativeMethod = vtkDeformationMeasures::CENTRAL_DIFFERENCES;
  double Scale = 1.0;
  double Sigma[3] = { 1.0, 1.0, 1.0 };
  vtkTypeBool ReverseSemantics = false;
  vtkTypeBool BSplineFiltering = false;
  int GrowthStorage = GROWTH_AUTOMATIC;
  int ScalarGradientStorage = SCALAR_GRADIENT_AUTOMATIC;
  vtkTypeBool Interacting = false;
  vtkSmartPointer<vtkPiecewiseFunction> GrowthOpacity;
  vtkSmartPointer<vtkPiecewiseFunction> MagnitudeOpacity;
  double ShrinkageColor[3] = { 1.0, 0.85, 0.1 };
  double GrowthColor[3] = { 0.2, 0.4, 1.0 };
  double MagnitudeColor[3] = { 1.0, 0.55, 0.1 };
  double LimbDarkening = 0.6;
  vtkTypeBool ShowFolds = true;
  double FoldColor[3] = { 1.0, 0.0, 1.0 };
  double FoldOpacity = 0.8;
  int FoldCriterion = FOLD_CENTRAL;
  double OpacityUnitDistance = 1.0;
  vtkTypeBool EmptySpaceSkipping = true;
  vtkTypeBool StaticContext = true;
  double ContourSharpness = 8.0;
  double ContourColor[3] = { 0.1, 0.1, 0.1 };
  vtkSmartPointer<vtkPiecewiseFunction> ContourOpacity;
  double Morph = 0.0;
  vtkTypeBool Overlay = false;
  double OverlayMorph = 1.0;
  double OverlayColor[3] = { 0.9, 0.3, 0.1 };
  vtkTypeBool Smear = false;
  double SmearLength = 1.0;
  int SmearSamples = 8;
  int SmearSeed = 1;
  double SmearDensity = 0.004;
  double SmearColor[3] = { 0.35, 0.45, 0.3 };
  double SmearOpacity = 0.6;
  vtkTypeBool ScalarTransferFunction = false;
  vtkTypeBool Stripes = false;
  double StripeWidth = 2.0;
  int StripeColoring = STRIPE_COLOR;
  double StripeColor[3] = { 0.1, 0.1, 0.1 };
  double StripeMagnitudeMaximum = 0.0;
  vtkTypeBool Lighting = false;
  double Ambient = 0.3;
  double Diffuse = 0.7;
  double Specular = 0.3;
  double SpecularPower = 20.0;
  double FocusInterest[2] = { 0.1, 0.3 };
  double StaticContextInterest[2] = { 0.01, 0.05 };
  double DynamicContextInterest[2] = { 0.5, 2.0 };
  double DynamicContextWeight = 0.6;
  double FocusWeight = 0.8;
  double StaticContextWeight = 1.0;

private:
  vtkDeformationVolumeProperty(const vtkDeformationVolumeProperty&) = delete;
  void operator=(const vtkDeformationVolumeProperty&) = delete;
};

#endif
