// libFuzzer target: one transform file of the format named by
// DEFORMCAST_FUZZ_EXTENSION (".txt" elastix parameter files, ".tfm" ITK
// text, ".h5" ITK HDF5, ".mat" MATLAB v4), read through
// vtkDeformationTransformReader as --transform reads it. It passes when
// every input either reads (and its transform evaluates) or is refused with
// a message: a crash, a sanitizer report, or a read that gives neither is a
// finding. scripts/fuzz.sh builds and runs it.
#include "vtkDeformationTransformReader.h"

#include <vtkAbstractTransform.h>
#include <vtkImageData.h>
#include <vtkNew.h>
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
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName(path.c_str());
  // A grid is only described, never allocated, while reading: a small
  // budget keeps the fuzzer's grids cheap all the same.
  reader->SetMemoryBudget(1 << 26);
  const bool read = reader->Update() != 0;
  if (read == (reader->GetErrorMessage()[0] != '\0'))
  {
    std::abort(); // a read must give a transform or say why not
  }
  if (read)
  {
    double point[3] = { 1.0, -2.0, 3.0 }, moved[3], jacobian[3][3];
    reader->GetTransform()->InternalTransformDerivative(point, moved, jacobian);
  }
  return 0;
}
