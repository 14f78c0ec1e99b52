/**
 * @class vtkDeformationShaderLibrary
 * @brief The GLSL files of Shaders/, compiled into the library, and how they
 * combine.
 *
 * Each file holds one concept. A file names the files it builds on in a line
 * `//! requires: a.glsl b.glsl`; Compose() returns the text of the requested
 * files preceded by everything they require, each file once, requirements
 * first. The mapper composes its shader variants with it, the GLSL harness
 * its unit programs, and the glslang check one translation unit per file.
 */
#ifndef vtkDeformationShaderLibrary_h
#define vtkDeformationShaderLibrary_h

#include "DeformCastModule.h" // For export macro

#include <string> // For API
#include <vector> // For API

class DEFORMCAST_EXPORT vtkDeformationShaderLibrary
{
public:
  /// Every file in Shaders/, sorted by name.
  static std::vector<std::string> GetFileNames();

  /// The text of one file; empty when there is no such file.
  static std::string GetSource(const std::string& fileName);

  /// The files @a fileName names in its `//! requires:` line.
  static std::vector<std::string> GetRequirements(const std::string& fileName);

  /**
   * The requested files with their requirements, in dependency order, each
   * once. Sets @a error (and returns an empty string) for an unknown file or
   * a requirement cycle.
   */
  static std::string Compose(const std::vector<std::string>& fileNames, std::string* error);

  /**
   * Compose()'s text in two: @a declarations holds everything but the
   * functions' bodies, each function left as its prototype, and
   * @a definitions the functions, in their order. The mapper puts the
   * definitions after all of VTK's code, where each global that VTK sets has
   * been assigned earlier in the source: Mesa warns of a global read before
   * its first assignment in the source, whatever the order of the calls. A
   * function is what every file of Shaders/ writes: a header at column 0
   * (one line or more, the last not ending in ';'), a line "{", its body,
   * and a line "}".
   */
  static void SplitDefinitions(
    const std::string& composed, std::string& declarations, std::string& definitions);
};

#endif
