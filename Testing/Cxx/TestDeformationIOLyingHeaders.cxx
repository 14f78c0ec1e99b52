// Headers that lie or attack, refused with one line that names the file
// and before anything is allocated for them: MetaImage headers that would
// overflow VTK 9.1's MetaIO (NDims above 10, NDims redefined, 300-character
// strings, DimSize beyond int), compressed data claiming more than zlib can
// inflate it to, or inflating short, sizes beyond the data, slices that are
// missing; NIfTI files with a corrupt gzip body, data beyond the file or a
// wrong header size; .vti files with fewer values than points, an
// extent that lies, or a Spacing, Origin or Direction that is not finite
// numbers (which VTK's reader would replace by its defaults).
#include "DeformCastTesting.h"
#include "vtkDeformationIO.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkZLibDataCompressor.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
std::string Directory;

std::string OutputDirectory(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      return argv[i + 1];
    }
  }
  return ".";
}

std::string Write(const std::string& name, const std::string& bytes)
{
  const std::string path = Directory + "/Lying" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string ReadAll(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

void CheckRejected(const std::string& path, const std::string& expectedWords)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  DC_CHECK(image == nullptr);
  DC_CHECK(error.find("'" + path + "'") != std::string::npos);
  DC_CHECK(error.find('\n') == std::string::npos);
  if (error.find(expectedWords) == std::string::npos)
  {
    std::cerr << "  expected '" << expectedWords << "' in: " << error << "\n";
    DC_CHECK(error.find(expectedWords) != std::string::npos);
  }
}

std::string Repeat(const std::string& text, int count)
{
  std::string repeated;
  for (int i = 0; i < count; ++i)
  {
    repeated += (i ? " " : "") + text;
  }
  return repeated;
}

const std::string Field = "DimSize = 4 3 2\nElementNumberOfChannels = 3\nElementType = MET_FLOAT\n";
const std::string Data(4 * 3 * 2 * 3 * sizeof(float), '\0');

std::string Compressed(const std::string& bytes)
{
  vtkNew<vtkZLibDataCompressor> compressor;
  std::vector<unsigned char> out(compressor->GetMaximumCompressionSpace(bytes.size()));
  out.resize(compressor->Compress(reinterpret_cast<const unsigned char*>(bytes.data()),
    bytes.size(), out.data(), out.size()));
  return std::string(out.begin(), out.end());
}

void TestMetaImage()
{
  // VTK 9.1's MetaIO keeps 10 sizes and 100 matrix entries.
  CheckRejected(Write("ManyDims.mha",
                  "NDims = 50\nDimSize = " + Repeat("1", 50) + "\nTransformMatrix = " +
                    Repeat("0", 2500) + "\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"),
    "NDims must be 1, 2 or 3");
  CheckRejected(Write("RedefinedDims.mha",
                  "NDims = 3\n" + Field + "NDims = 11\nElementDataFile = LOCAL\n" + Data),
    "NDims must be 1, 2 or 3");
  CheckRejected(Write("SizesBeforeDims.mha", Field + "NDims = 3\nElementDataFile = LOCAL\n"),
    "DimSize comes before NDims");
  // MetaIO copies Name into 255 bytes.
  CheckRejected(Write("LongName.mha",
                  "NDims = 3\nName = " + std::string(300, 'x') + "\n" + Field +
                    "ElementDataFile = LOCAL\n" + Data),
    "Name is longer than 254 characters");
  CheckRejected(Write("DimSizeBeyondInt.mha",
                  "NDims = 3\nDimSize = 4 3 3000000000\nElementType = MET_FLOAT\n"
                  "ElementDataFile = LOCAL\n" +
                    Data),
    "DimSize must hold whole numbers");
  CheckRejected(Write("NaNDimSize.mha",
                  "NDims = 3\nDimSize = 4 nan 2\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"),
    "DimSize needs 3 finite numbers");
  CheckRejected(Write("ManyChannels.mha",
                  "NDims = 3\nDimSize = 4 3 2\nElementNumberOfChannels = 1e9\n"
                  "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n"),
    "ElementNumberOfChannels must be");
  CheckRejected(Write("HugeID.mha", "NDims = 3\nID = 1e300\n" + Field + "ElementDataFile = LOCAL\n" + Data),
    "ID must be a whole number");
  CheckRejected(Write("Tube.mha", "ObjectType = Tube\nNDims = 3\n" + Field + "ElementDataFile = LOCAL\n" + Data),
    "not Image");

  // 40 compressed bytes cannot become 4 GB: refused before allocating.
  const std::string zeros = Compressed(std::string(1000, '\0'));
  CheckRejected(Write("Inflation.mha",
                  "NDims = 3\nDimSize = 1000 1000 1000\nElementType = MET_FLOAT\n"
                  "CompressedData = True\nCompressedDataSize = " +
                    std::to_string(zeros.size()) + "\nElementDataFile = LOCAL\n" + zeros),
    "truncated");
  const std::string half = Compressed(Data.substr(0, Data.size() / 2));
  CheckRejected(Write("InflatesShort.mha",
                  "NDims = 3\n" + Field + "CompressedData = True\nCompressedDataSize = " +
                    std::to_string(half.size()) + "\nElementDataFile = LOCAL\n" + half),
    "does not inflate to the 288 bytes");
  const std::string whole = Compressed(Data);
  CheckRejected(Write("CompressedNoSize.mha",
                  "NDims = 3\n" + Field + "CompressedData = True\nElementDataFile = LOCAL\n" + whole),
    "needs CompressedDataSize");
  CheckRejected(Write("CompressedSizeBeyondFile.mha",
                  "NDims = 3\n" + Field + "CompressedData = True\nCompressedDataSize = 100000\n"
                  "ElementDataFile = LOCAL\n" +
                    whole),
    "truncated");

  Write("Data.raw", Data);
  CheckRejected(
    Write("HeaderSizeBeyondData.mhd", "NDims = 3\nHeaderSize = 100\n" + Field + "ElementDataFile = LyingData.raw\n"),
    "truncated");
  CheckRejected(Write("MissingSlice.mhd",
                  "NDims = 3\n" + Field + "ElementDataFile = LIST\nLyingData.raw\nLyingNoSlice.raw\n"),
    "cannot open slice");
  CheckRejected(Write("Pattern.mhd", "NDims = 3\n" + Field + "ElementDataFile = slice%03d.raw 1 2 1\n"),
    "file patterns are not supported");
  CheckRejected(Write("AsciiShort.mha",
                  "NDims = 3\nDimSize = 4 3 2\nElementType = MET_FLOAT\nBinaryData = False\nElementDataFile = LOCAL\n1 2 3\n"),
    "truncated");
  CheckRejected(Write("AsciiChannels.mha",
                  "NDims = 3\n" + Field + "BinaryData = False\nElementDataFile = LOCAL\n" +
                    Repeat("1", 72) + "\n"),
    "of more than one channel is not supported");
  CheckRejected(Write("AsciiWords.mha",
                  "NDims = 3\nDimSize = 4 3 2\nElementType = MET_FLOAT\nBinaryData = False\n"
                  "ElementDataFile = LOCAL\n" +
                    Repeat("1", 10) + " x " + Repeat("1", 13) + "\n"),
    "reading the data failed");
}

void TestNIfTI()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 8);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = static_cast<float*>(image->GetScalarPointer());
  for (int i = 0; i < 512; ++i)
  {
    values[i] = static_cast<float>(i % 17);
  }
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(image);
  const std::string zipped = Directory + "/LyingPlain.nii.gz";
  writer->SetFileName(zipped.c_str());
  writer->Write();
  const std::string plain = Directory + "/LyingPlain.nii";
  writer->SetFileName(plain.c_str());
  writer->Write();

  std::string corrupt = ReadAll(zipped);
  for (size_t i = 20; i < corrupt.size() - 12; i += 3)
  {
    corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
  }
  CheckRejected(Write("CorruptBody.nii.gz", corrupt), "");

  std::string header = ReadAll(plain);
  const float farOffset = 1.0e6f;
  std::memcpy(&header[108], &farOffset, sizeof(float)); // vox_offset
  CheckRejected(Write("DataBeyondFile.nii", header), "");
  header = ReadAll(plain);
  const std::int32_t wrongSize = 1234;
  std::memcpy(&header[0], &wrongSize, sizeof(wrongSize)); // sizeof_hdr
  CheckRejected(Write("HeaderSize.nii", header), "");
}

