#include "vtkDeformationShaderVariant.h"

#include "vtkDeformationMeasures.h"
#include "vtkDeformationRaycasterInterface.h"
#include "vtkDeformationShaderLibrary.h"
#include "vtkDeformationVolumeProperty.h"

namespace
{
using Interface = vtkDeformationRaycasterInterface;

// Put @a code at the first @a tag (which the template has), keeping the tag
// after it or not.
void Splice(std::string& source, Interface::TagIndex tag, const std::string& code, bool keepTag)
{
  const std::string name = Interface::GetTagName(tag);
  source.replace(source.find(name), keepTag ? 0 : name.size(), keepTag ? code + "\n" : code);
}
}

vtkDeformationShaderVariant vtkDeformationShaderVariant::FromProperty(
  vtkDeformationVolumeProperty* property, bool scalarConnected, bool transform,
  int exactSplineOrder)
{
  vtkDeformationShaderVariant variant;
  const bool analytic =
    transform && property->GetDerivativeMethod() == vtkDeformationMeasures::ANALYTIC;
  const int storage = property->GetGrowthStorage();
  const bool live = storage == vtkDeformationVolumeProperty::GROWTH_AUTOMATIC ||
    storage == vtkDeformationVolumeProperty::GROWTH_LIVE;
  if (property->GetFocusMeasure() == vtkDeformationVolumeProperty::MAGNITUDE)
  {
    variant.Focus = FocusKind::Magnitude;
  }
  else if (analytic)
  {
    variant.Focus =
      live && exactSplineOrder > 0 ? FocusKind::GrowthBSpline : FocusKind::GrowthMeasureTexture;
    variant.BSplineFiltered = variant.Focus == FocusKind::GrowthBSpline && exactSplineOrder == 3 &&
      property->GetBSplineFiltering();
  }
  else
  {
    variant.Focus = property->GetGrowthStorageInUse() == vtkDeformationVolumeProperty::GROWTH_LIVE
      ? FocusKind::GrowthCentralDifferences
      : FocusKind::GrowthMeasureTexture;
  }
  variant.LimbDarkening = property->GetLimbDarkening() > 0.0;
  variant.FoldFlag = property->GetShowFolds() != 0;
  variant.DigitalFolds =
    variant.FoldFlag && property->GetFoldCriterion() == vtkDeformationVolumeProperty::FOLD_DIGITAL;
  variant.ScalarContext = scalarConnected && property->GetScalarTransferFunction();
  variant.StaticContext = scalarConnected && property->GetStaticContext();
  variant.Overlay = variant.StaticContext && property->GetOverlay();
  variant.Smear = variant.StaticContext && property->GetSmear();
  // A request: the mapper draws live where the texture cannot serve.
  variant.ScalarGradientTexture = variant.StaticContext &&
    property->GetScalarGradientStorage() != vtkDeformationVolumeProperty::SCALAR_GRADIENT_LIVE;
  variant.Stripes = property->GetStripes() != 0;
  variant.Lighting = property->GetLighting() != 0;
  // The skip grid bounds VTK's rendering of the scalar
  // (vtkDeformationScalarVisibility), not the contours' contourness.
  variant.Skipping = property->GetEmptySpaceSkipping() && !variant.StaticContext;
  return variant;
}

vtkDeformationShaderVariant vtkDeformationShaderVariant::WithoutFoldFlag() const
{
  vtkDeformationShaderVariant variant = *this;
  variant.FoldFlag = false;
  variant.DigitalFolds = false;
  return variant;
}

