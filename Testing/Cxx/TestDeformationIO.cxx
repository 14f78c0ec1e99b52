// vtkDeformationIO: vector and scalar fields round-trip through every format
// with their geometry; a transformix-style MetaImage header written by hand
// reads with its direction, origin and vectors; NIfTI's RAS becomes LPS;
// malformed input of every kind yields one line that names the file.
#include "DeformCastTesting.h"
#include "vtkDeformationIO.h"

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkZLibDataCompressor.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
// 30 degrees about (1, 1, 1) / sqrt(3): a rotation with no zero entry.
const double Rotation[9] = { 0.9106836025229591, -0.2440169358562924, 0.3333333333333333,
  0.3333333333333333, 0.9106836025229591, -0.2440169358562924, -0.2440169358562924,
  0.3333333333333333, 0.9106836025229591 };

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

/// 5 x 4 x 3 points, a 3-component float field and a short scalar.
vtkSmartPointer<vtkImageData> MakeImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 3);
  image->SetSpacing(0.5, 1.25, 2.0);
  image->SetOrigin(-12.5, 30.25, 7.0);
  image->SetDirectionMatrix(Rotation);
  vtkNew<vtkFloatArray> field;
  field->SetName("Displacement");
  field->SetNumberOfComponents(3);
  field->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkNew<vtkShortArray> labels;
  labels->SetName("Labels");
  labels->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    field->SetTuple3(id, 0.25 * id, -1.5 * id, 1e-3 * id * id);
    labels->SetValue(id, static_cast<short>(7 * id - 100));
  }
  image->GetPointData()->SetVectors(field);
  image->GetPointData()->AddArray(labels);
  return image;
}

void CheckGeometry(vtkImageData* actual, vtkImageData* expected, double tolerance)
{
  int actualDimensions[3], expectedDimensions[3];
  actual->GetDimensions(actualDimensions);
  expected->GetDimensions(expectedDimensions);
  for (int axis = 0; axis < 3; ++axis)
  {
    DC_CHECK(actualDimensions[axis] == expectedDimensions[axis]);
    DC_CHECK_NEAR(actual->GetSpacing()[axis], expected->GetSpacing()[axis], tolerance);
    DC_CHECK_NEAR(actual->GetOrigin()[axis], expected->GetOrigin()[axis], 10 * tolerance);
  }
  for (int entry = 0; entry < 9; ++entry)
  {
    DC_CHECK_NEAR(actual->GetDirectionMatrix()->GetData()[entry],
      expected->GetDirectionMatrix()->GetData()[entry], tolerance);
  }
}

void CheckValues(vtkDataArray* actual, vtkDataArray* expected)
{
  DC_CHECK(actual && actual->GetDataType() == expected->GetDataType());
  DC_CHECK(actual && actual->GetNumberOfComponents() == expected->GetNumberOfComponents());
  DC_CHECK(actual && actual->GetNumberOfTuples() == expected->GetNumberOfTuples());
  if (!actual || actual->GetNumberOfValues() != expected->GetNumberOfValues())
  {
    return;
  }
  for (vtkIdType i = 0; i < expected->GetNumberOfValues(); ++i)
  {
    DC_CHECK(actual->GetComponent(i / expected->GetNumberOfComponents(),
               static_cast<int>(i % expected->GetNumberOfComponents())) ==
      expected->GetComponent(i / expected->GetNumberOfComponents(),
        static_cast<int>(i % expected->GetNumberOfComponents())));
  }
}

void WriteOrReport(vtkImageData* image, const std::string& path, const std::string& arrayName = "")
{
  std::string error;
  const bool written = vtkDeformationIO::Write(image, path, error, arrayName);
  DC_CHECK(written);
  if (!written)
  {
    std::cerr << "  " << error << "\n";
  }
}

vtkSmartPointer<vtkImageData> ReadOrReport(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  DC_CHECK(image != nullptr);
  DC_CHECK(error.empty());
  if (!image)
  {
    std::cerr << "  " << error << "\n";
  }
  return image;
}

