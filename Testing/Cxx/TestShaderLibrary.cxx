// The shader library composes requirements first, each file once, and
// reports unknown files instead of composing half a shader.
#include "DeformViewTesting.h"
#include "vtkDeformationShaderLibrary.h"

#include <algorithm>

int TestShaderLibrary(int, char*[])
{
  const std::vector<std::string> names = vtkDeformationShaderLibrary::GetFileNames();
  DV_CHECK(std::find(names.begin(), names.end(), "growth.glsl") != names.end());
  DV_CHECK(std::is_sorted(names.begin(), names.end()));
  for (const std::string& name : names)
  {
    DV_CHECK(!vtkDeformationShaderLibrary::GetSource(name).empty());
    std::string error;
    DV_CHECK(!vtkDeformationShaderLibrary::Compose({ name }, &error).empty());
    DV_CHECK(error.empty());
  }

  std::string error;
  const std::string twice =
    vtkDeformationShaderLibrary::Compose({ "growth.glsl", "growth.glsl" }, &error);
  DV_CHECK(twice.find("float growth(") == twice.rfind("float growth("));

  DV_CHECK(vtkDeformationShaderLibrary::Compose({ "no_such_file.glsl" }, &error).empty());
  DV_CHECK(error.find("no_such_file.glsl") != std::string::npos);
  DV_CHECK(vtkDeformationShaderLibrary::GetSource("no_such_file.glsl").empty());
  return deformview_testing::Result();
}
