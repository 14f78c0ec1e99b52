// The shader library composes requirements first, each file once, and
// reports unknown files instead of composing half a shader. Split, every
// file's functions leave their bodies to the definitions and their
// prototypes (one line or several) to the declarations, with everything
// else.
#include "DeformCastTesting.h"
#include "vtkDeformationShaderLibrary.h"

#include <algorithm>
#include <sstream>

namespace
{
int Lines(const std::string& text, const std::string& line)
{
  std::istringstream lines(text);
  int count = 0;
  for (std::string each; std::getline(lines, each);)
  {
    count += each == line;
  }
  return count;
}
}

int TestShaderLibrary(int, char*[])
{
  const std::vector<std::string> names = vtkDeformationShaderLibrary::GetFileNames();
  DC_CHECK(std::find(names.begin(), names.end(), "growth.glsl") != names.end());
  DC_CHECK(std::is_sorted(names.begin(), names.end()));
  for (const std::string& name : names)
  {
    DC_CHECK(!vtkDeformationShaderLibrary::GetSource(name).empty());
    std::string error;
    DC_CHECK(!vtkDeformationShaderLibrary::Compose({ name }, &error).empty());
    DC_CHECK(error.empty());
    const std::string composed = vtkDeformationShaderLibrary::Compose({ name }, &error);
    std::string declarations, definitions;
    vtkDeformationShaderLibrary::SplitDefinitions(composed, declarations, definitions);
    DC_CHECK(Lines(declarations, "{") == 0 && Lines(declarations, "}") == 0);
    DC_CHECK(Lines(definitions, "{") == Lines(composed, "{"));
    DC_CHECK(definitions.find("uniform ") == std::string::npos);
  }
  std::string lightingDeclarations, lightingDefinitions;
  vtkDeformationShaderLibrary::SplitDefinitions(
    vtkDeformationShaderLibrary::Compose({ "lighting.glsl" }, nullptr), lightingDeclarations,
    lightingDefinitions);
  const std::string phong = "vec3 phong(vec3 color, vec3 normal, vec3 towardsLight, vec3 "
                            "towardsViewer, vec4 coefficients,\n  vec3 lightColor)";
  DC_CHECK(lightingDeclarations.find(phong + ";\n") != std::string::npos);
  DC_CHECK(lightingDefinitions.find(phong + "\n{\n") != std::string::npos);
  DC_CHECK(lightingDeclarations.find("uniform vec4 dc_lightingCoefficients;") != std::string::npos);

  std::string error;
  const std::string twice =
    vtkDeformationShaderLibrary::Compose({ "growth.glsl", "growth.glsl" }, &error);
  DC_CHECK(twice.find("float growth(") == twice.rfind("float growth("));

  DC_CHECK(vtkDeformationShaderLibrary::Compose({ "no_such_file.glsl" }, &error).empty());
  DC_CHECK(error.find("no_such_file.glsl") != std::string::npos);
  DC_CHECK(vtkDeformationShaderLibrary::GetSource("no_such_file.glsl").empty());
  return deformcast_testing::Result();
}
