/**
 * @file DeformationMetaImage.h
 * @brief MetaImage (.mhd + raw file, or .mha) as ITK and elastix write it,
 * for vtkDeformationIO (private to the module).
 *
 * Read and written through VTK's own MetaIO (VTK::metaio,
 * vtkmetaio::MetaImage), which keeps TransformMatrix and every header form
 * ITK writes. What DeformCast adds are the guards against lying headers
 * that MetaIO lacks: the header is checked as text before MetaIO parses it
 * (VTK 9.1's MetaIO overflows fixed buffers for NDims above 10 or string
 * values of 255 characters, and reads "nan" or a missing number as the next
 * line), and the data is checked against what the header claims before
 * anything is allocated (sizes, 64-bit overflow, and compressed data by
 * inflating it once into nothing); MetaIO's messages on std::cerr become
 * the error instead of printing.
 *
 * Supported: ObjectType = Image, NDims 1 to 3, DimSize, ElementSpacing
 * (> 0; else ElementSize), Offset / Position / Origin, TransformMatrix /
 * Rotation / Orientation, ElementNumberOfChannels, ElementType MET_CHAR to
 * MET_DOUBLE (no *_ARRAY types), BinaryData True or False (ASCII values),
 * BinaryDataByteOrderMSB / ElementByteOrderMSB, CompressedData (zlib or
 * gzip; LOCAL compressed data needs CompressedDataSize), HeaderSize,
 * ElementDataFile = LOCAL, one file beside the header (or, where that is
 * missing, the same name with .gz or .Z: compressed), or LIST (one slice
 * file a line after the header, uncompressed). Not file patterns
 * (ElementDataFile = slice%03d.raw 1 10 1).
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
