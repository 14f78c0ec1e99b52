// libFuzzer target: one file of the format named by DEFORMCAST_FUZZ_EXTENSION
// (".mha" or ".nii"), read through vtkDeformationIO as the command line
// reads --field. It passes when every input either reads or is refused with
// a message: a crash, a sanitizer report, or a read that returns neither is
// a finding. scripts/fuzz.sh builds and runs it.
#include "FuzzInput.h"
#include "vtkDeformationIO.h"

#include <vtkImageData.h>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  fuzz_input::Initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image =
    vtkDeformationIO::Read(fuzz_input::Write(data, size), error);
  if (!image == error.empty())
  {
    std::abort(); // a read must give an image or say why not
  }
  return 0;
}
