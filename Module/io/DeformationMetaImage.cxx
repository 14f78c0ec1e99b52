#include "DeformationMetaImage.h"

#include "DeformationLargeAllocation.h"

#include "vtkByteSwap.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkZLibDataCompressor.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace
{
/// A header longer than this without ElementDataFile is not a MetaImage header.
constexpr std::size_t MaxHeaderBytes = 1 << 20;
/// zlib's largest inflation ratio is about 1032 : 1; a header claiming more
/// from its compressed bytes is lying, and is not allocated for.
constexpr std::uint64_t MaxInflation = 1040;

struct ElementType
{
  const char* Name;
  int VTKType;
};

// MetaIO's MET_LONG is four bytes; VTK's long is eight on LP64, so it maps to int.
const ElementType ElementTypes[] = { { "MET_CHAR", VTK_SIGNED_CHAR },
  { "MET_UCHAR", VTK_UNSIGNED_CHAR }, { "MET_SHORT", VTK_SHORT },
  { "MET_USHORT", VTK_UNSIGNED_SHORT }, { "MET_INT", VTK_INT }, { "MET_UINT", VTK_UNSIGNED_INT },
  { "MET_LONG", VTK_INT }, { "MET_ULONG", VTK_UNSIGNED_INT }, { "MET_LONG_LONG", VTK_LONG_LONG },
  { "MET_ULONG_LONG", VTK_UNSIGNED_LONG_LONG }, { "MET_FLOAT", VTK_FLOAT },
  { "MET_DOUBLE", VTK_DOUBLE } };

/// The MetaIO name of an array's type: by size and signedness, so that
/// char, long and vtkIdType find their fixed-width twin.
const char* MetaTypeName(vtkDataArray* array)
{
  const int type = array->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    return type == VTK_FLOAT ? "MET_FLOAT" : "MET_DOUBLE";
  }
  const bool isSigned = array->GetDataTypeMin() < 0.0;
  switch (array->GetDataTypeSize())
  {
    case 1:
      return isSigned ? "MET_CHAR" : "MET_UCHAR";
    case 2:
      return isSigned ? "MET_SHORT" : "MET_USHORT";
    case 4:
      return isSigned ? "MET_INT" : "MET_UINT";
    case 8:
      return isSigned ? "MET_LONG_LONG" : "MET_ULONG_LONG";
    default:
      return nullptr;
  }
}

std::string Trim(const std::string& text)
{
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  const auto begin = std::find_if(text.begin(), text.end(), notSpace);
  const auto end = std::find_if(text.rbegin(), text.rend(), notSpace).base();
  return begin < end ? std::string(begin, end) : std::string();
}

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// One header line, at most MaxHeaderBytes long: no getline through a huge binary file.
bool ReadLine(std::istream& stream, std::string& line)
{
  line.clear();
  for (int c = stream.get(); c != EOF; c = stream.get())
  {
    if (c == '\n' || line.size() > MaxHeaderBytes)
    {
      return true;
    }
    line += static_cast<char>(c);
  }
  return !line.empty();
}

/// The header's "Key = Value" pairs, up to ElementDataFile (always the last key).
struct HeaderFields
{
  std::map<std::string, std::string> Values;
  std::streamoff DataStart = 0;

  const std::string* Find(std::initializer_list<const char*> aliases) const
  {
    for (const char* key : aliases)
    {
      const auto found = this->Values.find(key);
      if (found != this->Values.end())
      {
        return &found->second;
      }
    }
    return nullptr;
  }
};

bool ReadHeaderFields(std::istream& stream, HeaderFields& fields, std::string& problem)
{
  std::string line;
  std::size_t headerBytes = 0;
  for (int number = 1; ReadLine(stream, line); ++number)
  {
    headerBytes += line.size() + 1;
    const bool binary = std::any_of(
      line.begin(), line.end(), [](unsigned char c) { return c < 32 && c != '\t' && c != '\r'; });
    if (binary || headerBytes > MaxHeaderBytes)
    {
      problem = "line " + std::to_string(number) + " is not text: not a MetaImage header";
      return false;
    }
    if (Trim(line).empty())
    {
      continue;
    }
    const std::size_t equals = line.find('=');
    if (equals == std::string::npos)
    {
      problem = "line " + std::to_string(number) + " is not 'Key = Value': not a MetaImage header";
      return false;
    }
    const std::string key = Trim(line.substr(0, equals));
    fields.Values[key] = Trim(line.substr(equals + 1));
    if (key == "ElementDataFile")
    {
      fields.DataStart = stream.tellg();
      return true;
    }
  }
  problem = "the header ends without an ElementDataFile line";
  return false;
}

