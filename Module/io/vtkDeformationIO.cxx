#include "vtkDeformationIO.h"

#include "DeformationMetaImage.h"
#include "DeformationNIfTI.h"
#include "DeformationVectorConventions.h"
#include "vtkDeformationMessageCapture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <locale>
#include <sstream>
#include <utility>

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
  const auto endsWith = [&lower](const std::string& suffix)
  {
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

bool AllFinite(const double* values, int count)
{
  return std::all_of(values, values + count, [](double value) { return std::isfinite(value); });
}

/// Why a read image cannot serve DeformCast; empty when it can.
std::string ImageProblem(vtkImageData* image)
{
  const vtkIdType points = image->GetNumberOfPoints();
  if (points < 1)
  {
    return "the image has no points";
  }
  const double* spacing = image->GetSpacing();
  if (!AllFinite(spacing, 3) ||
    std::any_of(spacing, spacing + 3, [](double h) { return h <= 0.0; }))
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

/// The one array of a single-array format, named as the class documents.
vtkSmartPointer<vtkImageData> NameSingleArray(vtkSmartPointer<vtkImageData> image)
{
  vtkDataArray* array = image ? image->GetPointData()->GetArray(0) : nullptr;
  if (!array)
  {
    return image;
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
  return image;
}

/**
 * Whether @a text is @a count finite numbers and nothing else, read as VTK
 * writes them whatever the process's locale: C++ streams refuse "inf",
 * "nan" (what VTK writes for non-finite values) and out-of-range values.
 */
bool HoldsFiniteNumbers(const char* text, int count)
{
  std::istringstream stream(text);
  stream.imbue(std::locale::classic());
  int read = 0;
  double value;
  while (stream >> value)
  {
    if (!std::isfinite(value))
    {
      return false;
    }
    ++read;
  }
  return stream.eof() && read == count;
}

/**
 * Why the geometry of a .vti's ImageData element cannot be used; empty when
 * it can. VTK's reader takes its default (spacing 1, origin 0, identity
 * direction) wherever it cannot parse a value, so a field whose spacing is
 * "inf" would otherwise be read, silently, on a grid of its own making.
 */
std::string GeometryAttributeProblem(vtkXMLImageDataReader* reader)
{
  vtkXMLDataParser* parser = reader->GetXMLParser();
  vtkXMLDataElement* root = parser ? parser->GetRootElement() : nullptr;
  vtkXMLDataElement* image = root ? root->FindNestedElementWithName("ImageData") : nullptr;
  if (!image)
  {
    return "";
  }
  const std::pair<const char*, int> attributes[] = { { "Spacing", 3 }, { "Origin", 3 },
    { "Direction", 9 } };
  for (const auto& attribute : attributes)
  {
    const char* text = image->GetAttribute(attribute.first);
    if (text && !HoldsFiniteNumbers(text, attribute.second))
    {
      return std::string(attribute.first) + " must be " + std::to_string(attribute.second) +
        " finite numbers, not '" + text + "'";
    }
  }
  return "";
}

vtkSmartPointer<vtkImageData> ReadXMLImage(const std::string& path, std::string& problem)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  // VTK 9.6 builds an inverted extent's points with a negative count and
  // asserts: such a file is refused before its data is read.
  int extent[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (reader->GetErrorCode() == 0 &&
    (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4]))
  {
    problem = "the image has no points";
    return nullptr;
  }
  problem = reader->GetErrorCode() == 0 ? GeometryAttributeProblem(reader) : "";
  if (!problem.empty())
  {
    return nullptr;
  }
  reader->Update();
  return reader->GetErrorCode() == 0 ? vtkSmartPointer<vtkImageData>(reader->GetOutput()) : nullptr;
}

/**
 * Takes a named frame for the formats whose vectors are LPS by definition:
 * their active vectors (else the first 3-component point array).
 */
void ApplyNamedFrame(vtkImageData* image, vtkDeformationIO::VectorFrame frame)
{
  if (!image || frame != vtkDeformationIO::VectorFrame::RAS)
  {
    return;
  }
  vtkDataArray* vectors = image->GetPointData()->GetVectors();
  for (int i = 0; !vectors && i < image->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = image->GetPointData()->GetArray(i);
    vectors = array && array->GetNumberOfComponents() == 3 ? array : nullptr;
  }
  if (vectors)
  {
    image->GetPointData()->SetVectors(
      deformcast::ConvertVectors(vectors, image, deformcast::ConventionOfFrame(frame)));
  }
}

vtkSmartPointer<vtkImageData> ReadFormat(Format format, const std::string& path,
  vtkDeformationIO::VectorFrame frame, std::vector<std::string>& warnings, std::string& problem)
{
  if (format == Format::NIfTI)
  {
    return NameSingleArray(deformcast::ReadNIfTI(path, frame, warnings, problem));
  }
  vtkSmartPointer<vtkImageData> image = format == Format::XMLImage
    ? ReadXMLImage(path, problem)
    : NameSingleArray(deformcast::ReadMetaImage(path, problem));
  ApplyNamedFrame(image, frame);
  return image;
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
vtkSmartPointer<vtkImageData> vtkDeformationIO::Read(const std::string& path, std::string& error,
  VectorFrame frame, std::vector<std::string>* warnings)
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
  std::vector<std::string> assumptions;
  vtkSmartPointer<vtkImageData> image;
  bool vtkFailed = false;
  std::string vtkMessage;
  {
    vtkDeformationMessageCapture capture;
    image = ReadFormat(format, path, frame, assumptions, problem);
    vtkFailed = capture.HasError();
    vtkMessage = capture.GetFirstMessage();
  }
  for (const std::string& assumption : assumptions)
  {
    if (warnings)
    {
      warnings->push_back(Located(path, assumption));
    }
    else
    {
      vtkGenericWarningMacro(<< Located(path, assumption));
    }
  }
  if (image && !vtkFailed)
  {
    problem = ImageProblem(image);
  }
  else if (problem.empty())
  {
    problem = vtkMessage.empty() ? "cannot be read" : vtkMessage;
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
    : format == Format::MetaImage ? deformcast::WriteMetaImage(image, array, path, problem)
                                  : deformcast::WriteNIfTI(image, array, path);
  if (!written || capture.HasError())
  {
    problem = !problem.empty()            ? problem
      : capture.GetFirstMessage().empty() ? "cannot be written"
                                          : capture.GetFirstMessage();
    error = Located(path, problem);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeformationIO::ParseVectorFrame(const std::string& word, VectorFrame& frame)
{
  if (word == "ras" || word == "lps")
  {
    frame = word == "ras" ? VectorFrame::RAS : VectorFrame::LPS;
    return true;
  }
  return false;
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
