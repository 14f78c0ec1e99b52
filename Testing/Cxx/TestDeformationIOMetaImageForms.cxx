// MetaImage header forms that reading through VTK's MetaIO gained over
// DeformCast's own parser: ElementDataFile = LIST (one file a slice),
// ASCII values (BinaryData = False), a data file found as NAME.gz when NAME
// is missing, and ElementSize standing in for ElementSpacing. Each reads
// with the geometry and values written by hand here.
#include "DeformCastTesting.h"
#include "vtkDeformationIO.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtk_zlib.h>

#include <fstream>
#include <string>
#include <vector>

namespace
{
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

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string Floats(const std::vector<float>& values)
{
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
}

/// 3 x 2 x 2 points, one float each: 0.5 * index - 1.
std::vector<float> Values()
{
  std::vector<float> values(12);
  for (size_t i = 0; i < values.size(); ++i)
  {
    values[i] = 0.5f * static_cast<float>(i) - 1.0f;
  }
  return values;
}

vtkSmartPointer<vtkImageData> ReadOrReport(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  DC_CHECK(image != nullptr);
  if (!image)
  {
    std::cerr << "  " << error << "\n";
  }
  return image;
}

void CheckImage(const std::string& path, const double spacing[3])
{
  vtkSmartPointer<vtkImageData> image = ReadOrReport(path);
  if (!image)
  {
    return;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 3 && dimensions[1] == 2 && dimensions[2] == 2);
  for (int axis = 0; axis < 3; ++axis)
  {
    DC_CHECK(image->GetSpacing()[axis] == spacing[axis]);
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const std::vector<float> values = Values();
  DC_CHECK(scalars && scalars->GetNumberOfTuples() == 12 && scalars->GetDataType() == VTK_FLOAT);
  for (vtkIdType i = 0; scalars && i < 12; ++i)
  {
    DC_CHECK(scalars->GetComponent(i, 0) == values[static_cast<size_t>(i)]);
  }
}

const char* const Header = "ObjectType = Image\nNDims = 3\nDimSize = 3 2 2\n"
                           "ElementSpacing = 0.5 1 2\nElementType = MET_FLOAT\n";
const double Spacing[3] = { 0.5, 1.0, 2.0 };
}

int TestDeformationIOMetaImageForms(int argc, char* argv[])
{
  const std::string directory = OutputDirectory(argc, argv);
  const std::vector<float> values = Values();

  // One file per z slice, listed after the header.
  const std::vector<float> first(values.begin(), values.begin() + 6);
  const std::vector<float> second(values.begin() + 6, values.end());
  WriteBytes(directory + "/FormsSlice0.raw", Floats(first));
  WriteBytes(directory + "/FormsSlice1.raw", Floats(second));
  WriteBytes(directory + "/FormsList.mhd",
    std::string(Header) + "ElementDataFile = LIST\nFormsSlice0.raw\nFormsSlice1.raw\n");
  CheckImage(directory + "/FormsList.mhd", Spacing);

  // Values as text.
  WriteBytes(directory + "/FormsAscii.mha",
    std::string(Header) + "BinaryData = False\nElementDataFile = LOCAL\n"
                          "-1 -0.5 0 0.5 1 1.5\n2 2.5 3 3.5 4 4.5\n");
  CheckImage(directory + "/FormsAscii.mha", Spacing);

  // FormsGzip.raw is missing: MetaIO reads FormsGzip.raw.gz, gzip-compressed.
  const std::string raw = Floats(values);
  std::vector<unsigned char> gzip(compressBound(static_cast<uLong>(raw.size())) + 32);
  z_stream deflater{};
  deflateInit2(&deflater, 6, Z_DEFLATED, 31, 8, Z_DEFAULT_STRATEGY); // 31: gzip wrapper
  deflater.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  deflater.avail_in = static_cast<uInt>(raw.size());
  deflater.next_out = gzip.data();
  deflater.avail_out = static_cast<uInt>(gzip.size());
  DC_CHECK(deflate(&deflater, Z_FINISH) == Z_STREAM_END);
  gzip.resize(deflater.total_out);
  deflateEnd(&deflater);
  WriteBytes(directory + "/FormsGzip.raw.gz", std::string(gzip.begin(), gzip.end()));
  WriteBytes(directory + "/FormsGzip.mhd", std::string(Header) + "ElementDataFile = FormsGzip.raw\n");
  CheckImage(directory + "/FormsGzip.mhd", Spacing);

  // ElementSize (the voxel's extent) is the spacing where ElementSpacing is absent.
  WriteBytes(directory + "/FormsElementSize.mha",
    "NDims = 3\nDimSize = 3 2 2\nElementSize = 0.25 4 8\nElementType = MET_FLOAT\n"
    "ElementDataFile = LOCAL\n" +
      raw);
  const double elementSize[3] = { 0.25, 4.0, 8.0 };
  CheckImage(directory + "/FormsElementSize.mha", elementSize);
  return deformcast_testing::Result();
}
