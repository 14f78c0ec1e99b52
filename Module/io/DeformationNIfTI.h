/**
 * @file DeformationNIfTI.h
 * @brief NIfTI-1 / NIfTI-2 (.nii, .nii.gz) through vtkNIFTIImageReader and
 * vtkNIFTIImageWriter, with DeformCast's LPS geometry, for vtkDeformationIO
 * (private to the module).
 *
 * Frames: NIfTI's world is RAS, DeformCast's physical frame LPS (ITK,
 * elastix), so x and y change sign both ways. Reading takes the sform
 * (srow_x/y/z: direction and spacing at once), else the qform (a rotation,
 * with pixdim as spacing), else the pixdim grid, maps VTK's data coordinates
 * through it and stores the result as spacing (column lengths), direction
 * (unit columns) and origin. Writing stores the sform and, where the
 * direction is a rotation, the qform.
 *
 * Values: vtkNIFTIImageReader leaves scl_slope and scl_inter to its
 * caller; they are applied here, as the NIfTI-1 standard says (x =
 * scl_slope * y + scl_inter for every stored value y where scl_slope is not
 * 0), to every component and before the vectors' frame, into float (float
 * and up to 16-bit integers) or double (the rest). A NaN or infinite slope
 * or intercept is refused.
 *
 * Vectors (three components, as X x Y x Z x 1 x 3 or, with a warning,
 * X x Y x Z x 3) follow the header's intent code, or the frame the caller
 * names (DeformationVectorConventions.h has the table). Writing stores a
 * field as ITK and ANTs do: intent 1007 (NIFTI_INTENT_VECTOR), 5-D, LPS
 * components as they are, which every ITK version, ANTs and DeformCast
 * read back unchanged. (1006 with RAS components is the standard's other
 * reading, but ITK before 5.4 takes 1006 as LPS and would flip it.)
 *
 * VTK 9.1's reader crashes on some malformed headers (an unknown datatype,
 * a zero dimension) and allocates whatever the header claims, so the header
 * is checked first: size, dimensions, datatype, vox_offset, and data that
 * the file can hold (for .nii.gz within zlib's largest ratio).
 */
#ifndef DeformationNIfTI_h
#define DeformationNIfTI_h

#include "vtkDeformationIO.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;

namespace deformcast
{
/**
 * The image (its one point array unnamed; vectors as DeformCast's LPS
 * displacements), or null; @a problem says why unless VTK reported it.
 * Assumptions the header leaves open are appended to @a warnings.
 */
vtkSmartPointer<vtkImageData> ReadNIfTI(const std::string& path,
  vtkDeformationIO::VectorFrame frame, std::vector<std::string>& warnings, std::string& problem,
  bool splineGrid = false);

/// Whether @a path's header says it is a NiftyReg cubic B-spline
/// control-point grid (reg_f3d -cpp: intent 1007, NREG_TRANS, intent_p1 2).
bool IsNiftyRegSplineGrid(const std::string& path);

/**
 * Such a grid as ReadNIfTI reads a field: the LPS geometry of its nodes
 * (sform, else qform) and each node's displacement, the position it holds
 * (RAS) in LPS less the node's own; null with @a problem set.
 */
vtkSmartPointer<vtkImageData> ReadNiftyRegSplineGrid(
  const std::string& path, std::vector<std::string>& warnings, std::string& problem);

/// Writes @a array with @a image's geometry; failures are reported by VTK.
bool WriteNIfTI(vtkImageData* image, vtkDataArray* array, const std::string& path);
}

#endif
