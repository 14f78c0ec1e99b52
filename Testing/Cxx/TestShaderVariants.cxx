// What each scene compiles: without a scalar volume no context code at all
// (no read of VTK's volume texture, no contour uniform), with one the
// contours by default and VTK's own transfer-function sample only on
// request, the overlay and the smear only with contours (either or both as the
// dynamic context style; neither compiles no dynamic context code); every enumerated variant has a
// name of its own, and injection keeps VTK's own sample only for the
// transfer-function style.
#include "DeformCastTesting.h"
#include "vtkDeformationShaderLibrary.h"
#include "vtkDeformationShaderVariant.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkNew.h>

#include <set>
#include <string>

namespace
{
std::string Composed(const vtkDeformationShaderVariant& variant)
{
  std::string error;
  return vtkDeformationShaderLibrary::Compose(variant.GetShaderFiles(), &error);
}

bool Has(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

int TestShaderVariants(int, char*[])
{
  vtkNew<vtkDeformationVolumeProperty> property;
  property->OverlayOn();
  const vtkDeformationShaderVariant alone =
    vtkDeformationShaderVariant::FromProperty(property, false);
  DC_CHECK(!alone.StaticContext && !alone.Overlay && !alone.ScalarContext);
  const std::string aloneCode = Composed(alone);
  DC_CHECK(!aloneCode.empty());
  DC_CHECK(
    !Has(aloneCode, "in_volume") && !Has(aloneCode, "dc_contour") && !Has(aloneCode, "dc_morph"));

  property->OverlayOff();
  const vtkDeformationShaderVariant context =
    vtkDeformationShaderVariant::FromProperty(property, true);
  DC_CHECK(context.StaticContext && !context.Overlay && !context.ScalarContext);
  const std::string contextCode = Composed(context);
  DC_CHECK(Has(contextCode, "contournessAt") && Has(contextCode, "strongestMode"));
  DC_CHECK(!Has(contextCode, "dc_overlayMorph") && !Has(contextCode, "dc_smear"));
  DC_CHECK(!Has(contextCode, "dc_dynamicContextInterest"));

  property->OverlayOn();
  property->ScalarTransferFunctionOn();
  const vtkDeformationShaderVariant both =
    vtkDeformationShaderVariant::FromProperty(property, true);
  DC_CHECK(both.StaticContext && both.Overlay && both.ScalarContext);
  DC_CHECK(Has(Composed(both), "dc_overlayMorph") && !Has(Composed(both), "dc_smear"));

  property->SmearOn();
  const vtkDeformationShaderVariant smearAndOverlay =
    vtkDeformationShaderVariant::FromProperty(property, true);
  DC_CHECK(smearAndOverlay.Smear && smearAndOverlay.Overlay);
  const std::string smearAndOverlayCode = Composed(smearAndOverlay);
  DC_CHECK(
    Has(smearAndOverlayCode, "dc_smearNoise") && Has(smearAndOverlayCode, "dc_overlayMorph"));
  property->OverlayOff();
  const vtkDeformationShaderVariant smear =
    vtkDeformationShaderVariant::FromProperty(property, true);
  DC_CHECK(smear.Smear && !smear.Overlay && smear != smearAndOverlay);
  const std::string smearCode = Composed(smear);
  DC_CHECK(Has(smearCode, "dc_smearSamples") && Has(smearCode, "dc_dynamicContextInterest"));
  DC_CHECK(!Has(smearCode, "dc_overlayMorph"));
  const vtkDeformationShaderVariant smearAlone =
    vtkDeformationShaderVariant::FromProperty(property, false);
  DC_CHECK(!smearAlone.Smear && !Has(Composed(smearAlone), "dc_smear"));
  property->OverlayOn();
  property->StaticContextOff();
  DC_CHECK(!vtkDeformationShaderVariant::FromProperty(property, true).Overlay);
  DC_CHECK(!vtkDeformationShaderVariant::FromProperty(property, true).Smear);

  // Stripes and lighting off compile neither the focus's gradient nor their
  // uniforms; on, each brings its own.
  vtkNew<vtkDeformationVolumeProperty> plain;
  const std::string plainCode = Composed(vtkDeformationShaderVariant::FromProperty(plain, true));
  DC_CHECK(!Has(plainCode, "focusMeasureGradient") && !Has(plainCode, "dc_stripe") &&
    !Has(plainCode, "dc_light"));
  plain->StripesOn();
  const vtkDeformationShaderVariant striped =
    vtkDeformationShaderVariant::FromProperty(plain, true);
  DC_CHECK(striped.Stripes && !striped.Lighting);
  const std::string stripedCode = Composed(striped);
  DC_CHECK(Has(stripedCode, "focusMeasureGradient") && Has(stripedCode, "dc_stripeWidth") &&
    !Has(stripedCode, "dc_light"));
  plain->StripesOff();
  plain->LightingOn();
  const vtkDeformationShaderVariant lit = vtkDeformationShaderVariant::FromProperty(plain, false);
  DC_CHECK(lit.Lighting && !lit.Stripes);
  const std::string litCode = Composed(lit);
  DC_CHECK(Has(litCode, "focusMeasureGradient") && Has(litCode, "dc_lightingCoefficients") &&
    !Has(litCode, "dc_stripe"));

  std::set<std::string> names;
  for (const vtkDeformationShaderVariant& variant : vtkDeformationShaderVariant::Enumerate())
  {
    names.insert(variant.GetName());
    DC_CHECK(!Composed(variant).empty());
  }
  std::cout << names.size() << " variants\n";
  DC_CHECK(names.size() == vtkDeformationShaderVariant::Enumerate().size());
  // Focus (three, and the exact B-spline's reads node by node or
  // filtered), limb, folds (none, central, digital), stripes, lighting,
  // then with VTK's scalar or without it: none, skipping, or four of
  // contours (which do not skip), each live or from the scalar gradient's
  // texture.
  DC_CHECK(names.size() == (3 + 2) * 2 * 3 * 2 * 2 * 2 * (2 + 2 * 4));

  // ANALYTIC draws a B-spline chain live, read node by node unless
  // filtering is asked for a cubic; without a chain it reads the texture.
  vtkNew<vtkDeformationVolumeProperty> analytic;
  analytic->SetDerivativeMethod(vtkDeformationMeasures::ANALYTIC);
  using FocusKind = vtkDeformationShaderVariant::FocusKind;
  DC_CHECK(vtkDeformationShaderVariant::FromProperty(analytic, false, true).Focus ==
    FocusKind::GrowthMeasureTexture);
  DC_CHECK(vtkDeformationShaderVariant::FromProperty(analytic, false).Focus ==
    vtkDeformationShaderVariant::FromProperty(property, false).Focus);
  const vtkDeformationShaderVariant nodes =
    vtkDeformationShaderVariant::FromProperty(analytic, false, true, 3);
  DC_CHECK(nodes.Focus == FocusKind::GrowthBSpline && !nodes.BSplineFiltered);
  DC_CHECK(Has(Composed(nodes), "texelFetch(dc_bsplineCoefficients") &&
    !Has(Composed(nodes), "dc_field, fieldTexture + "));
  analytic->BSplineFilteringOn();
  DC_CHECK(vtkDeformationShaderVariant::FromProperty(analytic, false, true, 3).BSplineFiltered);
  DC_CHECK(!vtkDeformationShaderVariant::FromProperty(analytic, false, true, 2).BSplineFiltered);
  DC_CHECK(Has(Composed(vtkDeformationShaderVariant::FromProperty(analytic, false, true, 3)),
    "bsplineFilteredSum"));
  analytic->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE);
  DC_CHECK(vtkDeformationShaderVariant::FromProperty(analytic, false, true, 3).Focus ==
    FocusKind::GrowthMeasureTexture);

  // The lit focus from a measure texture reads its normal from it; live,
  // from six more samples of the measure.
  DC_CHECK(Has(litCode, "texture(dc_measures, fieldTexture).gba"));
  plain->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_LIVE);
  const std::string liveLitCode = Composed(vtkDeformationShaderVariant::FromProperty(plain, false));
  DC_CHECK(!Has(liveLitCode, ".gba") && Has(liveLitCode, "focusMeasure(fieldTexture + dx)"));
  plain->SetGrowthStorage(vtkDeformationVolumeProperty::GROWTH_AUTOMATIC);

