// ITK's HDF5 transform files (.h5), read through the HDF5 library VTK links
// (VTK::hdf5), as itk::HDF5TransformIO reads them:
//   /TransformGroup/N/TransformType             a string
//   /TransformGroup/N/TransformParameters       floats or doubles
//   /TransformGroup/N/TransformFixedParameters  doubles
// (or ITK's old misspellings, TranformParameters and TranformFixedParameters),
// N = 0, 1, ... in order; a CompositeTransform has no parameters.
//
// HDF5 1.10 trusts the sizes a file gives where it reads a variable-length
// string (its global heap) and where it sizes a read: on a damaged file it
// overflowed buffers, hung or allocated without bound (found by fuzzing).
// What it would trust is checked here first, so that such a file is refused
// with a message rather than read.
#include "DeformationTransformFiles.h"

#include "DeformationIsolation.h"

#include "vtk_hdf5.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>

namespace
{
using deformcast::TransformReadOptions;

/// An HDF5 identifier closed when it goes out of scope.
class Handle
{
public:
  Handle(hid_t id, herr_t (*close)(hid_t))
    : Id(id)
    , Close(close)
  {
  }
  ~Handle()
  {
    if (this->Id >= 0)
    {
      this->Close(this->Id);
    }
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  bool IsValid() const { return this->Id >= 0; }
  operator hid_t() const { return this->Id; }

private:
  hid_t Id;
  herr_t (*Close)(hid_t);
};

bool Exists(hid_t file, const std::string& path)
{
  return H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0;
}

/// ITK's strings are short; a longer one is a damaged file.
constexpr size_t LongestString = 4096;

/// @a count bytes at @a offset of the file, or false where the file ends first.
bool ReadBytes(std::ifstream& stream, std::uint64_t fileSize, std::uint64_t offset, size_t count,
  unsigned char* bytes)
{
  if (offset > fileSize || count > fileSize - offset)
  {
    return false;
  }
  stream.seekg(static_cast<std::streamoff>(offset));
  return static_cast<bool>(stream.read(reinterpret_cast<char*>(bytes), count));
}

/// HDF5's little-endian unsigned integer of @a bytes bytes.
std::uint64_t Decode(const unsigned char* bytes, size_t count)
{
  std::uint64_t value = 0;
  for (size_t i = count; i-- > 0;)
  {
    value = value << 8 | bytes[i];
  }
  return value;
}

/**
 * Why the scalar variable-length string @a dataset holds cannot be read
 * safely; empty where it refers to a whole object of its global heap
 * collection, of its length, in a collection whose every object fits in it
 * (HDF5's file format, "Global Heap"). HDF5 1.10 copies the object by the
 * heap's size into a buffer of the string's, walks the collection by its
 * sizes and allocates the string's length, all unchecked.
 */
std::string VariableStringProblem(const std::string& fileName, hid_t file, hid_t dataset)
{
  Handle creation(H5Fget_create_plist(file), H5Pclose);
  size_t addressBytes = 0, lengthBytes = 0;
  hsize_t base = 0;
  if (!creation.IsValid() || H5Pget_sizes(creation, &addressBytes, &lengthBytes) < 0 ||
    H5Pget_userblock(creation, &base) < 0 || addressBytes > 8 || lengthBytes > 8)
  {
    return "the file's address sizes are not HDF5's";
  }
  // HDF5 sizes its buffer by the characters' size, which the file gives.
  Handle type(H5Dget_type(dataset), H5Tclose);
  Handle character(type.IsValid() ? H5Tget_super(type) : -1, H5Tclose);
  if (!character.IsValid() || H5Tget_size(character) != 1)
  {
    return "its string's characters are not of 1 byte";
  }
  const haddr_t element = H5Dget_offset(dataset);
  if (element == HADDR_UNDEF)
  {
    return "its string is not stored contiguously, as ITK stores it";
  }
  const std::string damaged = "its variable-length string is damaged (";
  std::ifstream stream(fileName, std::ios::binary | std::ios::ate);
  const auto fileSize = static_cast<std::uint64_t>(stream.tellg());
  // The element: the string's length, its collection's address and its index there.
  unsigned char bytes[16];
  if (!stream || !ReadBytes(stream, fileSize, element, 8 + addressBytes, bytes))
  {
    return damaged + "its reference lies beyond the end of the file)";
  }
  const std::uint64_t length = Decode(bytes, 4);
  const std::uint64_t collection = base + Decode(bytes + 4, addressBytes);
  const std::uint64_t index = Decode(bytes + 4 + addressBytes, 4);
  if (length > LongestString)
  {
    return "its string has " + std::to_string(length) + " characters; ITK's have at most " +
      std::to_string(LongestString);
  }
  const size_t header = (8 + lengthBytes + 7) / 8 * 8;
  const size_t objectHeader = 8 + lengthBytes;
  if (index == 0 || !ReadBytes(stream, fileSize, collection, 8 + lengthBytes, bytes) ||
    std::string(reinterpret_cast<char*>(bytes), 4) != "GCOL" || bytes[4] != 1)
  {
    return damaged + "its global heap collection is missing)";
  }
  const std::uint64_t size = Decode(bytes + 8, lengthBytes);
  if (size < header || size > fileSize - collection)
  {
    return damaged + "its global heap collection does not fit in the file)";
  }
  // Walk the collection as HDF5 does: index 0, free space, counts its own
  // header in its size; the others are padded to 8 bytes.
  bool found = false;
  for (std::uint64_t at = header; at + objectHeader <= size;)
  {
    if (!ReadBytes(stream, fileSize, collection + at, objectHeader, bytes))
    {
      return damaged + "its global heap collection cannot be read)";
    }
    const std::uint64_t object = Decode(bytes, 2);
    const std::uint64_t objectSize = Decode(bytes + 8, lengthBytes);
    const std::uint64_t room = size - at;
    // (Padding a size beyond the room could wrap around: such a size is
    // refused.) HDF5 writes free space of at least an object header; less
    // would make this walk, and HDF5's, crawl or stall.
    const std::uint64_t need =
      object == 0 ? objectSize : objectHeader + (std::min(objectSize, room) + 7) / 8 * 8;
    if (need < objectHeader || need > room || objectSize > room)
    {
      return damaged + "its global heap collection holds an object that does not fit in it)";
    }
    found = object == index ? objectSize == length : found;
    at += need;
  }
  return found ? std::string()
               : damaged + "its global heap object is missing or not of the string's length)";
}

/// The string dataset at @a path (variable or fixed length); false where it
/// is none, with @a problem set where it is a damaged one.
bool ReadString(const std::string& fileName, hid_t file, const std::string& path,
  std::string& value, std::string& problem)
{
  Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  Handle type(dataset.IsValid() ? H5Dget_type(dataset) : -1, H5Tclose);
  Handle space(dataset.IsValid() ? H5Dget_space(dataset) : -1, H5Sclose);
  if (!type.IsValid() || !space.IsValid() || H5Tget_class(type) != H5T_STRING ||
    H5Sget_simple_extent_npoints(space) != 1)
  {
    return false;
  }
  if (H5Tis_variable_str(type) > 0)
  {
    problem = VariableStringProblem(fileName, file, dataset);
    if (!problem.empty())
    {
      problem = path + ": " + problem;
      return false;
    }
    Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory, H5T_VARIABLE);
    char* text = nullptr;
    if (H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text) < 0 || !text)
    {
      problem = path + " cannot be read: the file is damaged";
      return false;
    }
    value = text;
    H5free_memory(text);
    return true;
  }
  const size_t size = H5Tget_size(type);
  if (size == 0 || size > LongestString)
  {
    return false;
  }
  Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory, size + 1);
  std::string text(size + 1, '\0');
  if (H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text[0]) < 0)
  {
    problem = path + " cannot be read: the file is damaged";
    return false;
  }
  value = text.c_str();
  return true;
}

