// libFuzzer target: one file of the format named by DEFORMCAST_FUZZ_EXTENSION
// (".mha" or ".nii"), read through vtkDeformationIO as the command line
// reads --field. It passes when every input either reads or is refused with
// a message: a crash, a sanitizer report, or a read that returns neither is
// a finding. scripts/fuzz.sh builds and runs it.
#include "vtkDeformationIO.h"

#include <vtkImageData.h>
#include <vtkObject.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
std::string InputPath()
{
  const char* directory = std::getenv("DEFORMCAST_FUZZ_DIR");
  return std::string(directory ? directory : "/tmp") + "/deformcast-fuzz-" +
    std::to_string(getpid()) + DEFORMCAST_FUZZ_EXTENSION;
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // VTK's readers report to vtkOutputWindow; vtkDeformationIO turns what
  // they report into its error, so the printing only slows the run.
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = InputPath();
  if (std::FILE* file = std::fopen(path.c_str(), "wb"))
  {
    std::fwrite(data, 1, size, file);
    std::fclose(file);
  }
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  if (!image == error.empty())
  {
    std::abort(); // a read must give an image or say why not
  }
  return 0;
}