  // Contours read s and grad s from the scalar gradient's texture unless
  // told to read live.
  plain->SetStaticContext(true);
  const vtkDeformationShaderVariant contours =
    vtkDeformationShaderVariant::FromProperty(plain, true);
  DC_CHECK(contours.ScalarGradientTexture && Has(Composed(contours), "dc_scalarGradient") &&
    !Has(Composed(contours), "scalarIndexDerivative"));
  plain->SetScalarGradientStorage(vtkDeformationVolumeProperty::SCALAR_GRADIENT_LIVE);
  const vtkDeformationShaderVariant liveContours =
    vtkDeformationShaderVariant::FromProperty(plain, true);
  DC_CHECK(!liveContours.ScalarGradientTexture &&
    !Has(Composed(liveContours), "dc_scalarGradient") &&
    Has(Composed(liveContours), "scalarIndexDerivative"));
  plain->SetScalarGradientStorage(vtkDeformationVolumeProperty::SCALAR_GRADIENT_AUTOMATIC);

  // The digital criterion: its mask in the variant that asks for it alone.
  plain->SetStripes(false);
  plain->SetLighting(false);
  plain->SetFoldCriterion(vtkDeformationVolumeProperty::FOLD_DIGITAL);
  const vtkDeformationShaderVariant digital =
    vtkDeformationShaderVariant::FromProperty(plain, false);
  DC_CHECK(digital.DigitalFolds && Has(Composed(digital), "dc_digitalFolds"));
  plain->SetShowFolds(false);
  DC_CHECK(!vtkDeformationShaderVariant::FromProperty(plain, false).DigitalFolds);
  plain->SetShowFolds(true);
  plain->SetFoldCriterion(vtkDeformationVolumeProperty::FOLD_CENTRAL);
  const vtkDeformationShaderVariant central =
    vtkDeformationShaderVariant::FromProperty(plain, false);
  DC_CHECK(!central.DigitalFolds && !Has(Composed(central), "dc_digitalFolds"));