/// Whether @a type is IEEE single or double precision, either byte order:
/// what ITK writes, and what HDF5 converts without its general
/// floating-point conversion (a type of any size and layout).
bool IsIeeeFloat(hid_t type)
{
  for (hid_t ieee : { H5T_IEEE_F32LE, H5T_IEEE_F32BE, H5T_IEEE_F64LE, H5T_IEEE_F64BE })
  {
    if (H5Tequal(type, ieee) > 0)
    {
      return true;
    }
  }
  return false;
}

/// The one-dimensional floating-point dataset at @a path, as doubles; false
/// where it is none, with @a problem set where it cannot hold what it declares.
bool ReadNumbers(hid_t file, const std::string& path, const TransformReadOptions& options,
  std::vector<double>& values, std::string& problem)
{
  Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  Handle type(dataset.IsValid() ? H5Dget_type(dataset) : -1, H5Tclose);
  Handle space(dataset.IsValid() ? H5Dget_space(dataset) : -1, H5Sclose);
  Handle creation(dataset.IsValid() ? H5Dget_create_plist(dataset) : -1, H5Pclose);
  if (!type.IsValid() || !space.IsValid() || !creation.IsValid() || !IsIeeeFloat(type) ||
    H5Sget_simple_extent_ndims(space) != 1)
  {
    return false;
  }
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  const H5D_layout_t layout = H5Pget_layout(creation);
  if (count < 0 || (layout != H5D_COMPACT && layout != H5D_CONTIGUOUS && layout != H5D_CHUNKED) ||
    H5Pget_external_count(creation) != 0)
  {
    problem = path + " is not stored in the file itself as ITK stores it";
    return false;
  }
  const double bytes = static_cast<double>(count) * H5Tget_size(type);
  // Unfiltered, the values take their size in the file; HDF5 would read
  // what is not there as its fill value. Compressed, the budget bounds them.
  if (H5Pget_nfilters(creation) == 0 && bytes > static_cast<double>(H5Dget_storage_size(dataset)))
  {
    problem = path + " declares " + std::to_string(count) + " values but the file stores " +
      std::to_string(H5Dget_storage_size(dataset)) + " bytes of them";
    return false;
  }
  if (static_cast<double>(count) * sizeof(double) > options.MemoryBudget)
  {
    problem =
      path + " declares " + std::to_string(count) + " values, more than the memory budget holds";
    return false;
  }
  values.resize(static_cast<size_t>(count));
  if (count > 0 &&
    H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
  {
    problem = path + " cannot be read: the file is damaged";
    return false;
  }
  return true;
}

/// A transform's numbers under its name, or ITK's old misspelling of it.
bool ReadParameters(hid_t file, const std::string& group, const char* name, const char* misspelled,
  const TransformReadOptions& options, std::vector<double>& values, std::string& problem)
{
  const std::string path =
    Exists(file, group + "/" + name) ? group + "/" + name : group + "/" + misspelled;
  if (!ReadNumbers(file, path, options, values, problem))
  {
    problem = problem.empty()
      ? group + " has no one-dimensional dataset " + name + " of IEEE floats or doubles"
      : problem;
    return false;
  }
  return true;
}

/// The records read in this process (RunIsolated's work).
bool ReadRecords(const std::string& path, const TransformReadOptions& options,
  std::vector<deformcast::ItkTransformRecord>& records, std::string& problem)
{
  // The library's own error stack would print to stderr; failures are ours to report.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0)
  {
    problem = "not an HDF5 file";
    return false;
  }
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.IsValid())
  {
    problem = "the HDF5 file cannot be opened";
    return false;
  }
  if (!Exists(file, "/TransformGroup"))
  {
    problem = "an HDF5 file without /TransformGroup: not a transform file ITK wrote";
    return false;
  }
  for (int index = 0;; ++index)
  {
    const std::string group = "/TransformGroup/" + std::to_string(index);
    if (!Exists(file, group))
    {
      break;
    }
    deformcast::ItkTransformRecord record;
    if (!ReadString(path, file, group + "/TransformType", record.Type, problem))
    {
      problem = problem.empty() ? group + " has no string TransformType" : problem;
      return false;
    }
    if (record.Type.find("CompositeTransform") == std::string::npos &&
      (!ReadParameters(file, group, "TransformParameters", "TranformParameters", options,
         record.Parameters, problem) ||
        !ReadParameters(file, group, "TransformFixedParameters", "TranformFixedParameters", options,
          record.FixedParameters, problem)))
    {
      return false;
    }
    records.push_back(record);
  }
  if (records.empty())
  {
    problem = "/TransformGroup holds no transform (no /TransformGroup/0)";
    return false;
  }
  return true;
}

