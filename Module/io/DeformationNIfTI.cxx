#include "DeformationNIfTI.h"

#include "DeformationVectorConventions.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageHeader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtk_zlib.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

namespace
{
/// NIfTI's world is RAS, DeformCast's LPS: x and y change sign (both ways).
constexpr double RasLpsSigns[3] = { -1.0, -1.0, 1.0 };
/// zlib inflates at most about 1032 : 1: a header claiming more from a
/// compressed file is lying, and is not allocated for.
constexpr double MaxInflation = 1040.0;

/// Bytes per voxel of the NIfTI datatypes vtkNIFTIImageReader knows; 0 for others.
int VoxelBytes(int datatype)
{
  static const std::array<std::array<int, 2>, 14> types = { { { 2, 1 }, { 4, 2 }, { 8, 4 },
    { 16, 4 }, { 32, 8 }, { 64, 8 }, { 128, 3 }, { 256, 1 }, { 512, 2 }, { 768, 4 }, { 1024, 8 },
    { 1280, 8 }, { 1792, 16 }, { 2304, 4 } } };
  for (const auto& type : types)
  {
    if (type[0] == datatype)
    {
      return type[1];
    }
  }
  return 0;
}

/// A header field of type T at @a offset, in the file's byte order.
template <typename T>
T Field(const unsigned char* header, int offset, bool swapped)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, header + offset, sizeof(T));
  if (swapped)
  {
    std::reverse(bytes, bytes + sizeof(T));
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

/// What the checks need from a NIfTI-1 (348 bytes) or NIfTI-2 (540) header.
struct HeaderSummary
{
  std::int32_t Size = 0;
  std::array<double, 8> Dim{};
  int Datatype = 0;
  double VoxOffset = 0.0;
  bool Compressed = false;
  int IntentCode = 0;
  double IntentP1 = 0.0;
  std::string IntentName;
};

std::string Summarize(const std::string& path, HeaderSummary& summary)
{
  unsigned char header[540] = {};
  gzFile file = gzopen(path.c_str(), "rb");
  const int bytes = file ? gzread(file, header, sizeof(header)) : -1;
  summary.Compressed = file && !gzdirect(file);
  if (file)
  {
    gzclose(file);
  }
  const auto size = [&](bool swapped) { return Field<std::int32_t>(header, 0, swapped); };
  const bool swapped = size(false) != 348 && size(false) != 540;
  summary.Size = size(swapped);
  if (bytes < 4 || (summary.Size != 348 && summary.Size != 540))
  {
    return "not a NIfTI-1 or NIfTI-2 header";
  }
  if (bytes < summary.Size)
  {
    return "truncated in its header";
  }
  const bool version1 = summary.Size == 348;
  for (int i = 0; i < 8; ++i)
  {
    summary.Dim[i] = version1
      ? Field<std::int16_t>(header, 40 + 2 * i, swapped)
      : static_cast<double>(Field<std::int64_t>(header, 16 + 8 * i, swapped));
  }
  summary.Datatype = Field<std::int16_t>(header, version1 ? 70 : 12, swapped);
  summary.VoxOffset = version1 ? Field<float>(header, 108, swapped)
                               : static_cast<double>(Field<std::int64_t>(header, 168, swapped));
  summary.IntentCode =
    version1 ? Field<std::int16_t>(header, 68, swapped) : Field<std::int32_t>(header, 504, swapped);
  summary.IntentP1 =
    version1 ? Field<float>(header, 56, swapped) : Field<double>(header, 176, swapped);
  const char* name = reinterpret_cast<const char*>(header + (version1 ? 328 : 508));
  summary.IntentName.assign(name, std::find(name, name + 16, '\0'));
  return "";
}

/// X x Y x Z x 3 (the layout nibabel and VoxelMorph users often write), not
/// the standard X x Y x Z x 1 x 3.
bool IsFourDimensionalField(const HeaderSummary& summary)
{
  return summary.Dim[0] == 4 && summary.Dim[4] == 3;
}

/**
 * What VTK 9.1's reader does not survive (an unknown datatype reads past
 * its type table, a zero dimension writes through a null buffer) or would
 * allocate for without the data to fill it.
 */
std::string HeaderProblem(const std::string& path, HeaderSummary& summary)
{
  std::string problem = Summarize(path, summary);
  if (!problem.empty())
  {
    return problem;
  }
  std::ostringstream text;
  const double dimensions = summary.Dim[0];
  if (dimensions < 1 || dimensions > 7)
  {
    text << "dim[0] is " << dimensions << ", not 1 to 7";
    return text.str();
  }
  for (int i = 1; i <= dimensions; ++i)
  {
    if (summary.Dim[i] < 1 || summary.Dim[i] > 2147483647.0)
    {
      text << "dim[" << i << "] is " << summary.Dim[i] << ", not a positive 32-bit size";
      return text.str();
    }
  }
  const int voxelBytes = VoxelBytes(summary.Datatype);
  if (voxelBytes == 0)
  {
    text << "unsupported NIfTI datatype " << summary.Datatype;
    return text.str();
  }
  if (!std::isfinite(summary.VoxOffset) || summary.VoxOffset < 0)
  {
    text << "vox_offset is " << summary.VoxOffset;
    return text.str();
  }
  const double vectorSize = dimensions >= 5 ? summary.Dim[5]
    : IsFourDimensionalField(summary)       ? summary.Dim[4]
                                            : 1.0;
  const double needed = summary.Dim[1] * (dimensions >= 2 ? summary.Dim[2] : 1.0) *
      (dimensions >= 3 ? summary.Dim[3] : 1.0) * vectorSize * voxelBytes +
    summary.VoxOffset;
  const double length = static_cast<double>(vtksys::SystemTools::FileLength(path));
  if (needed > (summary.Compressed ? MaxInflation * length + 1024.0 : length))
  {
    text << "truncated: dim and datatype need " << needed << " bytes, the file holds "
         << (summary.Compressed ? "too few compressed bytes"
                                : std::to_string(static_cast<long long>(length)));
    return text.str();
  }
  return "";
}

/**
 * The header's scl_slope and scl_inter: the real value of a stored value y
 * is Slope * y + Intercept (NIfTI-1 standard), for every voxel and
 * component; a slope of 0 means the values are stored as they are.
 */
struct ValueScaling
{
  double Slope = 1.0;
  double Intercept = 0.0;

  bool IsIdentity() const
  {
    return this->Slope == 0.0 || (this->Slope == 1.0 && this->Intercept == 0.0);
  }
};

/// Why the header's scaling cannot be applied; empty when it can.
std::string ScalingProblem(const ValueScaling& scaling)
{
  for (const auto& field :
    { std::make_pair("scl_slope", scaling.Slope), std::make_pair("scl_inter", scaling.Intercept) })
  {
    if (!std::isfinite(field.second))
    {
      std::ostringstream text;
      text << field.first << " is " << field.second
           << ": the stored values have no real ones (x = scl_slope * y + scl_inter)";
      return text.str();
    }
  }
  return "";
}

template <typename Output>
vtkSmartPointer<vtkDataArray> Scaled(vtkDataArray* stored, const ValueScaling& scaling)
{
  auto output = vtkSmartPointer<Output>::New();
  output->SetName(stored->GetName());
  const int components = stored->GetNumberOfComponents();
  output->SetNumberOfComponents(components);
  output->SetNumberOfTuples(stored->GetNumberOfTuples());
  vtkSMPTools::For(0, stored->GetNumberOfTuples(),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> tuple(components);
      for (vtkIdType id = begin; id < end; ++id)
      {
        stored->GetTuple(id, tuple.data());
        for (int component = 0; component < components; ++component)
        {
          output->SetTypedComponent(id, component,
            static_cast<typename Output::ValueType>(
              scaling.Slope * tuple[component] + scaling.Intercept));
        }
      }
    });
  return output;
}

