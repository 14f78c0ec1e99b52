// The fuzzers' committed corpus (Testing/Fuzz/corpus: seeds and the inputs
// fuzzing found) and the files that crash libraries beneath the readers
// (Testing/Fuzz/damaged: HDF5 1.10 itself crashes on these, kept out of the
// corpus since an in-process fuzzing build would stop on them) replayed
// through the readers the fuzz targets drive: every
// MetaImage and NIfTI file through vtkDeformationIO::Read, every elastix,
// ITK text, HDF5 and MATLAB transform file through
// vtkDeformationTransformReader. Each must read, or be refused with one line
// of message: under the sanitizers (scripts/sanitize.sh) a past finding
// that came back would fail here.
//   DeformCastCxxTests TestFuzzCorpus FUZZ_DIR
#include "DeformCastTesting.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationTransformReader.h"

#include "vtkAbstractTransform.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <vtksys/Directory.hxx>

#include <iostream>
#include <string>

namespace
{
/// The reading of @a path as the fuzz target of @a format reads it: a message or a result.
bool ReadOrRefuse(const std::string& format, const std::string& path)
{
  if (format == "mha" || format == "nii")
  {
    std::string error;
    vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
    return !image != error.empty() && error.find('\n') == std::string::npos;
  }
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName(path.c_str());
  reader->SetMemoryBudget(1 << 26);
  const bool read = reader->Update() != 0;
  if (read)
  {
    const double point[3] = { 1.0, -2.0, 3.0 };
    double moved[3], jacobian[3][3];
    reader->GetTransform()->InternalTransformDerivative(point, moved, jacobian);
  }
  const std::string message = reader->GetErrorMessage();
  return read == message.empty() && message.find('\n') == std::string::npos;
}
}

int TestFuzzCorpus(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestFuzzCorpus FUZZ_DIR\n";
    return EXIT_FAILURE;
  }
  vtkObject::GlobalWarningDisplayOff();
  int files = 0;
  for (const std::string relative : { "corpus/mha", "corpus/nii", "corpus/txt", "corpus/tfm",
         "corpus/h5", "corpus/mat", "damaged/h5" })
  {
    const std::string folder = std::string(argv[1]) + "/" + relative;
    const std::string format = folder.substr(folder.rfind('/') + 1);
    vtksys::Directory listing;
    DC_CHECK(listing.Load(folder));
    for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
    {
      const std::string name = listing.GetFile(i);
      if (name[0] == '.')
      {
        continue;
      }
      // The readers go by extension, as the fuzz targets' files do.
      const std::string path = folder + "/" + name;
      const bool named = name.size() > format.size() &&
        name.compare(name.size() - format.size() - 1, format.size() + 1, "." + format) == 0;
      if (!named)
      {
        std::cerr << path << ": a corpus file must end in ." << format << "\n";
        ++deformcast_testing::FailureCount();
        continue;
      }
      ++files;
      if (!ReadOrRefuse(format, path))
      {
        std::cerr << path << ": neither read nor refused with one line\n";
        ++deformcast_testing::FailureCount();
      }
    }
  }
  std::cout << files << " corpus files replayed\n";
  return deformcast_testing::Result();
}
