#include "vtkDeformationVersion.h"

#include "DeformationVersionMacros.h"
#include "vtkObjectFactory.h"
#include "vtkVersionMacros.h"

vtkStandardNewMacro(vtkDeformationVersion);

const char* vtkDeformationVersion::GetVersion()
{
  return DEFORMCAST_VERSION;
}

int vtkDeformationVersion::GetMajorVersion()
{
  return DEFORMCAST_MAJOR_VERSION;
}

int vtkDeformationVersion::GetMinorVersion()
{
  return DEFORMCAST_MINOR_VERSION;
}

int vtkDeformationVersion::GetPatchVersion()
{
  return DEFORMCAST_PATCH_VERSION;
}

const char* vtkDeformationVersion::GetBuildVTKVersion()
{
  return VTK_VERSION;
}

void vtkDeformationVersion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Version: " << GetVersion() << "\n";
  os << indent << "BuildVTKVersion: " << GetBuildVTKVersion() << "\n";
}
