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
 * direction is a rotation, the qform. Vector components are not changed:
 * like ITK, DeformCast takes a NIfTI displacement to hold LPS vectors.
 *
 * VTK 9.1's reader crashes on some malformed headers (an unknown datatype,
 * a zero dimension) and allocates whatever the header claims, so the header
 * is checked first: size, dimensions, datatype, vox_offset, and data that
 * the file can hold (for .nii.gz within zlib's largest ratio).
 */
#ifndef DeformationNIfTI_h
#define DeformationNIfTI_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataArray;
class vtkImageData;

namespace deformcast
{
/// The image (its one point array unnamed), or null; @a problem says why
/// unless VTK reported it.
vtkSmartPointer<vtkImageData> ReadNIfTI(const std::string& path, std::string& problem);

/// Writes @a array with @a image's geometry; failures are reported by VTK.
bool WriteNIfTI(vtkImageData* image, vtkDataArray* array, const std::string& path);
}

#endif