/**
 * The real values of @a stored: @a stored itself where the scaling changes
 * nothing, else float where float holds every stored value exactly (up to
 * 16-bit integers, float), double for the wider types, so that scaled
 * integers get their fractions.
 */
vtkSmartPointer<vtkDataArray> RealValues(vtkDataArray* stored, const ValueScaling& scaling)
{
  if (!stored || scaling.IsIdentity())
  {
    return stored;
  }
  const bool floatHolds = stored->GetDataType() == VTK_FLOAT ||
    (stored->GetDataType() != VTK_DOUBLE && stored->GetDataTypeSize() <= 2);
  return floatHolds ? Scaled<vtkFloatArray>(stored, scaling)
                    : Scaled<vtkDoubleArray>(stored, scaling);
}

deformcast::NIfTIVectorHeader VectorHeader(vtkNIFTIImageReader* reader)
{
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  deformcast::NIfTIVectorHeader facts;
  facts.IntentCode = header->GetIntentCode();
  facts.IntentName = header->GetIntentName() ? header->GetIntentName() : "";
  facts.IntentP1 = header->GetIntentP1();
  for (int axis = 0; axis < 3; ++axis)
  {
    facts.PixDim[axis] = header->GetPixDim(axis + 1);
  }
  facts.QFac = reader->GetQFac();
  return facts;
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

}

