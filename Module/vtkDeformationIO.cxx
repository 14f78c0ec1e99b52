#include "vtkDeformationIO.h"

#include "DeformationMetaImage.h"
#include "vtkDeformationMessageCapture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageHeader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace
{
enum class Format
{
  Unknown,
  XMLImage,
  MetaImage,
  NIfTI
};

Format FormatOf(const std::string& path)
{
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto endsWith = [&lower](const std::string& suffix) {
    return lower.size() > suffix.size() &&
      lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".vti"))
  {
    return Format::XMLImage;
  }
  if (endsWith(".mhd") || endsWith(".mha"))
  {
    return Format::MetaImage;
  }
  return endsWith(".nii") || endsWith(".nii.gz") ? Format::NIfTI : Format::Unknown;
}

/// NIfTI's world is RAS, DeformView's LPS: x and y change sign (both ways).
constexpr double RasLpsSigns[3] = { -1.0, -1.0, 1.0 };

bool AllFinite(const double* values, int count)
{
  return std::all_of(values, values + count, [](double value) { return std::isfinite(value); });
}

/// Why a read image cannot serve DeformView; empty when it can.
std::string ImageProblem(vtkImageData* image)
{
  const vtkIdType points = image->GetNumberOfPoints();
  if (points < 1)
  {
    return "the image has no points";
  }
  const double* spacing = image->GetSpacing();
  if (!AllFinite(spacing, 3) || std::any_of(spacing, spacing + 3, [](double h) { return h <= 0.0; }))
  {
    std::ostringstream text;
    text << "the spacing must be positive and finite, not " << spacing[0] << " " << spacing[1]
         << " " << spacing[2];
    return text.str();
  }
  if (!AllFinite(image->GetOrigin(), 3))
  {
    return "the origin is not finite";
  }
  const double determinant = image->GetDirectionMatrix()->Determinant();
  if (!std::isfinite(determinant) || std::abs(determinant) < 1e-12)
  {
    return "the direction matrix is singular or not finite";
  }
  vtkPointData* pointData = image->GetPointData();
  if (pointData->GetNumberOfArrays() == 0)
  {
    return "the image holds no point array";
  }
  for (int i = 0; i < pointData->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = pointData->GetAbstractArray(i);
    if (array->GetNumberOfTuples() != points)
    {
      return std::string("point array '") + (array->GetName() ? array->GetName() : "") + "' has " +
        std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(points) +
        " points";
    }
  }
  return "";
}

/// The one array of a single-array format: named as the class documents.
void NameSingleArray(vtkImageData* image)
{
  vtkDataArray* array = image->GetPointData()->GetArray(0);
  if (!array)
  {
    return;
  }
  if (array->GetNumberOfComponents() == 3)
  {
    array->SetName(vtkDeformationIO::VectorArrayName());
    image->GetPointData()->SetVectors(array);
    image->GetPointData()->SetActiveScalars(nullptr);
  }
  else
  {
    array->SetName(vtkDeformationIO::ScalarArrayName());
    image->GetPointData()->SetScalars(array);
  }
}

vtkSmartPointer<vtkImageData> ReadXMLImage(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetErrorCode() == 0 ? vtkSmartPointer<vtkImageData>(reader->GetOutput()) : nullptr;
}

/**
 * The reader's image with the NIfTI geometry as origin and direction: the
 * world matrix maps VTK's data coordinates (spacing * index, origin 0) to
 * RAS; its columns times the spacing are the physical steps per index.
 */
vtkSmartPointer<vtkImageData> ReadNIfTI(const std::string& path, std::string& problem)
{
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    return nullptr;
  }
  vtkMatrix4x4* world = reader->GetSFormMatrix() ? reader->GetSFormMatrix() : reader->GetQFormMatrix();
  for (int axis = 0; axis < 3 && !reader->GetSFormMatrix(); ++axis)
  {
    // The reader turns a zero pixdim into 1; without an sform it is the spacing.
    const double pixdim = reader->GetNIFTIHeader()->GetPixDim(axis + 1);
    if (!(std::abs(pixdim) > 0.0) || !std::isfinite(pixdim))
    {
      std::ostringstream text;
      text << "pixdim[" << axis + 1 << "] is " << pixdim << ": no spacing";
      problem = text.str();
      return nullptr;
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  const double* dataSpacing = reader->GetOutput()->GetSpacing();
  double spacing[3], origin[3], direction[9];
  for (int axis = 0; axis < 3; ++axis)
  {
    double step[3];
    for (int row = 0; row < 3; ++row)
    {
      step[row] = (world ? world->GetElement(row, axis) : (row == axis ? 1.0 : 0.0)) * dataSpacing[axis];
    }
    spacing[axis] = std::sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]);
    for (int row = 0; row < 3; ++row)
    {
      direction[3 * row + axis] = RasLpsSigns[row] * step[row] / spacing[axis];
    }
    origin[axis] = RasLpsSigns[axis] * (world ? world->GetElement(axis, 3) : 0.0);
  }
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirectionMatrix(direction);
  NameSingleArray(image);
  return image;
}

vtkSmartPointer<vtkImageData> ReadFormat(Format format, const std::string& path, std::string& problem)
{
  switch (format)
  {
    case Format::XMLImage:
      return ReadXMLImage(path);
    case Format::MetaImage:
    {
      vtkSmartPointer<vtkImageData> image = deformview::ReadMetaImage(path, problem);
      if (image)
      {
        NameSingleArray(image);
      }
      return image;
    }
    default:
      return ReadNIfTI(path, problem);
  }
}

