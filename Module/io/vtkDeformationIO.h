/**
 * @class vtkDeformationIO
 * @brief Reads and writes DeformCast's images (displacement fields, scalar
 * volumes, measures) by file extension, turning every failure into one
 * message instead of a crash or VTK's printed errors.
 *
 * Formats, chosen by the (case-insensitive) extension:
 * - .vti: VTK XML image data (vtkXMLImageDataReader / Writer): every point
 *   array, the extent, spacing, origin and direction matrix. A Spacing,
 *   Origin or Direction that is not all finite numbers is refused, where
 *   VTK's reader would take its default in its place.
 * - .mhd (header + .raw beside it) and .mha (one file): MetaImage as ITK,
 *   elastix and transformix write it (deformationField.mhd): 3-component
 *   vector fields and scalars of any type; TransformMatrix and Offset are
 *   honoured and written (DeformationMetaImage.h has the details).
 * - .nii and .nii.gz: NIfTI-1 through vtkNIFTIImageReader / Writer. NIfTI's
 *   world frame is RAS; DeformCast's physical frame is ITK / elastix LPS, so
 *   reading maps the sform (or, without one, the qform; without either, the
 *   pixdim grid) to origin and direction with x and y negated, and writing
 *   maps back: a NIfTI file that ITK wrote reads with the geometry that ITK
 *   reports. Vectors follow the header's intent code: 1006 (DISPVECT) holds
 *   RAS components, 1007 (VECTOR) ITK's LPS ones, NiftyReg's and SPM's
 *   absolute fields and FSL FNIRT's scaled-voxel fields are converted, any
 *   other code is read as LPS with a warning, and a X x Y x Z x 3 (4-D)
 *   file is read as a field with a warning (DeformationVectorConventions.h
 *   has the table). The stored values are scaled by scl_slope and
 *   scl_inter where the slope is not 0 (a non-finite one is refused), into
 *   float or double. Writing stores the sform, and also the qform where the
 *   direction is a rotation; a field is written as ITK writes one: intent
 *   1007, LPS components.
 *
 * The single-array formats (.mhd, .mha, .nii, .nii.gz) read into a point
 * array named VectorArrayName() (3 components, set as the active vectors)
 * or ScalarArrayName() (otherwise, set as the active scalars), and write the
 * array named in Write's @a arrayName, or the image's only point array.
 *
 * A named vector frame (Read's @a frame) overrides the header: the components
 * of a 3-component array read from any format are taken to be RAS or LPS.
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
#include <vector> // For API

class vtkImageData;

class DEFORMCAST_EXPORT vtkDeformationIO
{
public:
  /// The frame of a field's vector components in a file.
  enum class VectorFrame
  {
    FromHeader, ///< what the format says: NIfTI's intent code, LPS for the others
    RAS,        ///< NIfTI's world frame (FSL, NiftyReg, nitransforms)
    LPS         ///< ITK's, elastix's and DeformCast's physical frame
  };

  /**
   * The image in @a path, or null with @a error set; never throws or aborts.
   * Assumptions the file leaves open ("'path': ..." lines) are appended to
   * @a warnings, or, when it is null, reported as VTK warnings.
   */
  static vtkSmartPointer<vtkImageData> Read(const std::string& path, std::string& error,
    VectorFrame frame = VectorFrame::FromHeader, std::vector<std::string>* warnings = nullptr);

  /// "ras" or "lps" as a frame; false for other words.
  static bool ParseVectorFrame(const std::string& word, VectorFrame& frame);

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