/// Exactly @a count finite numbers, or a problem naming the key.
bool ParseNumbers(
  const std::string& key, const std::string& text, int count, double* values, std::string& problem)
{
  std::istringstream stream(text);
  std::string token;
  int parsed = 0;
  bool valid = true;
  while (valid && stream >> token)
  {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    valid = parsed < count && *end == '\0' && std::isfinite(value);
    if (valid)
    {
      values[parsed++] = value;
    }
  }
  if (!valid || parsed != count)
  {
    problem = key + " needs " + std::to_string(count) + " finite numbers, not '" + text + "'";
    return false;
  }
  return true;
}

bool ParseBoolean(
  const std::string& key, const std::string& text, bool& value, std::string& problem)
{
  const std::string lower = Lower(text);
  value = lower == "true" || lower == "1";
  if (!value && lower != "false" && lower != "0")
  {
    problem = key + " must be True or False, not '" + text + "'";
    return false;
  }
  return true;
}

/// Everything the header says about the image and where its data lies.
struct MetaImageInfo
{
  int Dimensions = 0;
  std::array<double, 3> Size = { 1, 1, 1 };
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  int Channels = 1;
  int VTKType = 0;
  bool BigEndian = false;
  bool Compressed = false;
  double CompressedSize = -1;
  double HeaderSize = 0;
  std::string DataFile;
  std::streamoff DataStart = 0;
};

bool InterpretLayout(const HeaderFields& fields, MetaImageInfo& info, std::string& problem)
{
  const std::string* objectType = fields.Find({ "ObjectType" });
  if (objectType && Lower(*objectType) != "image")
  {
    problem = "ObjectType is '" + *objectType + "', not Image";
    return false;
  }
  double dimensions = 0;
  const std::string* nDims = fields.Find({ "NDims" });
  if (!nDims || !ParseNumbers("NDims", *nDims, 1, &dimensions, problem) || dimensions < 1 ||
    dimensions > 3 || dimensions != std::floor(dimensions))
  {
    problem = "NDims must be 1, 2 or 3";
    return false;
  }
  info.Dimensions = static_cast<int>(dimensions);
  const std::string* dimSize = fields.Find({ "DimSize" });
  if (!dimSize)
  {
    problem = "the header has no DimSize";
    return false;
  }
  if (!ParseNumbers("DimSize", *dimSize, info.Dimensions, info.Size.data(), problem))
  {
    return false;
  }
  for (double size : info.Size)
  {
    if (size < 1 || size > std::numeric_limits<int>::max() || size != std::floor(size))
    {
      problem = "DimSize must hold whole numbers of at least 1, not '" + *dimSize + "'";
      return false;
    }
  }
  double channels = 1;
  const std::string* channelText = fields.Find({ "ElementNumberOfChannels" });
  if (channelText &&
    (!ParseNumbers("ElementNumberOfChannels", *channelText, 1, &channels, problem) ||
      channels < 1 || channels > 4096 || channels != std::floor(channels)))
  {
    problem = "ElementNumberOfChannels must be a whole number from 1 to 4096";
    return false;
  }
  info.Channels = static_cast<int>(channels);
  const std::string* elementType = fields.Find({ "ElementType" });
  const auto known = std::find_if(std::begin(ElementTypes), std::end(ElementTypes),
    [&](const ElementType& type) { return elementType && *elementType == type.Name; });
  if (known == std::end(ElementTypes))
  {
    problem = elementType ? "unsupported ElementType '" + *elementType + "'"
                          : "the header has no ElementType";
    return false;
  }
  info.VTKType = known->VTKType;
  // Keeps DataBytes exact in 64 bits; the data file bounds it further.
  if (info.Size[0] * info.Size[1] * info.Size[2] * info.Channels *
      vtkDataArray::GetDataTypeSize(info.VTKType) >
    0x1p53)
  {
    problem = "DimSize '" + *dimSize + "' is too large";
    return false;
  }
  return true;
}

