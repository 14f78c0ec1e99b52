/**
 * @class vtkDeformationVersion
 * @brief DeformCast's version, and that of the VTK it was built against, as
 * vtkVersion gives VTK's: for a report, a bug, or a check in a script.
 *
 * The version lives in the project's VERSION file; `deformcast --version`,
 * `deformcast.__version__` (Python) and ParaView's plugin manager show the
 * same one.
 */
#ifndef vtkDeformationVersion_h
#define vtkDeformationVersion_h

#include "DeformCastModule.h" // For export macro
#include "vtkObject.h"

class DEFORMCAST_EXPORT vtkDeformationVersion : public vtkObject
{
public:
  static vtkDeformationVersion* New();
  vtkTypeMacro(vtkDeformationVersion, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// "MAJOR.MINOR.PATCH".
  static const char* GetVersion();
  static int GetMajorVersion();
  static int GetMinorVersion();
  static int GetPatchVersion();
  /// The VTK the module was compiled against ("9.1.0"), which may differ
  /// from the one loaded at run time (vtkVersion::GetVTKVersion).
  static const char* GetBuildVTKVersion();

protected:
  vtkDeformationVersion() = default;
  ~vtkDeformationVersion() override = default;

private:
  vtkDeformationVersion(const vtkDeformationVersion&) = delete;
  void operator=(const vtkDeformationVersion&) = delete;
};

#endif