std::vector<vtkDeformationShaderVariant> vtkDeformationShaderVariant::Enumerate()
{
  std::vector<vtkDeformationShaderVariant> variants;
  for (FocusKind focus : { FocusKind::GrowthCentralDifferences, FocusKind::GrowthMeasureTexture,
         FocusKind::Magnitude, FocusKind::GrowthBSpline })
  {
    for (bool limbDarkening : { false, true })
    {
      for (bool foldFlag : { false, true })
      {
        for (bool scalarContext : { false, true })
        {
          for (bool stripes : { false, true })
          {
            for (bool lighting : { false, true })
            {
              variants.push_back({ focus, limbDarkening, foldFlag, scalarContext, false, false,
                false, stripes, lighting, false });
              variants.push_back({ focus, limbDarkening, foldFlag, scalarContext, false, false,
                false, stripes, lighting, true });
              for (bool overlay : { false, true })
              {
                for (bool smear : { false, true })
                {
                  variants.push_back({ focus, limbDarkening, foldFlag, scalarContext, true, overlay,
                    smear, stripes, lighting, false });
                }
              }
            }
          }
        }
      }
    }
  }
  // How the B-spline's coefficients are read changes nothing else.
  const size_t nodes = variants.size();
  for (size_t index = 0; index < nodes; ++index)
  {
    if (variants[index].Focus == FocusKind::GrowthBSpline)
    {
      variants.push_back(variants[index]);
      variants.back().BSplineFiltered = true;
    }
  }
  // The digital criterion changes what the focus calls a fold, nothing
  // else: every variant that flags folds, again with it.
  const size_t central = variants.size();
  for (size_t index = 0; index < central; ++index)
  {
    if (variants[index].FoldFlag)
    {
      variants.push_back(variants[index]);
      variants.back().DigitalFolds = true;
    }
  }
  // Where the contours read the scalar changes nothing else: every variant
  // with contours, again with the scalar gradient's texture.
  const size_t live = variants.size();
  for (size_t index = 0; index < live; ++index)
  {
    if (variants[index].StaticContext)
    {
      variants.push_back(variants[index]);
      variants.back().ScalarGradientTexture = true;
    }
  }
  return variants;
}

std::string vtkDeformationShaderVariant::GetName() const
{
  std::string name;
  switch (this->Focus)
  {
    case FocusKind::GrowthCentralDifferences:
      name = "growth-central";
      break;
    case FocusKind::GrowthMeasureTexture:
      name = "growth-texture";
      break;
    case FocusKind::Magnitude:
      name = "magnitude";
      break;
    case FocusKind::GrowthBSpline:
      name = this->BSplineFiltered ? "growth-bspline-filtered" : "growth-bspline";
      break;
  }
  name += this->LimbDarkening ? "+limb" : "";
  name += this->FoldFlag ? (this->DigitalFolds ? "+digital-folds" : "+folds") : "";
  name += this->Stripes ? "+stripes" : "";
  name += this->Lighting ? "+lit" : "";
  name += this->StaticContext ? "+contours" : "";
  name += this->Overlay ? "+overlay" : "";
  name += this->Smear ? "+smear" : "";
  name += this->ScalarGradientTexture ? "+scalar-gradient-texture" : "";
  name += this->ScalarContext ? "+scalar" : "";
  name += this->Skipping ? "+skip" : "";
  return name;
}

std::vector<std::string> vtkDeformationShaderVariant::GetShaderFiles() const
{
  std::vector<std::string> files;
  switch (this->Focus)
  {
    case FocusKind::GrowthCentralDifferences:
      files = { "growth_central_differences.glsl", "focus_growth.glsl" };
      break;
    case FocusKind::GrowthMeasureTexture:
      files = { "growth_measure_texture.glsl", "focus_growth.glsl" };
      break;
    case FocusKind::Magnitude:
      files = { "focus_magnitude.glsl" };
      break;
    case FocusKind::GrowthBSpline:
      files = { "growth_bspline.glsl",
        this->BSplineFiltered ? "bspline_sample_filtered.glsl" : "bspline_sample_nodes.glsl",
        "focus_growth.glsl" };
      break;
  }
  files.push_back(this->LimbDarkening ? "limb_darkening.glsl" : "limb_darkening_off.glsl");
  files.push_back(this->FoldFlag ? "fold_flag.glsl" : "fold_flag_off.glsl");
  files.push_back(
    this->DigitalFolds ? "fold_criterion_digital.glsl" : "fold_criterion_central.glsl");
  if (this->ReadsFocusGradient())
  {
    files.push_back(
      this->MeasureTextureHoldsGradient() ? "focus_gradient_texture.glsl" : "focus_gradient.glsl");
    files.push_back(this->Stripes ? "stripes.glsl" : "stripes_off.glsl");
    files.push_back("focus_surface.glsl");
  }
  else
  {
    files.push_back("focus_surface_off.glsl");
  }
  files.push_back(this->Lighting ? "lighting.glsl" : "lighting_off.glsl");
  files.push_back(this->FoldFlag ? "fold_evidence.glsl" : "fold_evidence_off.glsl");
  // Folds alone are bounded by the field whatever the context: a held ray
  // skips by the grid's fold radius in every variant that flags them.
  files.push_back(this->Skipping || this->FoldFlag ? "empty_space_skipping.glsl"
                                                   : "empty_space_skipping_off.glsl");
  if (this->StaticContext)
  {
    if (this->Overlay || this->Smear)
    {
      files.push_back(this->Overlay ? "overlay.glsl" : "overlay_off.glsl");
      files.push_back(this->Smear ? "smear.glsl" : "smear_off.glsl");
      files.push_back("dynamic_context.glsl");
    }
    else
    {
      files.push_back("dynamic_context_off.glsl");
    }
    files.push_back(
      this->ScalarGradientTexture ? "scalar_gradient_texture.glsl" : "scalar_gradient.glsl");
    files.push_back("deformation_sample_context.glsl");
  }
  else
  {
    files.push_back("deformation_sample.glsl");
  }
  return files;
}