bool InterpretGeometry(const HeaderFields& fields, MetaImageInfo& info, std::string& problem)
{
  const int n = info.Dimensions;
  if (const std::string* spacing = fields.Find({ "ElementSpacing" }))
  {
    if (!ParseNumbers("ElementSpacing", *spacing, n, info.Spacing, problem))
    {
      return false;
    }
    if (std::any_of(info.Spacing, info.Spacing + n, [](double h) { return !(h > 0.0); }))
    {
      problem = "ElementSpacing must be positive, not '" + *spacing + "'";
      return false;
    }
  }
  if (const std::string* offset = fields.Find({ "Offset", "Position", "Origin" }))
  {
    if (!ParseNumbers("Offset", *offset, n, info.Origin, problem))
    {
      return false;
    }
  }
  if (const std::string* transform = fields.Find({ "TransformMatrix", "Rotation", "Orientation" }))
  {
    double columns[9];
    if (!ParseNumbers("TransformMatrix", *transform, n * n, columns, problem))
    {
      return false;
    }
    for (int axis = 0; axis < n; ++axis)
    {
      for (int row = 0; row < n; ++row)
      {
        info.Direction[3 * row + axis] = columns[axis * n + row];
      }
    }
  }
  return true;
}

bool InterpretStorage(const HeaderFields& fields, MetaImageInfo& info, std::string& problem)
{
  bool binary = true;
  if (const std::string* binaryData = fields.Find({ "BinaryData" }))
  {
    if (!ParseBoolean("BinaryData", *binaryData, binary, problem))
    {
      return false;
    }
  }
  if (!binary)
  {
    problem = "ASCII MetaImage data (BinaryData = False) is not supported";
    return false;
  }
  const std::string* byteOrder = fields.Find({ "BinaryDataByteOrderMSB", "ElementByteOrderMSB" });
  const std::string* compressed = fields.Find({ "CompressedData" });
  if ((byteOrder && !ParseBoolean("BinaryDataByteOrderMSB", *byteOrder, info.BigEndian, problem)) ||
    (compressed && !ParseBoolean("CompressedData", *compressed, info.Compressed, problem)))
  {
    return false;
  }
  const std::string* compressedSize = fields.Find({ "CompressedDataSize" });
  const std::string* headerSize = fields.Find({ "HeaderSize" });
  if ((compressedSize &&
        !ParseNumbers("CompressedDataSize", *compressedSize, 1, &info.CompressedSize, problem)) ||
    (headerSize && !ParseNumbers("HeaderSize", *headerSize, 1, &info.HeaderSize, problem)))
  {
    return false;
  }
  info.DataFile = *fields.Find({ "ElementDataFile" });
  info.DataStart = fields.DataStart;
  if (Lower(info.DataFile) == "list" || info.DataFile.find('%') != std::string::npos ||
    info.DataFile.empty())
  {
    problem = "ElementDataFile '" + info.DataFile + "' is not supported (LOCAL or one file)";
    return false;
  }
  return true;
}

std::uint64_t DataBytes(const MetaImageInfo& info)
{
  return static_cast<std::uint64_t>(info.Size[0]) * static_cast<std::uint64_t>(info.Size[1]) *
    static_cast<std::uint64_t>(info.Size[2]) * static_cast<std::uint64_t>(info.Channels) *
    static_cast<std::uint64_t>(vtkDataArray::GetDataTypeSize(info.VTKType));
}

/// A file named in a header: relative names are beside the header.
std::string Beside(const std::string& headerPath, const std::string& fileName)
{
  if (vtksys::SystemTools::FileIsFullPath(fileName))
  {
    return fileName;
  }
  const std::string directory = vtksys::SystemTools::GetFilenamePath(headerPath);
  return directory.empty() ? fileName : directory + "/" + fileName;
}

