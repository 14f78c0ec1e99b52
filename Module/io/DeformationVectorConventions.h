/**
 * @file DeformationVectorConventions.h
 * @brief What a file says about its vectors, and their conversion to
 * DeformCast's displacements: physical LPS components, x + u(x) (private to
 * the module, for vtkDeformationIO).
 *
 * Every convention is linear: u = Linear · v for stored vectors v, less the
 * point's own LPS position where the vectors are positions (absolute
 * deformation fields). NIfTI's header decides, unless the caller names the
 * frame (vtkDeformationIO::VectorFrame):
 *
 * | header                                       | stored vectors              |
 * |----------------------------------------------|-----------------------------|
 * | intent 1006 (DISPVECT)                       | RAS displacements           |
 * | intent 1007 (VECTOR), name NREG_TRANS, p1 0  | RAS positions (NiftyReg)    |
 * | intent 1007, name NREG_TRANS, p1 1           | RAS displacements (NiftyReg)|
 * | intent 1007, name Mapping                    | RAS positions (SPM's y_)    |
 * | intent 1007, any other name                  | LPS displacements (ITK)     |
 * | intent 2006 (FSL_FNIRT_DISPLACEMENT_FIELD)   | FSL scaled-voxel displacements |
 * | any other intent                             | LPS displacements, warned   |
 *
 * NiftyReg's grids and velocity fields (NREG_TRANS, p1 2 to 6) and FSL's
 * coefficient files (2007 to 2009, 2016, 2017) hold no displacements: they
 * are refused with the command that converts them, but for a cubic
 * B-spline grid (p1 2) where the caller reads it as one (@a splineGrid):
 * RAS positions, as a deformation field's. A named frame replaces
 * the component frame (RAS, LPS or FSL's) and keeps positions positions.
 *
 * FSL's scaled-voxel frame is voxel index times |pixdim|, with the x index
 * reversed where the file's voxel-to-world matrix has a positive
 * determinant (FSL's "neurological" storage); FNIRT's fields hold relative
 * displacements in it (fnirt --fout, convertwarp --relout).
 */
#ifndef DeformationVectorConventions_h
#define DeformationVectorConventions_h

#include "vtkDeformationIO.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;

namespace deformcast
{
/// u = Linear · v, less the point's LPS position when Positions.
struct VectorConvention
{
  glm::dmat3 Linear = glm::dmat3(1.0);
  bool Positions = false;

  bool IsIdentity() const;
};

/// The convention of stored vectors whose components are in @a frame.
VectorConvention ConventionOfFrame(vtkDeformationIO::VectorFrame frame);

/// The header's facts that decide a NIfTI file's vector convention.
struct NIfTIVectorHeader
{
  int IntentCode = 0;
  std::string IntentName;
  double IntentP1 = 0.0;
  std::array<double, 3> PixDim = { 1, 1, 1 };
  /// -1 where vtkNIFTIImageReader reversed the slices (VTK's k is the file's nz - 1 - k).
  double QFac = 1.0;
};

/**
 * The convention of a NIfTI file's vectors on @a image's (LPS) grid; false
 * with @a problem set where the file holds no displacements (a NiftyReg
 * cubic B-spline grid does where @a splineGrid). Assumptions the header
 * leaves open are appended to @a warnings.
 */
bool ChooseNIfTIVectorConvention(const NIfTIVectorHeader& header, vtkImageData* image,
  vtkDeformationIO::VectorFrame frame, bool splineGrid, VectorConvention& convention,
  std::vector<std::string>& warnings, std::string& problem);

/**
 * DeformCast's displacements from the 3-component @a vectors on @a grid's
 * points: @a vectors themselves where the
 * convention changes nothing, else a new array, double for double input and
 * float for every other type.
 */
vtkSmartPointer<vtkDataArray> ConvertVectors(
  vtkDataArray* vectors, vtkImageData* grid, const VectorConvention& convention);
}

#endif
