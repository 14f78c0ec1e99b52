#include "DeformationMetaImage.h"

#include "DeformationLargeAllocation.h"

#include "vtkByteSwap.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtk_zlib.h"

#include <vtkmetaio/metaImage.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace
{
using namespace vtkmetaio;

/// A header longer than this without ElementDataFile is not a MetaImage header.
constexpr std::size_t MaxHeaderBytes = 1 << 20;
/// MetaIO strcpy()s string values (Name, Comment, ObjectType, ...) and
/// unknown keys into 255-byte members.
constexpr std::size_t MaxStringValue = 254;
/// zlib's largest inflation ratio is about 1032 : 1; a header claiming more
/// from its compressed bytes is lying, and is not allocated for.
constexpr std::uint64_t MaxInflation = 1040;

struct ElementType
{
  MET_ValueEnumType Meta;
  int VTKType;
};

// MetaIO's MET_LONG is four bytes; VTK's long is eight on LP64, so it maps to int.
const ElementType ElementTypes[] = { { MET_CHAR, VTK_SIGNED_CHAR },
  { MET_UCHAR, VTK_UNSIGNED_CHAR }, { MET_SHORT, VTK_SHORT }, { MET_USHORT, VTK_UNSIGNED_SHORT },
  { MET_INT, VTK_INT }, { MET_UINT, VTK_UNSIGNED_INT }, { MET_LONG, VTK_INT },
  { MET_ULONG, VTK_UNSIGNED_INT }, { MET_LONG_LONG, VTK_LONG_LONG },
  { MET_ULONG_LONG, VTK_UNSIGNED_LONG_LONG }, { MET_FLOAT, VTK_FLOAT },
  { MET_DOUBLE, VTK_DOUBLE } };

/// The MetaIO type of an array's values: by size and signedness, so that
/// char, long and vtkIdType find their fixed-width twin.
MET_ValueEnumType MetaType(vtkDataArray* array)
{
  const int type = array->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    return type == VTK_FLOAT ? MET_FLOAT : MET_DOUBLE;
  }
  const bool isSigned = array->GetDataTypeMin() < 0.0;
  switch (array->GetDataTypeSize())
  {
    case 1:
      return isSigned ? MET_CHAR : MET_UCHAR;
    case 2:
      return isSigned ? MET_SHORT : MET_USHORT;
    case 4:
      return isSigned ? MET_INT : MET_UINT;
    case 8:
      return isSigned ? MET_LONG_LONG : MET_ULONG_LONG;
    default:
      return MET_NONE;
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

/**
 * What MetaIO prints to std::cerr while it runs, instead of the terminal:
 * its errors (a data file it cannot open, data it cannot read completely,
 * zlib failing) become the reader's message, and print nothing. It swaps
 * std::cerr's buffer: one read or write at a time, like the rest of VTK's
 * readers.
 */
class MetaIOMessages
{
public:
  MetaIOMessages()
    : Saved(std::cerr.rdbuf(this->Text.rdbuf()))
  {
  }
  ~MetaIOMessages() { std::cerr.rdbuf(this->Saved); }
  MetaIOMessages(const MetaIOMessages&) = delete;
  MetaIOMessages& operator=(const MetaIOMessages&) = delete;

  /// The first line MetaIO printed; empty when it printed nothing.
  std::string FirstLine() const
  {
    const std::string text = this->Text.str();
    return Trim(text.substr(0, text.find('\n')));
  }

private:
  std::ostringstream Text;
  std::streambuf* Saved;
};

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

/**
 * The header's "Key = Value" pairs, up to ElementDataFile (always the last
 * key), as text, checked before MetaIO reads them: VTK 9.1's MetaIO copies
 * NDims x NDims TransformMatrix values into 100 doubles and NDims sizes into
 * 10 ints, takes "nan" or a missing number as the start of the next line,
 * casts DimSize to int unchecked and string values into 255 bytes.
 */
struct HeaderText
{
  std::map<std::string, std::string> Values;
  std::streamoff DataStart = 0;

  const std::string* Find(const char* key) const
  {
    const auto found = this->Values.find(key);
    return found == this->Values.end() ? nullptr : &found->second;
  }
};

/// How many numbers a key MetaIO reads as numbers needs: -1 for NDims of them,
/// -2 for NDims x NDims; 0 for keys read as text.
int NumberCount(const std::string& key)
{
  static const std::map<std::string, int> counts = { { "NDims", 1 }, { "ID", 1 }, { "ParentID", 1 },
    { "CompressedDataSize", 1 }, { "HeaderSize", 1 }, { "ElementMin", 1 }, { "ElementMax", 1 },
    { "ElementNumberOfChannels", 1 }, { "ElementNBits", 1 },
    { "ElementToIntensityFunctionSlope", 1 }, { "ElementToIntensityFunctionOffset", 1 },
    { "Color", 4 }, { "DimSize", -1 }, { "ElementSpacing", -1 }, { "ElementSize", -1 },
    { "Offset", -1 }, { "Position", -1 }, { "Origin", -1 }, { "ImagePosition", -1 },
    { "CenterOfRotation", -1 }, { "SequenceID", -1 }, { "TransformMatrix", -2 }, { "Rotation", -2 },
    { "Orientation", -2 } };
  const auto found = counts.find(key);
  return found == counts.end() ? 0 : found->second;
}

/// Exactly @a count finite numbers, or a problem naming the key.
bool ParseNumbers(const std::string& key, const std::string& text, int count,
  std::vector<double>& values, std::string& problem)
{
  std::istringstream stream(text);
  std::string token;
  values.clear();
  bool valid = true;
  while (valid && stream >> token)
  {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    valid = static_cast<int>(values.size()) < count && *end == '\0' && std::isfinite(value);
    values.push_back(value);
  }
  if (!valid || static_cast<int>(values.size()) != count)
  {
    problem = key + " needs " + std::to_string(count) + " finite numbers, not '" + text + "'";
    return false;
  }
  return true;
}

bool IsWhole(double value, double low, double high)
{
  return value >= low && value <= high && value == std::floor(value);
}

/// The checks of one number-valued key; @a dimensions is NDims so far.
bool CheckNumbers(
  const std::string& key, const std::string& value, int& dimensions, std::string& problem)
{
  const int count = NumberCount(key);
  if (count < 0 && dimensions == 0)
  {
    problem = key + " comes before NDims";
    return false;
  }
  std::vector<double> numbers;
  if (!ParseNumbers(key, value,
        count == -1     ? dimensions
          : count == -2 ? dimensions * dimensions
                        : count,
        numbers, problem))
  {
    return false;
  }
  const double intMax = std::numeric_limits<int>::max();
  if (key == "NDims" && !IsWhole(numbers[0], 1, 3))
  {
    problem = "NDims must be 1, 2 or 3";
    return false;
  }
  if (key == "DimSize" &&
    !std::all_of(numbers.begin(), numbers.end(), [&](double n) { return IsWhole(n, 1, intMax); }))
  {
    problem = "DimSize must hold whole numbers of at least 1, not '" + value + "'";
    return false;
  }
  if (key == "ElementNumberOfChannels" && !IsWhole(numbers[0], 1, 4096))
  {
    problem = "ElementNumberOfChannels must be a whole number from 1 to 4096";
    return false;
  }
  // MetaIO casts these to int.
  const bool integer = key == "ID" || key == "ParentID" || key == "ElementNBits";
  if ((integer && !IsWhole(numbers[0], -intMax, intMax)) ||
    (key == "HeaderSize" && !IsWhole(numbers[0], -1, intMax)) ||
    (key == "CompressedDataSize" && !IsWhole(numbers[0], 0, 0x1p53)))
  {
    problem = key + " must be a whole number, not '" + value + "'";
    return false;
  }
  if (key == "NDims")
  {
    dimensions = static_cast<int>(numbers[0]);
  }
  return true;
}

bool ReadHeaderText(const std::string& path, HeaderText& header, std::string& problem)
{
  std::ifstream stream(path, std::ios::binary);
  std::string line;
  std::size_t headerBytes = 0;
  int dimensions = 0;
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
    const std::string value = Trim(line.substr(equals + 1));
    // MetaIO ends a key at '=' or ':' and strcpy()s one it does not know
    // into 255 bytes too.
    if (Trim(line.substr(0, line.find_first_of("=:"))).size() > MaxStringValue)
    {
      problem = "line " + std::to_string(number) + "'s key is longer than " +
        std::to_string(MaxStringValue) + " characters";
      return false;
    }
    if (NumberCount(key) != 0 && !CheckNumbers(key, value, dimensions, problem))
    {
      return false;
    }
    if (NumberCount(key) == 0 && value.size() > MaxStringValue)
    {
      problem = key + " is longer than " + std::to_string(MaxStringValue) + " characters";
      return false;
    }
    header.Values[key] = value;
    if (key == "ElementDataFile")
    {
      header.DataStart = stream.tellg();
      if (dimensions == 0 || !header.Find("DimSize") || !header.Find("ElementType"))
      {
        problem = dimensions == 0  ? "the header has no NDims"
          : header.Find("DimSize") ? "the header has no ElementType"
                                   : "the header has no DimSize";
        return false;
      }
      return true;
    }
  }
  problem = "the header ends without an ElementDataFile line";
  return false;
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

std::uint64_t FileLength(const std::string& path)
{
  return vtksys::SystemTools::FileExists(path, true)
    ? static_cast<std::uint64_t>(vtksys::SystemTools::FileLength(path))
    : 0;
}

/// What the header says about the image and where its data lies.
struct MetaImageInfo
{
  int VTKType = 0;
  int Channels = 1;
  int Size[3] = { 1, 1, 1 };
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::uint64_t Bytes = 0;
};

bool InterpretHeader(const vtkmetaio::MetaImage& meta, const HeaderText& header,
  MetaImageInfo& info, std::string& problem)
{
  if (Lower(meta.ObjectTypeName()) != "image")
  {
    problem = std::string("ObjectType is '") + meta.ObjectTypeName() + "', not Image";
    return false;
  }
  const auto known = std::find_if(std::begin(ElementTypes), std::end(ElementTypes),
    [&](const ElementType& type) { return type.Meta == meta.ElementType(); });
  if (known == std::end(ElementTypes))
  {
    problem = "unsupported ElementType '" + *header.Find("ElementType") + "'";
    return false;
  }
  info.VTKType = known->VTKType;
  info.Channels = meta.ElementNumberOfChannels();
  const int n = meta.NDims();
  for (int axis = 0; axis < n; ++axis)
  {
    info.Size[axis] = meta.DimSize(axis);
    info.Spacing[axis] = meta.ElementSpacing(axis);
    info.Origin[axis] = meta.Offset(axis);
    // TransformMatrix lists the direction column by column (ITK's reading):
    // its row i is the physical direction of index axis i.
    for (int row = 0; row < n; ++row)
    {
      info.Direction[3 * row + axis] = meta.TransformMatrix(axis, row);
    }
  }
  if (std::any_of(info.Spacing, info.Spacing + n, [](double h) { return !(h > 0.0); }))
  {
    const std::string* spacing = header.Find("ElementSpacing");
    problem = "ElementSpacing must be positive, not '" + (spacing ? *spacing : "0") + "'";
    return false;
  }
  // Exact in 64 bits: each factor is below 2^31, and the product is bounded
  // before it is formed.
  const double bytes = static_cast<double>(info.Size[0]) * info.Size[1] * info.Size[2] *
    info.Channels * vtkDataArray::GetDataTypeSize(info.VTKType);
  if (bytes > 0x1p53)
  {
    problem = "DimSize '" + *header.Find("DimSize") + "' is too large";
    return false;
  }
  info.Bytes = static_cast<std::uint64_t>(bytes);
  return true;
}

/// The inflated length of @a bytes compressed bytes at @a offset in @a path,
/// counted up to @a limit + 1 without keeping them; -1 where zlib fails.
std::int64_t InflatedLength(
  const std::string& path, std::uint64_t offset, std::uint64_t bytes, std::uint64_t limit)
{
  std::ifstream stream(path, std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(offset));
  z_stream inflater{};
  if (inflateInit2(&inflater, 47) != Z_OK) // zlib or gzip, as MetaIO reads them
  {
    return -1;
  }
  std::vector<unsigned char> input(1 << 20), output(1 << 20);
  std::uint64_t inflated = 0;
  int status = Z_OK;
  while (status == Z_OK && inflated <= limit && bytes > 0)
  {
    stream.read(reinterpret_cast<char*>(input.data()),
      static_cast<std::streamsize>(std::min<std::uint64_t>(bytes, input.size())));
    const auto read = static_cast<uInt>(stream.gcount());
    if (read == 0)
    {
      break;
    }
    bytes -= read;
    inflater.next_in = input.data();
    inflater.avail_in = read;
    do
    {
      inflater.next_out = output.data();
      inflater.avail_out = static_cast<uInt>(output.size());
      status = inflate(&inflater, Z_NO_FLUSH);
      inflated += output.size() - inflater.avail_out;
    } while (status == Z_OK && inflater.avail_out == 0 && inflated <= limit);
  }
  inflateEnd(&inflater);
  return status == Z_OK || status == Z_STREAM_END || status == Z_BUF_ERROR
    ? static_cast<std::int64_t>(inflated)
    : -1;
}

/// The problem of data shorter than DimSize, channels and ElementType need.
std::string TruncatedProblem(std::uint64_t available, const MetaImageInfo& info)
{
  return "truncated: " + std::to_string(available) +
    " bytes of data where DimSize, channels and ElementType need " + std::to_string(info.Bytes);
}

/// Where the data of @a path's header lie (@a dataPath), whether they are
/// compressed (MetaIO's NAME.gz and NAME.Z too), and how many bytes there
/// are; false, with @a problem, where they cannot be read.
bool FindData(const std::string& path, const vtkmetaio::MetaImage& meta, const HeaderText& header,
  std::string& dataPath, bool& compressed, std::uint64_t& available, std::string& problem)
{
  const std::string dataFile = meta.ElementDataFileName();
  const bool local = Lower(dataFile) == "local";
  if (dataFile.find('%') != std::string::npos)
  {
    problem = "ElementDataFile '" + dataFile + "': file patterns are not supported";
    return false;
  }
  dataPath = local ? path : Beside(path, dataFile);
  available = 0;
  compressed = meta.CompressedData();
  if (dataFile.compare(0, 4, "LIST") == 0)
  {
    // One file name a line after the header.
    std::ifstream stream(path, std::ios::binary);
    stream.seekg(header.DataStart);
    std::string line;
    while (ReadLine(stream, line))
    {
      if (!Trim(line).empty())
      {
        available += FileLength(Beside(path, Trim(line)));
      }
    }
    if (compressed)
    {
      problem = "compressed ElementDataFile = LIST data is not supported";
      return false;
    }
    return true;
  }
  if (local)
  {
    const std::uint64_t length = FileLength(path);
    available = length > static_cast<std::uint64_t>(header.DataStart)
      ? length - static_cast<std::uint64_t>(header.DataStart)
      : 0;
    return true;
  }
  for (const char* extension : { "", ".gz", ".Z" })
  {
    if (vtksys::SystemTools::FileExists(dataPath + extension, true))
    {
      dataPath += extension;
      compressed = compressed || *extension;
      break;
    }
  }
  if (!vtksys::SystemTools::FileExists(dataPath, true))
  {
    problem = "the data file '" + dataPath + "' (ElementDataFile) cannot be opened";
    return false;
  }
  available = FileLength(dataPath);
  return true;
}

/// Whether @a available bytes of compressed data (at @a dataPath, LOCAL
/// after the header) inflate to what the header says.
bool CompressedDataFits(const std::string& dataPath, bool local, const HeaderText& header,
  const MetaImageInfo& info, std::uint64_t available, std::string& problem)
{
  const std::string* compressedSize = header.Find("CompressedDataSize");
  if (local && !compressedSize)
  {
    problem = "compressed LOCAL data needs CompressedDataSize";
    return false;
  }
  const std::uint64_t compressedBytes = compressedSize
    ? static_cast<std::uint64_t>(std::strtod(compressedSize->c_str(), nullptr))
    : available;
  if (compressedBytes > available || info.Bytes > MaxInflation * compressedBytes + 64)
  {
    problem = TruncatedProblem(available, info);
    return false;
  }
  const std::int64_t inflated = InflatedLength(dataPath,
    local ? static_cast<std::uint64_t>(header.DataStart) : 0, compressedBytes, info.Bytes);
  if (inflated < 0 || static_cast<std::uint64_t>(inflated) < info.Bytes)
  {
    problem = "the compressed data does not inflate to the " + std::to_string(info.Bytes) +
      " bytes that DimSize, channels and ElementType need";
    return false;
  }
  return true;
}

/**
 * Whether the data the header points to can hold what it claims, checked
 * before anything is allocated for it: raw data by its length, ASCII data
 * by two characters a value, compressed data by inflating it once, into
 * nothing. MetaIO checks none of this (it reads short compressed data
 * silently), and reads LOCAL compressed data from the file's start unless
 * CompressedDataSize says how much there is.
 */
bool DataFits(const std::string& path, const vtkmetaio::MetaImage& meta, const HeaderText& header,
  const MetaImageInfo& info, std::string& problem)
{
  std::string dataPath;
  bool compressed = false;
  std::uint64_t available = 0;
  if (!FindData(path, meta, header, dataPath, compressed, available, problem))
  {
    return false;
  }
  const bool local = Lower(meta.ElementDataFileName()) == "local";
  if (!meta.BinaryData())
  {
    if (info.Channels > 1)
    {
      // VTK 9.1's MetaIO reads one ASCII value a voxel, whatever the channels.
      problem = "ASCII data (BinaryData = False) of more than one channel is not supported";
      return false;
    }
    // Every value takes a digit and a separator at least.
    const std::uint64_t values = info.Bytes / vtkDataArray::GetDataTypeSize(info.VTKType);
    problem = values > available / 2 + 1 ? TruncatedProblem(available, info) : "";
    return problem.empty();
  }
  if (compressed)
  {
    return CompressedDataFits(dataPath, local, header, info, available, problem);
  }
  const double headerSize = meta.HeaderSize();
  const std::uint64_t skip = headerSize > 0 ? static_cast<std::uint64_t>(headerSize) : 0;
  problem = (local ? 0 : skip) + info.Bytes > available ? TruncatedProblem(available, info) : "";
  return problem.empty();
}

bool HostIsBigEndian()
{
#ifdef VTK_WORDS_BIGENDIAN
  return true;
#else
  return false;
#endif
}
}

namespace deformcast
{
vtkSmartPointer<vtkImageData> ReadMetaImage(const std::string& path, std::string& problem)
{
  HeaderText header;
  if (!ReadHeaderText(path, header, problem))
  {
    return nullptr;
  }
  MetaIOMessages messages;
  vtkmetaio::MetaImage meta;
  MetaImageInfo info;
  if (!meta.Read(path.c_str(), false))
  {
    problem = "MetaIO cannot read the header: " + messages.FirstLine();
    return nullptr;
  }
  if (!InterpretHeader(meta, header, info, problem) || !DataFits(path, meta, header, info, problem))
  {
    return nullptr;
  }
  // A field is read once, whole: on 4 KiB pages the copy into fresh memory
  // and the first touch after it took more than the measures themselves
  // (BenchmarkMeasuresOneShot), on 2 MiB pages a tenth of that. MetaIO
  // reads into it directly.
  void* memory = deformcast::AllocateLarge(static_cast<size_t>(info.Bytes));
  if (!memory)
  {
    problem = "not enough memory for " + std::to_string(info.Bytes) + " bytes";
    return nullptr;
  }
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(info.VTKType));
  array->SetNumberOfComponents(info.Channels);
  array->SetVoidArray(memory,
    static_cast<vtkIdType>(info.Bytes / static_cast<std::uint64_t>(array->GetDataTypeSize())), 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  if (!meta.Read(path.c_str(), true, memory) || !messages.FirstLine().empty())
  {
    const std::string said = messages.FirstLine();
    problem = "reading the data failed" + (said.empty() ? std::string() : ": " + said);
    return nullptr;
  }
  if (meta.BinaryData() && meta.BinaryDataByteOrderMSB() != HostIsBigEndian())
  {
    vtkByteSwap::SwapVoidRange(
      memory, static_cast<std::size_t>(array->GetNumberOfValues()), array->GetDataTypeSize());
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(info.Size);
  image->SetSpacing(info.Spacing);
  image->SetOrigin(info.Origin);
  image->SetDirectionMatrix(info.Direction);
  image->GetPointData()->AddArray(array);
  return image;
}

bool WriteMetaImage(
  vtkImageData* image, vtkDataArray* array, const std::string& path, std::string& problem)
{
  const MET_ValueEnumType type = MetaType(array);
  if (type == MET_NONE)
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
  int extent[6];
  image->GetExtent(extent);
  double origin[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], origin);
  int dimensions[3];
  image->GetDimensions(dimensions);
  vtkmetaio::MetaImage meta(3, dimensions, image->GetSpacing(), type,
    contiguous->GetNumberOfComponents(), contiguous->GetVoidPointer(0));
  meta.SetDoublePrecision(17);
  meta.Offset(origin);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int row = 0; row < 3; ++row)
    {
      meta.TransformMatrix(axis, row, image->GetDirectionMatrix()->GetElement(row, axis));
    }
  }
  meta.BinaryData(true);
  meta.BinaryDataByteOrderMSB(HostIsBigEndian());
  meta.CompressedData(false);

  const bool local = Lower(vtksys::SystemTools::GetFilenameLastExtension(path)) == ".mha";
  const std::string dataName =
    local ? "LOCAL" : vtksys::SystemTools::GetFilenameWithoutLastExtension(path) + ".raw";
  meta.FileName(path.c_str());
  meta.ElementDataFileName(dataName.c_str());
  // Through our own stream: MetaImage::Write would change the extension
  // to a lower-case .mha or .mhd.
  MetaIOMessages messages;
  std::ofstream stream(path, std::ios::binary);
  if (!stream || !meta.WriteStream(&stream) || !messages.FirstLine().empty() || !stream.flush())
  {
    problem = "cannot write the file";
    return false;
  }
  const std::string rawPath = Beside(path, dataName);
  const auto bytes =
    static_cast<std::uint64_t>(contiguous->GetNumberOfValues() * contiguous->GetDataTypeSize());
  if (!local && FileLength(rawPath) != bytes)
  {
    problem = "cannot write '" + rawPath + "'";
    return false;
  }
  return true;
}
}