std::string DataPath(const std::string& headerPath, const MetaImageInfo& info)
{
  return Lower(info.DataFile) == "local" ? headerPath : Beside(headerPath, info.DataFile);
}

bool ReadCompressed(std::istream& stream, std::uint64_t compressedBytes, unsigned char* destination,
  std::uint64_t expected, std::string& problem)
{
  std::vector<unsigned char> compressed(compressedBytes);
  stream.read(
    reinterpret_cast<char*>(compressed.data()), static_cast<std::streamsize>(compressedBytes));
  vtkNew<vtkZLibDataCompressor> inflater;
  if (!stream ||
    inflater->Uncompress(compressed.data(), compressed.size(), destination, expected) != expected)
  {
    problem = "the compressed data does not inflate to the " + std::to_string(expected) +
      " bytes that DimSize, channels and ElementType need";
    return false;
  }
  return true;
}

/**
 * Allocates @a array and fills it from the data file. The file's length
 * bounds what a header may claim (zlib's ratio for compressed data), so a
 * lying header is rejected before anything is allocated for it.
 */
bool ReadData(const std::string& headerPath, const MetaImageInfo& info, vtkDataArray* array,
  std::string& problem)
{
  const std::string dataPath = DataPath(headerPath, info);
  std::ifstream stream(dataPath, std::ios::binary);
  if (!vtksys::SystemTools::FileExists(dataPath, true) || !stream)
  {
    problem = "the data file '" + dataPath + "' (ElementDataFile) cannot be opened";
    return false;
  }
  stream.seekg(0, std::ios::end);
  const std::uint64_t length = static_cast<std::uint64_t>(stream.tellg());
  const std::uint64_t start =
    dataPath == headerPath ? static_cast<std::uint64_t>(info.DataStart) : 0;
  const std::uint64_t available = length > start ? length - start : 0;
  const std::uint64_t expected = DataBytes(info);
  const std::uint64_t compressedBytes =
    info.CompressedSize >= 0 ? static_cast<std::uint64_t>(info.CompressedSize) : available;
  const std::uint64_t skip = info.Compressed        ? 0
    : info.HeaderSize > 0                           ? static_cast<std::uint64_t>(info.HeaderSize)
    : info.HeaderSize == -1 && available > expected ? available - expected
                                                    : 0;
  const bool fits = info.Compressed
    ? compressedBytes <= available && expected <= MaxInflation * compressedBytes + 64
    : skip + expected <= available;
  if (!fits)
  {
    problem = "truncated: " + std::to_string(available) +
      " bytes of data where DimSize, channels and ElementType need " + std::to_string(expected);
    return false;
  }
  // A field is read once, whole: on 4 KiB pages the copy into fresh memory
  // and the first touch after it took more than the measures themselves
  // (BenchmarkMeasuresOneShot), on 2 MiB pages a tenth of that.
  void* memory = deformcast::AllocateLarge(static_cast<size_t>(expected));
  if (!memory)
  {
    problem = "not enough memory for " + std::to_string(expected) + " bytes";
    return false;
  }
  array->SetVoidArray(memory, static_cast<vtkIdType>(expected / array->GetDataTypeSize()), 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  auto* destination = static_cast<unsigned char*>(array->GetVoidPointer(0));
  stream.seekg(static_cast<std::streamoff>(start + skip));
  if (info.Compressed)
  {
    return ReadCompressed(stream, compressedBytes, destination, expected, problem);
  }
  stream.read(reinterpret_cast<char*>(destination), static_cast<std::streamsize>(expected));
  if (!stream)
  {
    problem = "reading the data failed";
    return false;
  }
  return true;
}

bool HostIsBigEndian()
{
#ifdef VTK_WORDS_BIGENDIAN
  return true;
#else
  return false;
#endif
}

/// The values of @a count numbers, separated by spaces, at full precision.
template <typename Values>
std::string Join(const Values& values, int count)
{
  std::ostringstream text;
  text.precision(17);
  for (int i = 0; i < count; ++i)
  {
    text << (i ? " " : "") << values[i];
  }
  return text.str();
}

std::string HeaderText(vtkImageData* image, vtkDataArray* array, const std::string& dataFile)
{
  int extent[6];
  image->GetExtent(extent);
  double origin[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], origin);
  const double* direction = image->GetDirectionMatrix()->GetData();
  double columns[9];
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int row = 0; row < 3; ++row)
    {
      columns[3 * axis + row] = direction[3 * row + axis];
    }
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  std::ostringstream header;
  header << "ObjectType = Image\nNDims = 3\nBinaryData = True\n"
         << "BinaryDataByteOrderMSB = " << (HostIsBigEndian() ? "True" : "False") << "\n"
         << "CompressedData = False\n"
         << "TransformMatrix = " << Join(columns, 9) << "\n"
         << "Offset = " << Join(origin, 3) << "\n"
         << "CenterOfRotation = 0 0 0\n"
         << "ElementSpacing = " << Join(image->GetSpacing(), 3) << "\n"
         << "DimSize = " << Join(dimensions, 3) << "\n";
  if (array->GetNumberOfComponents() > 1)
  {
    header << "ElementNumberOfChannels = " << array->GetNumberOfComponents() << "\n";
  }
  header << "ElementType = " << MetaTypeName(array) << "\n"
         << "ElementDataFile = " << dataFile << "\n";
  return header.str();
}
}

