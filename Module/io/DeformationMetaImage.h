/**
 * @file DeformationMetaImage.h
 * @brief MetaImage (.mhd + raw file, or .mha) as ITK and elastix write it,
 * for vtkDeformationIO (private to the module).
 *
 * VTK 9.1's vtkMetaImageReader drops TransformMatrix (the direction),
 * silently takes |ElementSpacing|, trusts DimSize against the data it finds
 * and lets MetaIO print to std::cerr, out of vtkOutputWindow's reach; so
 * DeformCast parses and checks the header itself and reads the raw data
 * directly.
 *
 * Supported: ObjectType = Image, NDims 1 to 3, DimSize, ElementSpacing
 * (> 0), Offset / Position / Origin, TransformMatrix / Rotation /
 * Orientation, ElementNumberOfChannels, ElementType MET_CHAR to MET_DOUBLE
 * (no *_ARRAY types), BinaryData = True, BinaryDataByteOrderMSB /
 * ElementByteOrderMSB, CompressedData (zlib, with or without
 * CompressedDataSize), HeaderSize (bytes to skip in a raw file, -1: the data
 * ends the file), ElementDataFile = LOCAL or one raw file beside the header
 * (not LIST or file patterns). Other keys are ignored.
 *
 * TransformMatrix lists the direction matrix column by column, as ITK's
 * MetaImageIO does: its values i*N .. i*N+N-1 are the physical direction of
 * index axis i. Offset is the physical position of the first voxel. Both
 * round-trip with the vtkImageData direction matrix and origin.
 */
#ifndef DeformationMetaImage_h
#define DeformationMetaImage_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataArray;
class vtkImageData;

namespace deformcast
{
/// The image, or null with @a problem saying why (one line, no file name).
vtkSmartPointer<vtkImageData> ReadMetaImage(const std::string& path, std::string& problem);

/// Writes @a array of @a image's geometry; .mhd puts the data in a .raw beside it.
bool WriteMetaImage(
  vtkImageData* image, vtkDataArray* array, const std::string& path, std::string& problem);
}

#endif
