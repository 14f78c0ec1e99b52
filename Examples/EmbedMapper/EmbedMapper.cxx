// Placeholder consumer until the mapper lands: links the module and uses it.
#include "vtkDeformationShaderLibrary.h"

#include <fstream>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: EmbedMapper OUT.png\n";
    return 2;
  }
  std::ofstream(argv[1]) << vtkDeformationShaderLibrary::GetSource("growth.glsl");
  return 0;
}