namespace deformcast
{
vtkSmartPointer<vtkImageData> ReadMetaImage(const std::string& path, std::string& problem)
{
  std::ifstream stream(path, std::ios::binary);
  HeaderFields fields;
  MetaImageInfo info;
  if (!stream || !ReadHeaderFields(stream, fields, problem) ||
    !InterpretLayout(fields, info, problem) || !InterpretGeometry(fields, info, problem) ||
    !InterpretStorage(fields, info, problem))
  {
    return nullptr;
  }
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(info.VTKType));
  array->SetNumberOfComponents(info.Channels);
  if (!ReadData(path, info, array, problem))
  {
    return nullptr;
  }
  if (info.BigEndian != HostIsBigEndian())
  {
    vtkByteSwap::SwapVoidRange(array->GetVoidPointer(0),
      static_cast<std::size_t>(array->GetNumberOfValues()), array->GetDataTypeSize());
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(
    static_cast<int>(info.Size[0]), static_cast<int>(info.Size[1]), static_cast<int>(info.Size[2]));
  image->SetSpacing(info.Spacing);
  image->SetOrigin(info.Origin);
  image->SetDirectionMatrix(info.Direction);
  image->GetPointData()->AddArray(array);
  return image;
}

bool WriteMetaImage(
  vtkImageData* image, vtkDataArray* array, const std::string& path, std::string& problem)
{
  if (!MetaTypeName(array))
  {
    problem = std::string("arrays of type ") + array->GetDataTypeAsString() +
      " cannot be written as MetaImage";
    return false;
  }
  vtkSmartPointer<vtkDataArray> contiguous = array;
  if (!array->HasStandardMemoryLayout())
  {
    contiguous = vtkSmartPointer<vtkDataArray>::Take(array->NewInstance());
    contiguous->DeepCopy(array);
  }
  const bool local = Lower(vtksys::SystemTools::GetFilenameLastExtension(path)) == ".mha";
  const std::string rawName = vtksys::SystemTools::GetFilenameWithoutLastExtension(path) + ".raw";
  const auto writeValues = [&contiguous](std::ofstream& stream)
  {
    stream.write(static_cast<const char*>(contiguous->GetVoidPointer(0)),
      static_cast<std::streamsize>(
        contiguous->GetNumberOfValues() * contiguous->GetDataTypeSize()));
    stream.close();
    return static_cast<bool>(stream);
  };

  std::ofstream header(path, std::ios::binary);
  header << HeaderText(image, contiguous, local ? "LOCAL" : rawName);
  if (local)
  {
    if (!writeValues(header))
    {
      problem = "cannot write the file";
      return false;
    }
    return true;
  }
  header.close();
  if (!header)
  {
    problem = "cannot write the file";
    return false;
  }
  const std::string rawPath = Beside(path, rawName);
  std::ofstream raw(rawPath, std::ios::binary);
  if (!writeValues(raw))
  {
    problem = "cannot write '" + rawPath + "'";
    return false;
  }
  return true;
}
}
