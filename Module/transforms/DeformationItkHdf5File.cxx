// ITK's HDF5 transform files (.h5), read through the HDF5 library VTK links
// (VTK::hdf5), as itk::HDF5TransformIO reads them:
//   /TransformGroup/N/TransformType             a string
//   /TransformGroup/N/TransformParameters       floats or doubles
//   /TransformGroup/N/TransformFixedParameters  doubles
// (or ITK's old misspellings, TranformParameters and TranformFixedParameters),
// N = 0, 1, ... in order; a CompositeTransform has no parameters.
#include "DeformationTransformFiles.h"

#include "vtk_hdf5.h"

#include <memory>

namespace
{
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

/// The string dataset at @a path (variable or fixed length); false where it is none.
bool ReadString(hid_t file, const std::string& path, std::string& value)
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
    Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory, H5T_VARIABLE);
    char* text = nullptr;
    if (H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text) < 0 || !text)
    {
      return false;
    }
    value = text;
    H5free_memory(text);
    return true;
  }
  const size_t size = H5Tget_size(type);
  if (size == 0 || size > 4096)
  {
    return false;
  }
  Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory, size + 1);
  std::string text(size + 1, '\0');
  if (H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text[0]) < 0)
  {
    return false;
  }
  value = text.c_str();
  return true;
}

/// The one-dimensional floating-point dataset at @a path, as doubles.
bool ReadNumbers(hid_t file, const std::string& path, std::vector<double>& values)
{
  Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  Handle type(dataset.IsValid() ? H5Dget_type(dataset) : -1, H5Tclose);
  Handle space(dataset.IsValid() ? H5Dget_space(dataset) : -1, H5Sclose);
  if (!type.IsValid() || !space.IsValid() || H5Tget_class(type) != H5T_FLOAT ||
    H5Sget_simple_extent_ndims(space) != 1)
  {
    return false;
  }
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (count < 0)
  {
    return false;
  }
  values.resize(static_cast<size_t>(count));
  return count == 0 ||
    H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0;
}

/// A transform's numbers under its name, or ITK's old misspelling of it.
bool ReadParameters(hid_t file, const std::string& group, const char* name, const char* misspelled,
  std::vector<double>& values, std::string& problem)
{
  const std::string path = Exists(file, group + "/" + name) ? group + "/" + name
                                                            : group + "/" + misspelled;
  if (!ReadNumbers(file, path, values))
  {
    problem = group + " has no one-dimensional floating-point dataset " + name;
    return false;
  }
  return true;
}
}

namespace deformcast
{
bool ReadItkHdf5TransformFile(
  const std::string& path, std::vector<ItkTransformRecord>& records, std::string& problem)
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
    ItkTransformRecord record;
    if (!ReadString(file, group + "/TransformType", record.Type))
    {
      problem = group + " has no string TransformType";
      return false;
    }
    if (record.Type.find("CompositeTransform") == std::string::npos &&
      (!ReadParameters(file, group, "TransformParameters", "TranformParameters",
         record.Parameters, problem) ||
        !ReadParameters(file, group, "TransformFixedParameters", "TranformFixedParameters",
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
}
