// libFuzzer target: one transform file of the format named by
// DEFORMCAST_FUZZ_EXTENSION (".txt" elastix parameter files, ".tfm" ITK
// text, ".h5" ITK HDF5, ".mat" MATLAB v4), read through
// vtkDeformationTransformReader as --transform reads it. It passes when
// every input either reads (and its transform evaluates) or is refused with
// a message: a crash, a sanitizer report, or a read that gives neither is a
// finding. scripts/fuzz.sh builds and runs it.
#include "FuzzInput.h"
#include "vtkDeformationTransformReader.h"

#include <vtkAbstractTransform.h>
#include <vtkNew.h>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  fuzz_input::Initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName(fuzz_input::Write(data, size).c_str());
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