bool vtkDeformationShaderVariant::InjectInto(std::string& fragmentShader, std::string* error) const
{
  std::string message;
  const std::string composed =
    vtkDeformationShaderLibrary::Compose(this->GetShaderFiles(), &message);
  if (composed.empty())
  {
    if (error)
    {
      *error = message;
    }
    return false;
  }
  const std::vector<Interface::Tag> missing = Interface::MissingTags(fragmentShader);
  if (!missing.empty())
  {
    if (error)
    {
      *error = std::string("VTK's ray-cast shader has no ") + missing.front().Name +
        ", where DeformCast puts " + missing.front().Purpose + " (README: VTK's ray caster)";
    }
    return false;
  }
  std::string prototypes, definitions;
  vtkDeformationShaderLibrary::SplitDefinitions(composed, prototypes, definitions);
  Splice(fragmentShader, Interface::DeclarationTag, prototypes, true);
  // After all of VTK's functions, the shader's main among them, so that
  // VTK's globals are assigned in the source before DeformCast's code reads
  // them.
  fragmentShader += "\n" + definitions;
  Splice(fragmentShader, Interface::RayInitTag,
    "initializeRayToField();\ninitializeFolds();\ninitializeFoldEvidence();\n"
    "initializeSkipping();",
    true);
  // Without a scalar volume VTK's own sample would only fetch the proxy
  // volume that bounds the rays: the tag goes, and VTK's code with it.
  // An empty block skips its steps, VTK's sample included (with contours
  // only a held ray skips, by the fold radius); a held ray gathers folds
  // alone.
  Splice(fragmentShader, Interface::SampleTag,
    std::string("if (!") +
      (this->Skipping ? "skipEmptySpace(holdingSaturatedRay())"
                      : "(holdingSaturatedRay() && skipEmptySpace(true))") +
      " && !gatherFoldEvidenceOnly())\n{\n  compositeDeformationSample();\n}",
    this->ScalarContext);
  Splice(fragmentShader, Interface::TerminationTag, "holdSaturatedRay();", true);
  Splice(fragmentShader, Interface::RayExitTag, "releaseHeldRay();\nshowFolds();", true);
  return true;
}

bool vtkDeformationShaderVariant::operator==(const vtkDeformationShaderVariant& other) const
{
  return this->Focus == other.Focus && this->LimbDarkening == other.LimbDarkening &&
    this->FoldFlag == other.FoldFlag && this->ScalarContext == other.ScalarContext &&
    this->StaticContext == other.StaticContext && this->Overlay == other.Overlay &&
    this->Smear == other.Smear && this->Stripes == other.Stripes &&
    this->Lighting == other.Lighting && this->Skipping == other.Skipping &&
    this->DigitalFolds == other.DigitalFolds &&
    this->ScalarGradientTexture == other.ScalarGradientTexture &&
    this->BSplineFiltered == other.BSplineFiltered;
}