/// Why @a path cannot be read at all; empty when it is a non-empty file.
std::string FileProblem(const std::string& path)
{
  if (path.empty())
  {
    return "no file name";
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    return "is a directory";
  }
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    return "no such file";
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    return "cannot be opened";
  }
  return stream.peek() == std::ifstream::traits_type::eof() ? "the file is empty" : "";
}

bool WriteXMLImage(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  return writer->Write() == 1;
}

/// Whether @a direction (row-major) is a rotation, which a NIfTI qform can hold.
bool IsRotation(const double direction[9])
{
  vtkNew<vtkMatrix3x3> matrix;
  matrix->DeepCopy(direction);
  vtkNew<vtkMatrix3x3> product;
  vtkNew<vtkMatrix3x3> transposed;
  vtkMatrix3x3::Transpose(matrix, transposed);
  vtkMatrix3x3::Multiply3x3(transposed, matrix, product);
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      if (std::abs(product->GetElement(row, column) - (row == column ? 1.0 : 0.0)) > 1e-6)
      {
        return false;
      }
    }
  }
  return matrix->Determinant() > 0.0;
}

bool WriteNIfTI(vtkImageData* image, vtkDataArray* array, const std::string& path)
{
  int dimensions[3];
  image->GetDimensions(dimensions);
  int extent[6];
  image->GetExtent(extent);
  double firstVoxel[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], firstVoxel);
  // The writer's data coordinates: spacing * index from origin 0; the world
  // matrix carries direction and position, in RAS.
  vtkNew<vtkImageData> data;
  data->SetDimensions(dimensions);
  data->SetSpacing(image->GetSpacing());
  data->GetPointData()->SetScalars(array);
  double rasDirection[9];
  vtkNew<vtkMatrix4x4> world;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      rasDirection[3 * row + column] =
        RasLpsSigns[row] * image->GetDirectionMatrix()->GetElement(row, column);
      world->SetElement(row, column, rasDirection[3 * row + column]);
    }
    world->SetElement(row, 3, RasLpsSigns[row] * firstVoxel[row]);
  }
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetSFormMatrix(world);
  if (IsRotation(rasDirection))
  {
    writer->SetQFormMatrix(world);
  }
  writer->Write();
  return writer->GetErrorCode() == 0;
}

/// The array a single-array format writes.
vtkDataArray* ChooseArray(vtkImageData* image, const std::string& name, std::string& problem)
{
  vtkPointData* pointData = image->GetPointData();
  if (name.empty() && pointData->GetNumberOfArrays() == 1 && pointData->GetArray(0))
  {
    return pointData->GetArray(0);
  }
  vtkDataArray* array = name.empty() ? nullptr : pointData->GetArray(name.c_str());
  if (!array)
  {
    std::string names;
    for (int i = 0; i < pointData->GetNumberOfArrays(); ++i)
    {
      const char* arrayName = pointData->GetArrayName(i);
      names += (i ? ", " : "") + std::string(arrayName ? arrayName : "(unnamed)");
    }
    problem = (name.empty() ? std::string("this format holds one array: name one")
                            : "the image has no point array '" + name + "'") +
      " (it has: " + (names.empty() ? std::string("none") : names) + ")";
  }
  return array;
}

std::string Located(const std::string& path, const std::string& problem)
{
  return "'" + path + "': " + problem;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkDeformationIO::Read(const std::string& path, std::string& error)
{
  const Format format = FormatOf(path);
  std::string problem = format == Format::Unknown
    ? "unknown extension (" + DescribeExtensions() + ")"
    : FileProblem(path);
  if (!problem.empty())
  {
    error = Located(path, problem);
    return nullptr;
  }
  vtkDeformationMessageCapture capture;
  vtkSmartPointer<vtkImageData> image = ReadFormat(format, path, problem);
  if (image && !capture.HasError())
  {
    problem = ImageProblem(image);
  }
  else if (problem.empty())
  {
    problem = capture.GetFirstMessage().empty() ? "cannot be read" : capture.GetFirstMessage();
  }
  if (!problem.empty())
  {
    error = Located(path, problem);
    return nullptr;
  }
  return image;
}

//------------------------------------------------------------------------------
bool vtkDeformationIO::Write(
  vtkImageData* image, const std::string& path, std::string& error, const std::string& arrayName)
{
  const Format format = FormatOf(path);
  std::string problem;
  vtkDataArray* array = nullptr;
  if (format == Format::Unknown)
  {
    problem = "unknown extension (" + DescribeExtensions() + ")";
  }
  else if (!image || image->GetNumberOfPoints() == 0)
  {
    problem = "nothing to write: the image is empty";
  }
  else if (format != Format::XMLImage)
  {
    array = ChooseArray(image, arrayName, problem);
  }
  if (!problem.empty())
  {
    error = Located(path, problem);
    return false;
  }
  vtkDeformationMessageCapture capture;
  const bool written = format == Format::XMLImage ? WriteXMLImage(image, path)
    : format == Format::MetaImage                 ? deformview::WriteMetaImage(image, array, path, problem)
                                                  : WriteNIfTI(image, array, path);
  if (!written || capture.HasError())
  {
    problem = !problem.empty() ? problem
      : capture.GetFirstMessage().empty() ? "cannot be written"
                                          : capture.GetFirstMessage();
    error = Located(path, problem);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeformationIO::IsSupportedFileName(const std::string& path)
{
  return FormatOf(path) != Format::Unknown;
}

//------------------------------------------------------------------------------
bool vtkDeformationIO::HoldsOneArray(const std::string& path)
{
  const Format format = FormatOf(path);
  return format == Format::MetaImage || format == Format::NIfTI;
}

//------------------------------------------------------------------------------
std::string vtkDeformationIO::DescribeExtensions()
{
  return ".vti, .mhd, .mha, .nii or .nii.gz";
}
