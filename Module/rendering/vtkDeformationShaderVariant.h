/**
 * @class vtkDeformationShaderVariant
 * @brief Which DeformCast code a scene compiles into VTK's ray caster, and
 * the one place that composes it.
 *
 * A variant names the concepts a scene enables; everything it leaves out
 * costs no texture fetch and no uniform, because the file that would fetch
 * or declare it is not compiled in (a disabled option links a `_off` file of
 * one trivial function instead). Enumerate() lists every variant the mapper
 * can produce, so each can be validated offline.
 *
 * InjectInto() splices the composed code into VTK's raycasterfs.glsl before
 * VTK's own substitutions, at the tags vtkDeformationRaycasterInterface
 * lists (where each tag takes what); the functions' bodies go after all of
 * VTK's code (vtkDeformationShaderLibrary::SplitDefinitions()). Each tag
 * but the per-step sample's is kept after the inserted code so that VTK (and
 * render passes such as dual depth peeling) still find it; the sample's
 * goes, with VTK's own scalar sample, unless the scalar's transfer functions
 * are to show. vtkDeformationRaycasterInterface::Complete() completes the
 * finished shader.
 */
#ifndef vtkDeformationShaderVariant_h
#define vtkDeformationShaderVariant_h

#include "DeformCastModule.h" // For export macro

#include <string> // For API
#include <vector> // For API

class vtkDeformationVolumeProperty;

class DEFORMCAST_EXPORT vtkDeformationShaderVariant
{
public:
  enum class FocusKind
  {
    GrowthCentralDifferences,
    GrowthMeasureTexture,
    Magnitude,
    /// The exact Jacobian of a linear + B-spline chain, live (growth_bspline.glsl).
    GrowthBSpline
  };

  FocusKind Focus = FocusKind::GrowthCentralDifferences;
  bool LimbDarkening = true;
  bool FoldFlag = true;
  /// VTK renders the scalar volume with its transfer functions in the same rays.
  bool ScalarContext = false;
  /// Contours of the scalar volume, merged with the focus by interest.
  bool StaticContext = false;
  /// With the contours, the deformed ones in their own colour (dynamic context).
  bool Overlay = false;
  /// With the contours, noise smeared along u (dynamic context).
  bool Smear = false;
  /// Stripes along u on the focus's surfaces.
  bool Stripes = false;
  /// Phong lighting of the focus and the contours.
  bool Lighting = false;
  /// Rays jump over empty blocks (vtkDeformationSkipGrid): the focus alone.
  bool Skipping = false;
  /// With the fold flag, folds by the digital criterion (a mask of the
  /// voxels any of Liu et al.'s ten stencils folds) instead of the focus's
  /// own det J.
  bool DigitalFolds = false;
  /// With the contours, s and grad s from one texture
  /// (vtkDeformationScalarGradient) instead of seven fetches of VTK's scalar.
  bool ScalarGradientTexture = false;
  /// With the B-spline focus, its coefficients read by trilinear filtering
  /// (bspline_sample_filtered.glsl, cubic only) instead of node by node.
  bool BSplineFiltered = false;

  /// The focus's surfaces need the gradient of its measure (their normal).
  bool ReadsFocusGradient() const { return this->Stripes || this->Lighting; }
  /// The measure texture holds that gradient beside det J - 1 (RGBA).
  bool MeasureTextureHoldsGradient() const
  {
    return this->Focus == FocusKind::GrowthMeasureTexture && this->ReadsFocusGradient();
  }

  /**
   * The variant a property selects; without a scalar, no context at all.
   * @a transform: whether the mapper draws a field transform, whose own
   * derivatives ANALYTIC takes (without one ANALYTIC is central
   * differences); @a exactSplineOrder: the order of its B-spline where it
   * is a linear + B-spline chain, which ANALYTIC draws live under
   * AUTOMATIC and LIVE storage, else 0 (it reads the measure texture).
   */
  static vtkDeformationShaderVariant FromProperty(vtkDeformationVolumeProperty* property,
    bool scalarConnected, bool transform = false, int exactSplineOrder = 0);

  /**
   * This variant without the fold flag, its criterion and its evidence past
   * early termination: what the mapper draws where the skip grid proves
   * that no block of the field may fold (nor hold a non-finite value), so
   * that no sample would be flagged and the image is the same.
   */
  vtkDeformationShaderVariant WithoutFoldFlag() const;

  /// Every distinct variant the mapper can produce.
  static std::vector<vtkDeformationShaderVariant> Enumerate();

  /// A readable, unique name, e.g. "growth-central+limb+folds+stripes+contours+scalar".
  std::string GetName() const;

  /// The Shaders/ files this variant asks for (requirements follow from them).
  std::vector<std::string> GetShaderFiles() const;

  /**
   * Splice this variant into VTK's fragment shader template. False, with
   * @a error set, when a tag is missing (a VTK release this code does not
   * know; the error names the tag) or the shader files do not compose.
   */
  bool InjectInto(std::string& fragmentShader, std::string* error) const;

  bool operator==(const vtkDeformationShaderVariant& other) const;
  bool operator!=(const vtkDeformationShaderVariant& other) const { return !(*this == other); }
};

#endif
