/**
 * @class vtkDeformationIO
 * @brief Reads and writes DeformCast's images (displacement fields, scalar
 * volumes, measures) by file extension, turning every failure into one
 * message instead of a crash or VTK's printed errors.
 *
 * Formats, chosen by the (case-insensitive) extension:
 * - .vti: VTK XML image data (vtkXMLImageDataReader / Writer): every point
 *   array, the extent, spacing, origin and direction matrix.
 * - .mhd (header + .raw beside it) and .mha (one file): MetaImage as ITK,
 *   elastix and transformix write it (deformationField.mhd): 3-component
 *   vector fields and scalars of any type; TransformMatrix and Offset are
 *   honoured and written (DeformationMetaImage.h has the details).
 * - .nii and .nii.gz: NIfTI-1 through vtkNIFTIImageReader / Writer. NIfTI's
 *   world frame is RAS; DeformCast's physical frame is ITK / elastix LPS, so
 *   reading maps the sform (or, without one, the qform; without either, the
 *   pixdim grid) to origin and direction with x and y negated, and writing
 *   maps back: a NIfTI file that ITK wrote reads with the geometry that ITK
 *   reports. Vector components are stored as they are (as ITK does, they are
 *   LPS vectors: no sign is flipped). Writing stores the sform, and also the
 *   qform where the direction is a rotation.
 *
 * The single-array formats (.mhd, .mha, .nii, .nii.gz) read into a point
 * array named VectorArrayName() (3 components, set as the active vectors)
 * or ScalarArrayName() (otherwise, set as the active scalars), and write the
 * array named in Write's @a arrayName, or the image's only point array.
 *
 * Every read result is checked: at least one point, finite and positive
 * spacing, finite origin, a finite, non-singular direction matrix and point
 * arrays of one tuple per point. Errors name the file:
 * "'path': problem" (one line).
 */
#ifndef vtkDeformationIO_h
#define vtkDeformationIO_h

#include "DeformCastModule.h" // For export macro
#include "vtkSmartPointer.h"  // For API

#include <string> // For API

class vtkImageData;

class DEFORMCAST_EXPORT vtkDeformationIO
{
public:
  /// The image in @a path, or null with @a error set; never throws or aborts.
  static vtkSmartPointer<vtkImageData> Read(const std::string& path, std::string& error);

  /**
   * Writes @a image to @a path: all point arrays to .vti, @a arrayName (or
   * the only point array when empty) to the single-array formats. False
   * with @a error set on failure.
   */
  static bool Write(vtkImageData* image, const std::string& path, std::string& error,
    const std::string& arrayName = "");

  /// Whether the extension of @a path names a format this class knows.
  static bool IsSupportedFileName(const std::string& path);

  /// Whether the format of @a path holds one array only (all but .vti).
  static bool HoldsOneArray(const std::string& path);

  /// "the extensions: .vti, .mhd, ...", for messages.
  static std::string DescribeExtensions();

  static const char* VectorArrayName() { return "Displacement"; }
  static const char* ScalarArrayName() { return "Scalars"; }
};

#endif
