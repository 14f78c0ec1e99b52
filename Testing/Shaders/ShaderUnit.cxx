// deformcast-shader-unit: prints one fragment-shader translation unit for
// glslangValidator: #version, VTK's interface stub, a Shaders/ file with its
// requirements, an optional extra snippet and an empty main, completed as
// the mapper completes VTK's finished shader (the eye position).
#include "vtkDeformationRaycasterInterface.h"
#include "vtkDeformationShaderLibrary.h"

#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
bool ReadFile(const std::string& path, std::string& text)
{
  std::ifstream file(path);
  std::ostringstream buffer;
  buffer << file.rdbuf();
  text = buffer.str();
  return static_cast<bool>(file);
}
}

int main(int argc, char* argv[])
{
  std::string shader, interfacePath, extraPath;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--interface" && i + 1 < argc)
    {
      interfacePath = argv[++i];
    }
    else if (argument == "--extra" && i + 1 < argc)
    {
      extraPath = argv[++i];
    }
    else
    {
      shader = argument;
    }
  }
  std::string interfaceText, extraText, error;
  if (shader.empty() || !ReadFile(interfacePath, interfaceText) ||
    (!extraPath.empty() && !ReadFile(extraPath, extraText)))
  {
    std::cerr << "usage: deformcast-shader-unit --interface FILE [--extra FILE] SHADER.glsl\n";
    return 2;
  }
  const std::string composed = vtkDeformationShaderLibrary::Compose({ shader }, &error);
  if (composed.empty())
  {
    std::cerr << error << "\n";
    return 2;
  }
  std::string unit =
    "#version 150 core\n" + interfaceText + composed + extraText + "void main()\n{\n}\n";
  if (!vtkDeformationRaycasterInterface::Complete(unit, &error))
  {
    std::cerr << interfacePath << ": " << error << "\n";
    return 2;
  }
  std::cout << unit;
  return 0;
}
