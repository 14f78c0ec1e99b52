// The shader library composes requirements first, each file once, and
// reports unknown files instead of composing half a shader.
#include "DeformCastTesting.h"
#include "vtkDeformationShaderLibrary.h"

#include <algorithm>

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
  }

  std::string error;
  const std::string twice =
    vtkDeformationShaderLibrary::Compose({ "growth.glsl", "growth.glsl" }, &error);
  DC_CHECK(twice.find("float growth(") == twice.rfind("float growth("));

  DC_CHECK(vtkDeformationShaderLibrary::Compose({ "no_such_file.glsl" }, &error).empty());
  DC_CHECK(error.find("no_such_file.glsl") != std::string::npos);
  DC_CHECK(vtkDeformationShaderLibrary::GetSource("no_such_file.glsl").empty());
  return deformcast_testing::Result();
}
