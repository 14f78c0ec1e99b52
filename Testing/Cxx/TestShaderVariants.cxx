// What each scene compiles: without a scalar volume no context code at all
// (no read of VTK's volume texture, no contour uniform), with one the
// contours by default and VTK's own transfer-function sample only on
// request, the overlay only with contours; every enumerated variant has a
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
  DC_CHECK(!Has(contextCode, "dc_overlayMorph"));

  property->OverlayOn();
  property->ScalarTransferFunctionOn();
  const vtkDeformationShaderVariant both =
    vtkDeformationShaderVariant::FromProperty(property, true);
  DC_CHECK(both.StaticContext && both.Overlay && both.ScalarContext);
  DC_CHECK(Has(Composed(both), "dc_overlayMorph"));
  property->StaticContextOff();
  DC_CHECK(!vtkDeformationShaderVariant::FromProperty(property, true).Overlay);

  std::set<std::string> names;
  for (const vtkDeformationShaderVariant& variant : vtkDeformationShaderVariant::Enumerate())
  {
    names.insert(variant.GetName());
    DC_CHECK(!Composed(variant).empty());
  }
  std::cout << names.size() << " variants\n";
  DC_CHECK(names.size() == vtkDeformationShaderVariant::Enumerate().size());
  DC_CHECK(names.size() == 3 * 2 * 2 * 2 * 3);

  const std::string tags = "//VTK::DepthPeeling::Dec\n//VTK::Shading::Init\n"
                           "//VTK::Shading::Impl\n//VTK::Shading::Exit\n";
  std::string withoutVtkSample = tags, withVtkSample = tags;
  DC_CHECK(context.InjectInto(withoutVtkSample, nullptr));
  DC_CHECK(both.InjectInto(withVtkSample, nullptr));
  DC_CHECK(!Has(withoutVtkSample, "//VTK::Shading::Impl"));
  DC_CHECK(Has(withVtkSample, "//VTK::Shading::Impl"));
  return deformcast_testing::Result();
}