/**
 * A .vti of ASCII values 0.5, its extent, number of values and geometry
 * attributes (Origin, Spacing and, where given, Direction) as given.
 */
std::string Vti(const std::string& extent, int values,
  const std::string& geometry = "Origin=\"0 0 0\" Spacing=\"1 1 1\"")
{
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n"
         "<ImageData WholeExtent=\"" +
    extent + "\" " + geometry + ">\n<Piece Extent=\"" + extent +
    "\"><PointData Vectors=\"u\"><DataArray type=\"Float32\" Name=\"u\" "
    "NumberOfComponents=\"3\" format=\"ascii\">" +
    Repeat("0.5", values) +
    "</DataArray></PointData><CellData></CellData></Piece></ImageData></VTKFile>\n";
}

void TestVti()
{
  std::string error;
  DC_CHECK(vtkDeformationIO::Read(Write("Plain.vti", Vti("0 2 0 2 0 2", 81)), error) != nullptr);
  CheckRejected(Write("FewValues.vti", Vti("0 2 0 2 0 2", 10)), "Error reading extent");
  CheckRejected(Write("HugeExtent.vti", Vti("0 2 0 2 0 2000000", 81)), "Error reading extent");
  CheckRejected(Write("InvertedExtent.vti", Vti("0 2 0 2 5 2", 81)), "no points");

  // Geometry VTK's reader cannot parse it replaces by its default (spacing
  // 1, origin 0, identity): refused instead, naming the attribute.
  const std::string extent = "0 2 0 2 0 2";
  const std::string rotated = "Direction=\"0 -1 0 1 0 0 0 0 1\"";
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(
    Write("Geometry.vti", Vti(extent, 81, "Origin=\"1 -2 3.5\" Spacing=\"0.5 2 1.25\" " + rotated)),
    error);
  DC_CHECK(image != nullptr);
  if (image)
  {
    const double* spacing = image->GetSpacing();
    const double* origin = image->GetOrigin();
    DC_CHECK(spacing[0] == 0.5 && spacing[1] == 2.0 && spacing[2] == 1.25);
    DC_CHECK(origin[0] == 1.0 && origin[1] == -2.0 && origin[2] == 3.5);
    DC_CHECK(image->GetDirectionMatrix()->GetElement(0, 1) == -1.0);
    DC_CHECK(image->GetDirectionMatrix()->GetElement(1, 0) == 1.0);
  }
  CheckRejected(
    Write("InfiniteSpacing.vti", Vti(extent, 81, "Origin=\"0 0 0\" Spacing=\"1 inf 1\"")),
    "Spacing must be 3 finite numbers, not '1 inf 1'");
  CheckRejected(Write("NaNSpacing.vti", Vti(extent, 81, "Origin=\"0 0 0\" Spacing=\"nan 1 1\"")),
    "Spacing must be 3 finite numbers, not 'nan 1 1'");
  CheckRejected(
    Write("OverflowingSpacing.vti", Vti(extent, 81, "Origin=\"0 0 0\" Spacing=\"1 1 1e999\"")),
    "Spacing must be 3 finite numbers");
  CheckRejected(Write("ShortSpacing.vti", Vti(extent, 81, "Origin=\"0 0 0\" Spacing=\"1 1\"")),
    "Spacing must be 3 finite numbers, not '1 1'");
  CheckRejected(
    Write("InfiniteOrigin.vti", Vti(extent, 81, "Origin=\"0 -inf 0\" Spacing=\"1 1 1\"")),
    "Origin must be 3 finite numbers, not '0 -inf 0'");
  CheckRejected(
    Write("NaNDirection.vti",
      Vti(extent, 81, "Origin=\"0 0 0\" Spacing=\"1 1 1\" Direction=\"1 0 0 0 nan 0 0 0 1\"")),
    "Direction must be 9 finite numbers, not '1 0 0 0 nan 0 0 0 1'");
}
}

int TestDeformationIOLyingHeaders(int argc, char* argv[])
{
  Directory = OutputDirectory(argc, argv);
  TestMetaImage();
  TestNIfTI();
  TestVti();
  return deformcast_testing::Result();
}
