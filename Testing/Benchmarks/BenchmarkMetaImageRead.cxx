// Reading a brain-sized field (181 x 217 x 181 x 3 floats, 85 MB, the
// MNI grid at 1 mm) from MetaImage: .mhd + .raw, .mha, and a zlib-compressed
// .mha, each read five times, with the first touch of every value (a sum)
// after each read. Prints a table of milliseconds (best and median).
//   BenchmarkMetaImageRead [DIRECTORY]
#include "vtkDeformationIO.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkZLibDataCompressor.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> BrainSizedField()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(181, 217, 181);
  vtkNew<vtkFloatArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(image->GetNumberOfPoints());
  float* values = u->GetPointer(0);
  for (vtkIdType i = 0; i < u->GetNumberOfValues(); ++i)
  {
    values[i] = static_cast<float>((i * 2654435761u) % 1000) * 1e-3f;
  }
  image->GetPointData()->SetVectors(u);
  return image;
}

/// A compressed .mha as ITK writes it: CompressedDataSize, then the zlib stream.
void WriteCompressed(vtkImageData* image, const std::string& path)
{
  vtkDataArray* u = image->GetPointData()->GetVectors();
  const size_t bytes = static_cast<size_t>(u->GetNumberOfValues()) * sizeof(float);
  vtkNew<vtkZLibDataCompressor> compressor;
  compressor->SetCompressionLevel(1);
  std::vector<unsigned char> compressed(compressor->GetMaximumCompressionSpace(bytes));
  compressed.resize(compressor->Compress(static_cast<const unsigned char*>(u->GetVoidPointer(0)),
    bytes, compressed.data(), compressed.size()));
  std::ofstream stream(path, std::ios::binary);
  stream << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
            "CompressedData = True\nCompressedDataSize = "
         << compressed.size()
         << "\nDimSize = 181 217 181\nElementNumberOfChannels = 3\nElementType = MET_FLOAT\n"
            "ElementDataFile = LOCAL\n";
  stream.write(reinterpret_cast<const char*>(compressed.data()),
    static_cast<std::streamsize>(compressed.size()));
}

double ReadMilliseconds(const std::string& path, double& sum)
{
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  if (!image)
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return -1.0;
  }
  vtkDataArray* u = image->GetPointData()->GetVectors();
  const auto* values = static_cast<const float*>(u->GetVoidPointer(0));
  for (vtkIdType i = 0; i < u->GetNumberOfValues(); ++i)
  {
    sum += values[i];
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}
}

int main(int argc, char* argv[])
{
  const std::string directory = argc > 1 ? argv[1] : ".";
  vtkSmartPointer<vtkImageData> field = BrainSizedField();
  std::string error;
  const std::string mhd = directory + "/BenchmarkBrainField.mhd";
  const std::string mha = directory + "/BenchmarkBrainField.mha";
  const std::string zipped = directory + "/BenchmarkBrainFieldCompressed.mha";
  if (!vtkDeformationIO::Write(field, mhd, error) || !vtkDeformationIO::Write(field, mha, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  WriteCompressed(field, zipped);
  std::printf("%-34s %9s %9s\n", "file (181x217x181x3 float)", "best ms", "median ms");
  double sum = 0.0;
  for (const std::string& path : { mhd, mha, zipped })
  {
    std::vector<double> times;
    for (int run = 0; run < 5; ++run)
    {
      times.push_back(ReadMilliseconds(path, sum));
    }
    std::sort(times.begin(), times.end());
    std::printf("%-34s %9.1f %9.1f\n", path.substr(directory.size() + 1).c_str(), times[0], times[2]);
  }
  std::printf("(checksum %.6g)\n", sum);
  return 0;
}