/// One array through a single-array format: geometry, values, and the name
/// and attribute the read gives it.
void CheckSingleArrayRoundTrip(
  vtkImageData* image, const std::string& path, const char* arrayName, double tolerance)
{
  WriteOrReport(image, path, arrayName);
  vtkSmartPointer<vtkImageData> read = ReadOrReport(path);
  if (!read)
  {
    return;
  }
  vtkDataArray* written = image->GetPointData()->GetArray(arrayName);
  const bool vector = written->GetNumberOfComponents() == 3;
  vtkDataArray* active =
    vector ? read->GetPointData()->GetVectors() : read->GetPointData()->GetScalars();
  CheckGeometry(read, image, tolerance);
  CheckValues(active, written);
  DC_CHECK(active ==
    read->GetPointData()->GetArray(
      vector ? vtkDeformationIO::VectorArrayName() : vtkDeformationIO::ScalarArrayName()));
}

void TestRoundTrips(const std::string& directory)
{
  vtkSmartPointer<vtkImageData> image = MakeImage();
  const std::string vti = directory + "/RoundTripField.vti";
  WriteOrReport(image, vti);
  if (vtkSmartPointer<vtkImageData> read = ReadOrReport(vti))
  {
    CheckGeometry(read, image, 1e-15);
    CheckValues(
      read->GetPointData()->GetVectors(), image->GetPointData()->GetArray("Displacement"));
    CheckValues(
      read->GetPointData()->GetArray("Labels"), image->GetPointData()->GetArray("Labels"));
  }
  // float32 NIfTI matrices hold 7 digits; MetaImage writes 17.
  for (const std::string extension : { ".mhd", ".mha", ".nii", ".nii.gz" })
  {
    const double tolerance = extension.find(".nii") == 0 ? 1e-6 : 1e-15;
    CheckSingleArrayRoundTrip(
      image, directory + "/RoundTripField" + extension, "Displacement", tolerance);
    CheckSingleArrayRoundTrip(
      image, directory + "/RoundTripLabels" + extension, "Labels", tolerance);
  }
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

void WriteBytes(const std::string& path, const void* data, size_t bytes, bool append = false)
{
  std::ofstream stream(path, std::ios::binary | (append ? std::ios::app : std::ios::trunc));
  stream.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

std::string TransformixHeader(const std::string& dataFile, const std::string& extra = "")
{
  // As transformix -def all writes deformationField.mhd, with a rotation of
  // 90 degrees about z: index axis 0 points along +y, axis 1 along -x.
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\n" + extra +
    "CompressedData = False\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = -10.5 4 2.25\n"
    "CenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\nElementSpacing = 0.5 0.75 2\n"
    "DimSize = 4 3 2\nElementNumberOfChannels = 3\nElementType = MET_FLOAT\n"
    "ElementDataFile = " +
    dataFile + "\n";
}

std::vector<float> TransformixValues()
{
  std::vector<float> values(4 * 3 * 2 * 3);
  for (size_t i = 0; i < values.size(); ++i)
  {
    values[i] = 0.125f * static_cast<float>(i) - 2.0f;
  }
  return values;
}

void CheckTransformixField(const std::string& path, const std::vector<float>& values)
{
  vtkSmartPointer<vtkImageData> image = ReadOrReport(path);
  if (!image)
  {
    return;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 4 && dimensions[1] == 3 && dimensions[2] == 2);
  DC_CHECK(image->GetSpacing()[0] == 0.5 && image->GetSpacing()[1] == 0.75 &&
    image->GetSpacing()[2] == 2.0);
  DC_CHECK(image->GetOrigin()[0] == -10.5 && image->GetOrigin()[1] == 4.0 &&
    image->GetOrigin()[2] == 2.25);
  const double expectedDirection[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  for (int entry = 0; entry < 9; ++entry)
  {
    DC_CHECK(image->GetDirectionMatrix()->GetData()[entry] == expectedDirection[entry]);
  }
  // Index (1, 0, 0) lies one spacing along +y from the origin.
  double position[3];
  image->TransformIndexToPhysicalPoint(1, 0, 0, position);
  DC_CHECK_NEAR(position[0], -10.5, 1e-15);
  DC_CHECK_NEAR(position[1], 4.5, 1e-15);
  vtkDataArray* field = image->GetPointData()->GetVectors();
  DC_CHECK(field && field->GetNumberOfComponents() == 3 && field->GetDataType() == VTK_FLOAT);
  if (!field || field->GetNumberOfValues() != static_cast<vtkIdType>(values.size()))
  {
    DC_CHECK(!"wrong number of field values");
    return;
  }
  for (size_t i = 0; i < values.size(); ++i)
  {
    DC_CHECK(
      field->GetComponent(static_cast<vtkIdType>(i / 3), static_cast<int>(i % 3)) == values[i]);
  }
}

void TestTransformixHeaders(const std::string& directory)
{
  const std::vector<float> values = TransformixValues();
  const size_t bytes = values.size() * sizeof(float);

  WriteText(directory + "/deformationField.mhd", TransformixHeader("deformationField.raw"));
  WriteBytes(directory + "/deformationField.raw", values.data(), bytes);
  CheckTransformixField(directory + "/deformationField.mhd", values);

  WriteText(directory + "/deformationField.mha", TransformixHeader("LOCAL"));
  WriteBytes(directory + "/deformationField.mha", values.data(), bytes, true);
  CheckTransformixField(directory + "/deformationField.mha", values);

  std::vector<float> swapped = values;
  for (float& value : swapped)
  {
    auto* b = reinterpret_cast<unsigned char*>(&value);
    std::swap(b[0], b[3]);
    std::swap(b[1], b[2]);
  }
  WriteText(
    directory + "/bigEndian.mha", TransformixHeader("LOCAL", "BinaryDataByteOrderMSB = True\n"));
  WriteBytes(directory + "/bigEndian.mha", swapped.data(), bytes, true);
  CheckTransformixField(directory + "/bigEndian.mha", values);

  vtkNew<vtkZLibDataCompressor> compressor;
  std::vector<unsigned char> compressed(compressor->GetMaximumCompressionSpace(bytes));
  compressed.resize(compressor->Compress(reinterpret_cast<const unsigned char*>(values.data()),
    bytes, compressed.data(), compressed.size()));
  std::string header = TransformixHeader("LOCAL");
  header.replace(header.find("CompressedData = False"), 22,
    "CompressedData = True\nCompressedDataSize = " + std::to_string(compressed.size()));
  WriteText(directory + "/compressed.mha", header);
  WriteBytes(directory + "/compressed.mha", compressed.data(), compressed.size(), true);
  CheckTransformixField(directory + "/compressed.mha", values);
}

/// A NIfTI file whose sform says RAS: identity with offset (10, 20, 30).
void TestNIfTIFrame(const std::string& directory)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(3, 3, 3);
  data->AllocateScalars(VTK_FLOAT, 1);
  data->GetPointData()->GetScalars()->Fill(1.0);
  vtkNew<vtkMatrix4x4> sform;
  sform->SetElement(0, 3, 10.0);
  sform->SetElement(1, 3, 20.0);
  sform->SetElement(2, 3, 30.0);
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(data);
  writer->SetSFormMatrix(sform);
  const std::string path = directory + "/ras.nii";
  writer->SetFileName(path.c_str());
  writer->Write();
  vtkSmartPointer<vtkImageData> image = ReadOrReport(path);
  if (!image)
  {
    return;
  }
  DC_CHECK(image->GetOrigin()[0] == -10.0 && image->GetOrigin()[1] == -20.0 &&
    image->GetOrigin()[2] == 30.0);
  const double lps[9] = { -1, 0, 0, 0, -1, 0, 0, 0, 1 };
  for (int entry = 0; entry < 9; ++entry)
  {
    DC_CHECK(image->GetDirectionMatrix()->GetData()[entry] == lps[entry]);
  }
}

/// Read must fail with one line that names the file.
void CheckRejected(const std::string& path, const std::string& expectedWords)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  DC_CHECK(image == nullptr);
  DC_CHECK(error.find("'" + path + "'") != std::string::npos);
  DC_CHECK(error.find('\n') == std::string::npos);
  DC_CHECK(error.find(expectedWords) != std::string::npos);
  if (error.find(expectedWords) == std::string::npos)
  {
    std::cerr << "  expected '" << expectedWords << "' in: " << error << "\n";
  }
}

std::string ReadAll(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

void TestMalformedMetaImage(const std::string& directory)
{
  const std::vector<float> values = TransformixValues();
  const std::string bad = directory + "/bad";
  std::string garbage(3000, '\0');
  for (size_t i = 0; i < garbage.size(); ++i)
  {
    garbage[i] = static_cast<char>((i * 7919 + 13) % 256);
  }
  WriteText(bad + "Garbage.mhd", garbage);
  CheckRejected(bad + "Garbage.mhd", "not a MetaImage header");
  WriteText(bad + "Empty.mha", "");
  CheckRejected(bad + "Empty.mha", "empty");
  CheckRejected(bad + "Missing.mhd", "no such file");

  WriteText(bad + "Truncated.mha", TransformixHeader("LOCAL"));
  WriteBytes(bad + "Truncated.mha", values.data(), values.size() * sizeof(float) / 2, true);
  CheckRejected(bad + "Truncated.mha", "truncated");
  WriteText(bad + "NoRaw.mhd", TransformixHeader("nowhere.raw"));
  CheckRejected(bad + "NoRaw.mhd", "nowhere.raw");

  const auto withLine = [&](const std::string& name, const std::string& from, const std::string& to)
  {
    std::string header = TransformixHeader("LOCAL");
    header.replace(header.find(from), from.size(), to);
    WriteText(bad + name, header);
    WriteBytes(bad + name, values.data(), values.size() * sizeof(float), true);
    return bad + name;
  };
  CheckRejected(withLine("ZeroSpacing.mha", "ElementSpacing = 0.5", "ElementSpacing = 0"),
    "ElementSpacing must be positive");
  CheckRejected(withLine("NegativeSpacing.mha", "ElementSpacing = 0.5", "ElementSpacing = -0.5"),
    "ElementSpacing must be positive");
  CheckRejected(withLine("NaNSpacing.mha", "ElementSpacing = 0.5", "ElementSpacing = nan"),
    "ElementSpacing needs 3 finite numbers");
  CheckRejected(
    withLine("NaNOffset.mha", "Offset = -10.5", "Offset = NaN"), "Offset needs 3 finite numbers");
  CheckRejected(
    withLine("ShortDimSize.mha", "DimSize = 4 3 2", "DimSize = 4 3"), "DimSize needs 3");
  CheckRejected(
    withLine("HugeDimSize.mha", "DimSize = 4 3 2", "DimSize = 100000 100000 1000"), "truncated");
  CheckRejected(withLine("OverflowingDimSize.mha", "DimSize = 4 3 2",
                  "DimSize = 2000000000 2000000000 2000000000"),
    "too large");
  CheckRejected(withLine("BadType.mha", "MET_FLOAT", "MET_QUATERNION"), "ElementType");
  CheckRejected(withLine("BadDims.mha", "NDims = 3", "NDims = 7"), "NDims");
  CheckRejected(
    withLine("Singular.mha", "TransformMatrix = 0 1 0 -1 0 0", "TransformMatrix = 0 1 0 0 1 0"),
    "singular");
  CheckRejected(
    withLine("NotCompressed.mha", "CompressedData = False\n", "CompressedData = True\n"), "");
  WriteText(bad + "NoDataFile.mhd", "NDims = 3\nDimSize = 2 2 2\nElementType = MET_FLOAT\n");
  CheckRejected(bad + "NoDataFile.mhd", "ElementDataFile");
}

void TestMalformedOtherFormats(const std::string& directory)
{
  const std::string bad = directory + "/bad";
  std::string garbage(600, '\0');
  for (size_t i = 0; i < garbage.size(); ++i)
  {
    garbage[i] = static_cast<char>((i * 104729 + 7) % 251);
  }
  for (const char* extension : { ".vti", ".nii", ".nii.gz" })
  {
    WriteText(bad + "Garbage" + extension, garbage);
    CheckRejected(bad + "Garbage" + extension, "");
    WriteText(bad + "Empty" + extension, "");
    CheckRejected(bad + "Empty" + extension, "empty");
    CheckRejected(bad + "Missing" + extension, "no such file");
    // A file that Write made, cut in its header or in its data.
    const std::string content = ReadAll(directory + "/RoundTripField" + extension);
    DC_CHECK(content.size() > 100);
    WriteText(bad + "Truncated" + extension, content.substr(0, content.size() / 2));
    CheckRejected(bad + "Truncated" + extension, "");
    WriteText(bad + "TruncatedData" + extension, content.substr(0, content.size() * 9 / 10));
    CheckRejected(bad + "TruncatedData" + extension, "");
  }
  CheckRejected(directory + "/RoundTripField.png", "unknown extension");
  CheckRejected(directory, "unknown extension");
  WriteText(bad + "Directory.vti.txt", "x");
  CheckRejected(bad + "Directory.vti.txt", "unknown extension");

  // Zero spacing as VTK's own writer stores it.
  vtkSmartPointer<vtkImageData> flat = MakeImage();
  flat->SetSpacing(1.0, 0.0, 1.0);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(flat);
  writer->SetFileName((bad + "ZeroSpacing.vti").c_str());
  writer->Write();
  CheckRejected(bad + "ZeroSpacing.vti", "spacing");

  // A NIfTI pixdim of 0 (which VTK's reader would silently make 1) and NaN.
  const std::string plain = bad + "Plain.nii";
  vtkSmartPointer<vtkImageData> labels = MakeImage();
  labels->GetPointData()->SetActiveScalars("Labels");
  vtkNew<vtkNIFTIImageWriter> nifti;
  nifti->SetInputData(labels);
  nifti->SetFileName(plain.c_str());
  nifti->Write();
  std::string header = ReadAll(plain);
  const float zero = 0.0f, notANumber = std::nanf("");
  std::memcpy(&header[80], &zero, sizeof(float)); // pixdim[1]
  WriteText(bad + "ZeroPixdim.nii", header);
  CheckRejected(bad + "ZeroPixdim.nii", "pixdim[1]");
  std::memcpy(&header[80], &notANumber, sizeof(float));
  WriteText(bad + "NaNPixdim.nii", header);
  CheckRejected(bad + "NaNPixdim.nii", "pixdim[1]");

  // Headers that crash VTK 9.1's reader or make it allocate without data.
  const auto patched = [&](const std::string& name, size_t offset, std::int16_t value)
  {
    std::string copy = ReadAll(plain);
    std::memcpy(&copy[offset], &value, sizeof(value));
    WriteText(bad + name, copy);
    return bad + name;
  };
  CheckRejected(patched("UnknownType.nii", 70, 10250), "unsupported NIfTI datatype 10250");
  CheckRejected(patched("ZeroDim.nii", 44, 0), "dim[2] is 0");
  CheckRejected(patched("HugeDim.nii", 42, 32767), "truncated");
  CheckRejected(patched("BadRank.nii", 40, 9), "dim[0] is 9");
}

void TestWriteErrors(const std::string& directory)
{
  vtkSmartPointer<vtkImageData> image = MakeImage();
  std::string error;
  DC_CHECK(!vtkDeformationIO::Write(image, directory + "/out.png", error));
  DC_CHECK(error.find("unknown extension") != std::string::npos);
  DC_CHECK(!vtkDeformationIO::Write(image, directory + "/two.mhd", error));
  DC_CHECK(
    error.find("name one") != std::string::npos && error.find("Labels") != std::string::npos);
  DC_CHECK(!vtkDeformationIO::Write(image, directory + "/two.nii", error, "Growth"));
  DC_CHECK(error.find("'Growth'") != std::string::npos);
  const std::string unwritable = directory + "/no/such/directory/out";
  for (const char* extension : { ".vti", ".mhd", ".mha", ".nii", ".nii.gz" })
  {
    error.clear();
    DC_CHECK(!vtkDeformationIO::Write(image, unwritable + extension, error, "Labels"));
    DC_CHECK(error.find("'" + unwritable + extension + "'") != std::string::npos);
    DC_CHECK(error.find('\n') == std::string::npos);
  }
  vtkNew<vtkImageData> empty;
  DC_CHECK(!vtkDeformationIO::Write(empty, directory + "/empty.vti", error));
  DC_CHECK(
    vtkDeformationIO::HoldsOneArray("a.NII.GZ") && !vtkDeformationIO::HoldsOneArray("a.vti"));
  DC_CHECK(vtkDeformationIO::IsSupportedFileName("a.MHA") &&
    !vtkDeformationIO::IsSupportedFileName("a.gz"));
}
}

int TestDeformationIO(int argc, char* argv[])
{
  const std::string directory = OutputDirectory(argc, argv);
  TestRoundTrips(directory);
  TestTransformixHeaders(directory);
  TestNIfTIFrame(directory);
  TestMalformedMetaImage(directory);
  TestMalformedOtherFormats(directory);
  TestWriteErrors(directory);
  return deformcast_testing::Result();
}
