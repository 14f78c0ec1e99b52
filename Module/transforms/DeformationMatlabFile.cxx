// MATLAB version 4 files as ITK's MatlabTransformIO writes them (vnl's
// vnl_matlab_write), antsRegistration's *GenericAffine.mat among them: per
// transform, a column vector named after its type holding its parameters,
// then one named "fixed" holding its fixed parameters.
#include "DeformationTransformFiles.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace
{
/// One variable's header: type (MOPT digits), rows, columns, imaginary flag, name length.
struct MatlabHeader
{
  std::int32_t Type, Rows, Columns, Imaginary, NameLength;
};

bool HostIsBigEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

void Reverse(void* value, size_t bytes)
{
  auto* begin = static_cast<unsigned char*>(value);
  std::reverse(begin, begin + bytes);
}

/// The types vnl writes: little or big endian (M 0 or 1), column- or
/// row-wise (O 0 or 1), double or single (P 0 or 1), full numeric (T 0).
bool IsKnownType(std::int32_t type)
{
  return type >= 0 && type < 2000 && (type / 100) % 10 <= 1 && (type / 10) % 10 <= 1 &&
    type % 10 == 0;
}

/// The header at @a offset, in the host's byte order; false where it is not one vnl writes.
bool ReadHeader(const std::vector<char>& bytes, size_t offset, MatlabHeader& header)
{
  std::memcpy(&header, bytes.data() + offset, sizeof(header));
  if (!IsKnownType(header.Type))
  {
    for (std::int32_t* field :
      { &header.Type, &header.Rows, &header.Columns, &header.Imaginary, &header.NameLength })
    {
      Reverse(field, sizeof(*field));
    }
  }
  return IsKnownType(header.Type) && header.Imaginary == 0;
}

/// The variable at @a offset of @a bytes, its name and values; false with
/// @a problem set where the bytes are not one.
bool ReadVariable(const std::vector<char>& bytes, size_t& offset, std::string& name,
  std::vector<double>& values, std::string& problem)
{
  MatlabHeader header;
  if (bytes.size() - offset < sizeof(header))
  {
    problem = "truncated in a variable's header";
    return false;
  }
  if (!ReadHeader(bytes, offset, header))
  {
    problem = "not a MATLAB version 4 file of real numbers (as ITK writes transforms)";
    return false;
  }
  if (header.Columns != 1 || header.Rows < 0 || header.NameLength < 2 || header.NameLength > 256)
  {
    problem = "holds a variable that is not a named column vector, as ITK writes parameters";
    return false;
  }
  offset += sizeof(header);
  const size_t valueBytes = (header.Type / 10) % 10 == 1 ? 4 : 8;
  const size_t dataBytes = valueBytes * static_cast<size_t>(header.Rows);
  if (bytes.size() - offset < header.NameLength + dataBytes ||
    bytes[offset + header.NameLength - 1] != '\0')
  {
    problem = "truncated in a variable";
    return false;
  }
  name.assign(bytes.data() + offset);
  offset += header.NameLength;
  const bool swap = (header.Type >= 1000) != HostIsBigEndian();
  values.resize(header.Rows);
  for (std::int32_t row = 0; row < header.Rows; ++row, offset += valueBytes)
  {
    unsigned char value[8];
    std::memcpy(value, bytes.data() + offset, valueBytes);
    if (swap)
    {
      Reverse(value, valueBytes);
    }
    float single;
    std::memcpy(valueBytes == 4 ? static_cast<void*>(&single) : static_cast<void*>(&values[row]),
      value, valueBytes);
    if (valueBytes == 4)
    {
      values[row] = single;
    }
  }
  return true;
}
}

namespace deformcast
{
bool ReadMatlabTransformFile(
  const std::string& path, std::vector<ItkTransformRecord>& records, std::string& problem)
{
  std::ifstream file(path, std::ios::binary);
  const std::vector<char> bytes(
    (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  size_t offset = 0;
  while (offset < bytes.size())
  {
    ItkTransformRecord record;
    std::string fixedName;
    if (!ReadVariable(bytes, offset, record.Type, record.Parameters, problem))
    {
      return false;
    }
    if (offset >= bytes.size())
    {
      problem = "'" + record.Type + "' is not followed by its fixed parameters ('fixed')";
      return false;
    }
    if (!ReadVariable(bytes, offset, fixedName, record.FixedParameters, problem))
    {
      return false;
    }
    records.push_back(record);
  }
  if (records.empty())
  {
    problem = "holds no transform";
    return false;
  }
  return true;
}
}