/// What a child hands back: "ok" or "no", then the problem, or the records
/// (type, parameters, fixed parameters, each with its length), then "end".
class Packet
{
public:
  void Put(const std::string& text)
  {
    this->Put(text.size());
    this->Bytes += text;
  }
  void Put(size_t count)
  {
    this->Bytes.append(reinterpret_cast<const char*>(&count), sizeof(count));
  }
  void Put(const std::vector<double>& values)
  {
    this->Put(values.size());
    this->Bytes.append(
      reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  }

  explicit Packet(std::string bytes = "")
    : Bytes(std::move(bytes))
  {
  }
  bool Get(size_t& count) { return this->Take(&count, sizeof(count)); }
  bool Get(std::string& text)
  {
    size_t count = 0;
    return this->Get(count) && count <= this->Bytes.size() - this->Offset &&
      (text.assign(this->Bytes, this->Offset, count), this->Offset += count, true);
  }
  bool Get(std::vector<double>& values)
  {
    size_t count = 0;
    if (!this->Get(count) || count > (this->Bytes.size() - this->Offset) / sizeof(double))
    {
      return false;
    }
    values.resize(count);
    return this->Take(values.data(), count * sizeof(double));
  }
  bool AtEnd() const { return this->Offset == this->Bytes.size(); }

  std::string Bytes;

private:
  bool Take(void* target, size_t count)
  {
    if (count > this->Bytes.size() - this->Offset)
    {
      return false;
    }
    if (count == 0)
    {
      return true; // an empty vector's data() may be null, which memcpy may not take
    }
    std::memcpy(target, this->Bytes.data() + this->Offset, count);
    this->Offset += count;
    return true;
  }
  size_t Offset = 0;
};

std::string Pack(
  bool read, const std::string& problem, const std::vector<deformcast::ItkTransformRecord>& records)
{
  Packet packet;
  packet.Put(read ? "ok" : "no");
  packet.Put(problem);
  packet.Put(records.size());
  for (const deformcast::ItkTransformRecord& record : records)
  {
    packet.Put(record.Type);
    packet.Put(record.Parameters);
    packet.Put(record.FixedParameters);
  }
  packet.Put("end");
  return packet.Bytes;
}

/// The child's verdict and records; false where its bytes are not a whole packet.
bool Unpack(const std::string& bytes, bool& read, std::string& problem,
  std::vector<deformcast::ItkTransformRecord>& records)
{
  Packet packet(bytes);
  std::string verdict, end;
  size_t count = 0;
  if (!packet.Get(verdict) || !packet.Get(problem) || !packet.Get(count))
  {
    return false;
  }
  for (size_t index = 0; index < count; ++index)
  {
    deformcast::ItkTransformRecord record;
    if (!packet.Get(record.Type) || !packet.Get(record.Parameters) ||
      !packet.Get(record.FixedParameters))
    {
      return false;
    }
    records.push_back(std::move(record));
  }
  read = verdict == "ok";
  return packet.Get(end) && end == "end" && packet.AtEnd();
}
}

namespace deformcast
{
bool ReadItkHdf5TransformFile(const std::string& path, const TransformReadOptions& options,
  std::vector<ItkTransformRecord>& records, std::string& problem)
{
  // In a child: HDF5 1.10 itself crashes and loops on some damaged files.
  const auto work = [&]()
  {
    std::vector<ItkTransformRecord> read;
    std::string why;
    const bool done = ReadRecords(path, options, read, why);
    return Pack(done, why, read);
  };
  // What the file can hold: its values, deflated at most 1032 : 1, and the
  // library's own (a damaged heap had HDF5 take all the memory there was).
  const double fileBytes = static_cast<double>(vtksys::SystemTools::FileLength(path));
  const double memory = std::min(options.MemoryBudget, 1100.0 * fileBytes) + 128.0 * (1 << 20);
  std::string bytes, failure;
  bool read = false;
  if (!RunIsolated(work, 120, memory, bytes, failure) || !Unpack(bytes, read, problem, records))
  {
    records.clear();
    problem = "the HDF5 library failed on the file (" + (failure.empty() ? "no answer" : failure) +
      "): it is damaged";
    return false;
  }
  return read;
}
}