  const std::string tags = "//VTK::DepthPeeling::Dec\n//VTK::Shading::Init\n"
                           "//VTK::Shading::Impl\n//VTK::Terminate::Impl\n"
                           "//VTK::Shading::Exit\n";
  std::string withoutVtkSample = tags, withVtkSample = tags;
  DC_CHECK(context.InjectInto(withoutVtkSample, nullptr));
  DC_CHECK(both.InjectInto(withVtkSample, nullptr));
  DC_CHECK(!Has(withoutVtkSample, "//VTK::Shading::Impl"));
  DC_CHECK(Has(withVtkSample, "//VTK::Shading::Impl"));
  // Prototypes at the declaration tag, bodies after all of VTK's code.
  const size_t prototype = withVtkSample.find("void compositeDeformationSample();");
  const size_t body = withVtkSample.find("void compositeDeformationSample()\n{");
  DC_CHECK(prototype < withVtkSample.find("//VTK::DepthPeeling::Dec"));
  DC_CHECK(body != std::string::npos && body > withVtkSample.find("//VTK::Shading::Exit"));
  // A template without a tag is refused, naming it.
  std::string noExit = "//VTK::DepthPeeling::Dec\n//VTK::Shading::Init\n"
                       "//VTK::Shading::Impl\n//VTK::Terminate::Impl\n";
  std::string error;
  DC_CHECK(!both.InjectInto(noExit, &error));
  std::cout << error << "\n";
  DC_CHECK(Has(error, "has no //VTK::Shading::Exit, where DeformCast puts the folds"));

  // Skipping: on by default for the focus alone and beside VTK's scalar
  // (whose opacity the skip grid bounds), never with contours.
  const vtkDeformationShaderVariant focusAlone =
    vtkDeformationShaderVariant::FromProperty(property, false);
  DC_CHECK(focusAlone.Skipping && Has(Composed(focusAlone), "dc_skipGrid"));
  DC_CHECK(!context.Skipping && !both.Skipping);
  property->StaticContextOff();
  property->ScalarTransferFunctionOn();
  const vtkDeformationShaderVariant scalarAlone =
    vtkDeformationShaderVariant::FromProperty(property, true);
  DC_CHECK(scalarAlone.ScalarContext && scalarAlone.Skipping);
  DC_CHECK(Has(scalarAlone.GetName(), "+scalar+skip"));
  property->EmptySpaceSkippingOff();
  DC_CHECK(!vtkDeformationShaderVariant::FromProperty(property, false).Skipping);
  return deformcast_testing::Result();
}
