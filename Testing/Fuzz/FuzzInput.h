// What every fuzz target does around its reader: VTK's warnings silenced
// (the readers turn them into their error, so printing only slows the run),
// and each input written to a file of the target's format, one per process.
#ifndef FuzzInput_h
#define FuzzInput_h

#include <vtkObject.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace fuzz_input
{
inline void Initialize()
{
  vtkObject::GlobalWarningDisplayOff();
}

/// The file that holds @a data, named with DEFORMCAST_FUZZ_EXTENSION under DEFORMCAST_FUZZ_DIR.
inline const std::string& Write(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = []
  {
    const char* directory = std::getenv("DEFORMCAST_FUZZ_DIR");
    return std::string(directory ? directory : "/tmp") + "/deformcast-fuzz-" +
      std::to_string(getpid()) + DEFORMCAST_FUZZ_EXTENSION;
  }();
  if (std::FILE* file = std::fopen(path.c_str(), "wb"))
  {
    std::fwrite(data, 1, size, file);
    std::fclose(file);
  }
  return path;
}
}

#endif
