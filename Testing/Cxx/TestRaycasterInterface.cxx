// What DeformCast's splice takes from VTK's ray caster is there in the VTK
// this build runs on: plain VTK (no DeformCast) draws one frame, and the
// fragment shader template it composes (before its substitutions) has every
// tag of vtkDeformationRaycasterInterface, the finished shader every name
// and an eye position. A VTK release that drops one fails here, naming it
// (the README's "VTK's ray caster" lists them). And the eye position is
// read from what a finished shader holds: VTK 9.1's assignment to
// g_eyePosObj, VTK 9.6's uniform in_eyePosObjs (which still declares the
// global), neither.
#include "DeformCastPlainVtkScene.h"
#include "DeformCastTesting.h"
#include "vtkDeformationRaycasterInterface.h"

#include <vtkObjectFactory.h>
#include <vtkVersion.h>
#include <vtkVolumeProperty.h>

namespace
{
/// Keeps the fragment shader VTK composes, before and after its own
/// substitutions.
class ShaderCapture : public vtkOpenGLRenderPass
{
public:
  static ShaderCapture* New();
  vtkTypeMacro(ShaderCapture, vtkOpenGLRenderPass);
  void Render(const vtkRenderState*) override {}
  bool PreReplaceShaderValues(
    std::string&, std::string&, std::string& fragment, vtkAbstractMapper*, vtkProp*) override
  {
    this->Template = fragment;
    return true;
  }
  bool PostReplaceShaderValues(
    std::string&, std::string&, std::string& fragment, vtkAbstractMapper*, vtkProp*) override
  {
    this->Finished = fragment;
    return true;
  }
  std::string Template, Finished;

protected:
  ShaderCapture() = default;
};
vtkStandardNewMacro(ShaderCapture);

std::string Joined(const std::vector<std::string>& names)
{
  std::string joined;
  for (const std::string& name : names)
  {
    joined += (joined.empty() ? "" : ", ") + name;
  }
  return joined;
}
}

int TestRaycasterInterface(int, char*[])
{
  using Interface = vtkDeformationRaycasterInterface;
  const std::string vtk = std::string("VTK ") + vtkVersion::GetVTKVersion();
  for (bool shade : { false, true })
  {
    vtkNew<ShaderCapture> capture;
    DeformCastPlainVtkScene plain(capture);
    plain.Volume->GetProperty()->SetShade(shade);
    plain.Window->Render();
    DC_CHECK(!capture->Template.empty() && !capture->Finished.empty());
    for (const Interface::Tag& tag : Interface::MissingTags(capture->Template))
    {
      std::cerr << vtk << "'s ray-cast shader template has no " << tag.Name
                << ", where DeformCast puts " << tag.Purpose << " (README: VTK's ray caster)\n";
      ++deformcast_testing::FailureCount();
    }
    const std::vector<std::string> names = Interface::MissingNames(capture->Finished);
    if (!names.empty())
    {
      std::cerr << vtk << "'s ray-cast shader has no " << Joined(names)
                << ", which DeformCast's shaders read (README: VTK's ray caster)\n";
      ++deformcast_testing::FailureCount();
    }
    const std::string eye = Interface::EyePosition(capture->Finished);
    std::cout << vtk << (shade ? ", shaded" : ", unshaded") << ": the eye position is "
              << (eye.empty() ? "nowhere" : eye) << "\n";
    DC_CHECK(!eye.empty());
  }

  const std::string vtk91 = "vec4 g_eyePosObj;\nvoid main()\n{\n  g_eyePosObj = "
                            "in_inverseVolumeMatrix[0] * vec4(in_cameraPos, 1.0);\n}\n";
  const std::string vtk96 = "uniform vec3 in_eyePosObjs[1];\nvec4 g_eyePosObj;\n"
                            "void main()\n{\n  bool same = g_eyePosObj == vec4(0.0);\n}\n";
  const std::string neither = "vec4 g_eyePosObj;\nvoid main()\n{\n}\n";
  DC_CHECK(Interface::EyePosition(vtk91) == "g_eyePosObj.xyz");
  DC_CHECK(Interface::EyePosition(vtk96) == "in_eyePosObjs[0]");
  DC_CHECK(Interface::EyePosition(neither).empty());
  std::string completed = vtk96, error;
  DC_CHECK(Interface::Complete(completed, &error) &&
    completed.find("vec3 eyePositionInDataset()\n{\n  return in_eyePosObjs[0];\n}") !=
      std::string::npos);
  std::string unknown = neither;
  DC_CHECK(!Interface::Complete(unknown, &error) && unknown == neither);
  std::cout << "without an eye position: " << error << "\n";
  DC_CHECK(error.find("holds no eye position") != std::string::npos);
  return deformcast_testing::Result();
}