namespace deformcast
{
/**
 * The reader's image with the NIfTI geometry as origin and direction: the
 * world matrix maps VTK's data coordinates (spacing * index, origin 0) to
 * RAS; its columns times the spacing are the physical steps per index.
 */
vtkSmartPointer<vtkImageData> ReadNIfTI(const std::string& path,
  vtkDeformationIO::VectorFrame frame, std::vector<std::string>& warnings, std::string& problem,
  bool splineGrid)
{
  HeaderSummary summary;
  problem = HeaderProblem(path, summary);
  if (!problem.empty())
  {
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  const bool timeAsVector = IsFourDimensionalField(summary);
  reader->SetTimeAsVector(timeAsVector);
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    return nullptr;
  }
  // VTK's reader leaves the scaling to its caller (Analyze files have none).
  ValueScaling scaling;
  scaling.Slope = reader->GetRescaleSlope();
  scaling.Intercept = reader->GetRescaleIntercept();
  problem = ScalingProblem(scaling);
  if (!problem.empty())
  {
    return nullptr;
  }
  vtkMatrix4x4* world =
    reader->GetSFormMatrix() ? reader->GetSFormMatrix() : reader->GetQFormMatrix();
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
      step[row] =
        (world ? world->GetElement(row, axis) : (row == axis ? 1.0 : 0.0)) * dataSpacing[axis];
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
  // Before the vectors' frame: the frame applies to the real values.
  image->GetPointData()->SetScalars(RealValues(image->GetPointData()->GetScalars(), scaling));
  if (image->GetNumberOfScalarComponents() != 3)
  {
    return image;
  }
  if (timeAsVector)
  {
    warnings.push_back("a 4-D X x Y x Z x 3 image, read as a vector field (the NIfTI standard "
                       "stores vectors as 5-D X x Y x Z x 1 x 3)");
  }
  deformcast::VectorConvention convention;
  if (!deformcast::ChooseNIfTIVectorConvention(
        VectorHeader(reader), image, frame, splineGrid, convention, warnings, problem))
  {
    return nullptr;
  }
  image->GetPointData()->SetScalars(
    deformcast::ConvertVectors(image->GetPointData()->GetScalars(), image, convention));
  return image;
}

bool IsNiftyRegSplineGrid(const std::string& path)
{
  HeaderSummary summary;
  return Summarize(path, summary).empty() && summary.IntentCode == 1007 &&
    summary.IntentName == "NREG_TRANS" && summary.IntentP1 == 2.0;
}

vtkSmartPointer<vtkImageData> ReadNiftyRegSplineGrid(
  const std::string& path, std::vector<std::string>& warnings, std::string& problem)
{
  vtkSmartPointer<vtkImageData> grid =
    ReadNIfTI(path, vtkDeformationIO::VectorFrame::FromHeader, warnings, problem, true);
  if (grid && grid->GetNumberOfScalarComponents() != 3)
  {
    problem = "a NiftyReg control-point grid needs 3 components per node";
    return nullptr;
  }
  return grid;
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
  if (array->GetNumberOfComponents() == 3)
  {
    vtkNew<vtkNIFTIImageHeader> header;
    header->SetIntentCode(vtkNIFTIImageHeader::IntentVector);
    header->SetSclSlope(1.0);
    writer->SetNIFTIHeader(header);
  }
  if (IsRotation(rasDirection))
  {
    writer->SetQFormMatrix(world);
  }
  writer->Write();
  return writer->GetErrorCode() == 0;
}
}
