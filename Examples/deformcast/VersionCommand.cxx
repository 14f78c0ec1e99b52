// deformcast --version: DeformCast's version, the VTK it was built against
// and runs with, and the OpenGL renderer it finds (llvmpipe's frames are
// not a GPU's), for a bug report.
#include "CommandLine.h"

#include "vtkDeformationHeadlessRendering.h"
#include "vtkDeformationVersion.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkVersion.h>

#include <iostream>
#include <sstream>

namespace deformcast
{
namespace
{
/// What follows @a key in @a line, without leading blanks; empty without it.
std::string After(const std::string& line, const std::string& key)
{
  const size_t at = line.find(key);
  if (at == std::string::npos)
  {
    return "";
  }
  const size_t start = line.find_first_not_of(' ', at + key.size());
  return start == std::string::npos ? "" : line.substr(start);
}

/// "renderer, version" from an offscreen window, or why there is none.
std::string Renderer()
{
  std::string problem;
  if (!vtkDeformationHeadlessRendering::Prepare(&problem))
  {
    return "none: " + problem;
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(8, 8);
  window->Render();
  std::string renderer, version;
  std::istringstream lines(window->ReportCapabilities());
  for (std::string line; std::getline(lines, line);)
  {
    renderer = renderer.empty() ? After(line, "OpenGL renderer string:") : renderer;
    version = version.empty() ? After(line, "OpenGL version string:") : version;
  }
  return renderer.empty() ? "none: no OpenGL context" : renderer + ", OpenGL " + version;
}
}

int RunVersion()
{
  std::cout << "deformcast " << vtkDeformationVersion::GetVersion() << "\n"
            << "VTK " << vtkVersion::GetVTKVersion() << " (built against "
            << vtkDeformationVersion::GetBuildVTKVersion() << ")\n"
            << "renderer: " << Renderer() << "\n";
  return 0;
}
}
