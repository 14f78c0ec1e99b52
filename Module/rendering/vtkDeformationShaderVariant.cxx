#include "vtkDeformationShaderVariant.h"

#include "vtkDeformationShaderLibrary.h"
#include "vtkDeformationVolumeProperty.h"

namespace
{
const char* const DeclarationTag = "//VTK::DepthPeeling::Dec";
const char* const RayInitTag = "//VTK::Shading::Init";
const char* const SampleTag = "//VTK::Shading::Impl";
const char* const RayExitTag = "//VTK::Shading::Exit";
const char* const TerminationTag = "//VTK::Terminate::Impl";

// Put @a code at the first @a tag, keeping the tag after it or not.
bool Splice(std::string& source, const std::string& tag, const std::string& code, bool keepTag)
{
  const size_t position = source.find(tag);
  if (position == std::string::npos)
  {
    return false;
  }
  source.replace(position, keepTag ? 0 : tag.size(), keepTag ? code + "\n" : code);
  return true;
}
}

vtkDeformationShaderVariant vtkDeformationShaderVariant::FromProperty(
  vtkDeformationVolumeProperty* property, bool scalarConnected)
{
  vtkDeformationShaderVariant variant;
  if (property->GetFocusMeasure() == vtkDeformationVolumeProperty::MAGNITUDE)
  {
    variant.Focus = FocusKind::Magnitude;
  }
  else
  {
    variant.Focus = property->GetGrowthStorageInUse() == vtkDeformationVolumeProperty::GROWTH_LIVE
      ? FocusKind::GrowthCentralDifferences
      : FocusKind::GrowthMeasureTexture;
  }
  variant.LimbDarkening = property->GetLimbDarkening() > 0.0;
  variant.FoldFlag = property->GetShowFolds() != 0;
  variant.ScalarContext = scalarConnected && property->GetScalarTransferFunction();
  variant.StaticContext = scalarConnected && property->GetStaticContext();
  variant.Overlay = variant.StaticContext && property->GetOverlay();
  variant.Smear = variant.StaticContext && property->GetSmear();
  variant.Stripes = property->GetStripes() != 0;
  variant.Lighting = property->GetLighting() != 0;
  // Contours and VTK's transfer functions read the scalar, which the skip
  // grid does not bound.
  variant.Skipping =
    property->GetEmptySpaceSkipping() && !variant.StaticContext && !variant.ScalarContext;
  return variant;
}

std::vector<vtkDeformationShaderVariant> vtkDeformationShaderVariant::Enumerate()
{
  std::vector<vtkDeformationShaderVariant> variants;
  for (FocusKind focus :
    { FocusKind::GrowthCentralDifferences, FocusKind::GrowthMeasureTexture, FocusKind::Magnitude })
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
              if (!scalarContext)
              {
                variants.push_back({ focus, limbDarkening, foldFlag, scalarContext, false, false,
                  false, stripes, lighting, true });
              }
              for (bool overlay : { false, true })
              {
                for (bool smear : { false, true })
                {
                  variants.push_back({ focus, limbDarkening, foldFlag, scalarContext, true,
                    overlay, smear, stripes, lighting, false });
                }
              }
            }
          }
        }
      }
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
  }
  name += this->LimbDarkening ? "+limb" : "";
  name += this->FoldFlag ? "+folds" : "";
  name += this->Stripes ? "+stripes" : "";
  name += this->Lighting ? "+lit" : "";
  name += this->StaticContext ? "+contours" : "";
  name += this->Overlay ? "+overlay" : "";
  name += this->Smear ? "+smear" : "";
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
  }
  files.push_back(this->LimbDarkening ? "limb_darkening.glsl" : "limb_darkening_off.glsl");
  files.push_back(this->FoldFlag ? "fold_flag.glsl" : "fold_flag_off.glsl");
  if (this->Stripes || this->Lighting)
  {
    files.push_back("focus_gradient.glsl");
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
  const std::string declarations =
    vtkDeformationShaderLibrary::Compose(this->GetShaderFiles(), &message);
  if (declarations.empty())
  {
    if (error)
    {
      *error = message;
    }
    return false;
  }
  // Without a scalar volume VTK's own sample would only fetch the proxy
  // volume that bounds the rays: the tag goes, and VTK's code with it.
  // An empty block skips its steps, VTK's sample included (with contours
  // only a held ray skips, by the fold radius); a held ray gathers folds
  // alone.
  const bool injected = Splice(fragmentShader, DeclarationTag, declarations, true) &&
    Splice(fragmentShader, RayInitTag,
      "initializeRayToField();\ninitializeFolds();\ninitializeFoldEvidence();\n"
      "initializeSkipping();",
      true) &&
    Splice(fragmentShader, SampleTag,
      std::string("if (!") +
        (this->Skipping ? "skipEmptySpace(holdingSaturatedRay())"
                        : "(holdingSaturatedRay() && skipEmptySpace(true))") +
        " && !gatherFoldEvidenceOnly())\n{\n  compositeDeformationSample();\n}",
      this->ScalarContext) &&
    Splice(fragmentShader, TerminationTag, "holdSaturatedRay();", true) &&
    Splice(fragmentShader, RayExitTag, "releaseHeldRay();\nshowFolds();", true);
  if (!injected && error)
  {
    *error = "VTK's ray-cast shader lacks one of the tags DeformCast injects at";
  }
  return injected;
}

bool vtkDeformationShaderVariant::operator==(const vtkDeformationShaderVariant& other) const
{
  return this->Focus == other.Focus && this->LimbDarkening == other.LimbDarkening &&
    this->FoldFlag == other.FoldFlag && this->ScalarContext == other.ScalarContext &&
    this->StaticContext == other.StaticContext && this->Overlay == other.Overlay &&
    this->Smear == other.Smear && this->Stripes == other.Stripes &&
    this->Lighting == other.Lighting && this->Skipping == other.Skipping;
}
