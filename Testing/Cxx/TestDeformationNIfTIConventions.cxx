// NIfTI displacement-field conventions: one analytic radial expansion
// (det J = 1.3^3 = 2.197 at its centre), written byte by byte in every
// convention the reader supports (ITK's LPS vectors, the standard's RAS
// DISPVECT, 4-D X x Y x Z x 3, FSL FNIRT's scaled-voxel frame, NiftyReg's
// and SPM's absolute positions, named frames), on a rotated, anisotropic,
// shifted grid of either handedness, gives the same determinant; the files
// that hold no displacements get their messages; what DeformCast writes is
// ITK's layout and reads back unchanged; scl_slope and scl_inter give the
// real values (float and int16 data alike), a NaN one is refused.
#include "DeformCastTesting.h"
#include "vtkDeformationFieldReader.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationMessageCapture.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
using Vector = std::array<double, 3>;
using Frame = vtkDeformationIO::VectorFrame;

constexpr int Size[3] = { 22, 20, 14 };
constexpr double PixDim[3] = { 1.5, 1.25, 2.0 };
constexpr double Strength = 0.3;
constexpr double Width = 7.0;

/// A file voxel to RAS: sform rows [R · diag(pixdim) | t].
struct Grid
{
  double Sform[3][4];

  Vector ToRas(int i, int j, int k) const
  {
    Vector x{};
    for (int row = 0; row < 3; ++row)
    {
      x[row] = this->Sform[row][0] * i + this->Sform[row][1] * j + this->Sform[row][2] * k +
        this->Sform[row][3];
    }
    return x;
  }

  double Determinant() const
  {
    const auto& m = this->Sform;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }

  /// A RAS vector in file-voxel steps: the sform's 3 x 3 inverted.
  Vector ToVoxels(const Vector& ras) const
  {
    const auto& m = this->Sform;
    const double d = this->Determinant();
    const double inverse[3][3] = { { (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d,
                                     (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d,
                                     (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d },
      { (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d, (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d,
        (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d },
      { (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d, (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d,
        (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d } };
    Vector v{};
    for (int row = 0; row < 3; ++row)
    {
      v[row] = inverse[row][0] * ras[0] + inverse[row][1] * ras[1] + inverse[row][2] * ras[2];
    }
    return v;
  }
};

/// 20 degrees about (1, 2, 2) / 3, times pixdim, at a shifted origin; with
/// @a mirrored, the first file axis reversed (a negative determinant).
Grid MakeGrid(bool mirrored)
{
  const double angle = 20.0 * 3.14159265358979323846 / 180.0;
  const double axis[3] = { 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0 };
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double rotation[3][3] = {
    { t * axis[0] * axis[0] + c, t * axis[0] * axis[1] - s * axis[2],
      t * axis[0] * axis[2] + s * axis[1] },
    { t * axis[0] * axis[1] + s * axis[2], t * axis[1] * axis[1] + c,
      t * axis[1] * axis[2] - s * axis[0] },
    { t * axis[0] * axis[2] - s * axis[1], t * axis[1] * axis[2] + s * axis[0],
      t * axis[2] * axis[2] + c },
  };
  const double offset[3] = { -17.0, 41.5, -8.25 };
  Grid grid{};
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      grid.Sform[row][column] =
        rotation[row][column] * PixDim[column] * (mirrored && column == 0 ? -1.0 : 1.0);
    }
    grid.Sform[row][3] = offset[row];
  }
  return grid;
}

Vector RasToLps(const Vector& v)
{
  return { -v[0], -v[1], v[2] };
}

/// The expansion's centre: the grid's middle voxel, in LPS.
Vector Centre(const Grid& grid)
{
  return RasToLps(grid.ToRas(Size[0] / 2, Size[1] / 2, Size[2] / 2));
}

/// u(x) = s e^(-r^2 / 2w^2) (x - c), in LPS.
Vector Displacement(const Vector& x, const Vector& centre)
{
  const Vector r = { x[0] - centre[0], x[1] - centre[1], x[2] - centre[2] };
  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const double f = Strength * std::exp(-r2 / (2.0 * Width * Width));
  return { f * r[0], f * r[1], f * r[2] };
}

/// det(I + grad u) = (1 + f)^2 (1 + f (1 - r^2 / w^2)).
double AnalyticDeterminant(const Vector& x, const Vector& centre)
{
  const double r2 = (x[0] - centre[0]) * (x[0] - centre[0]) +
    (x[1] - centre[1]) * (x[1] - centre[1]) + (x[2] - centre[2]) * (x[2] - centre[2]);
  const double f = Strength * std::exp(-r2 / (2.0 * Width * Width));
  return (1.0 + f) * (1.0 + f) * (1.0 + f * (1.0 - r2 / (Width * Width)));
}

/// How a convention stores the vector of the voxel at RAS @a x.
enum class Storage
{
  LpsDisplacement,
  RasDisplacement,
  RasPosition,
  FSLScaledVoxels
};

Vector Stored(Storage storage, const Grid& grid, int i, int j, int k)
{
  const Vector xRas = grid.ToRas(i, j, k);
  const Vector uLps = Displacement(RasToLps(xRas), Centre(grid));
  const Vector uRas = RasToLps(uLps);
  switch (storage)
  {
    case Storage::LpsDisplacement:
      return uLps;
    case Storage::RasDisplacement:
      return uRas;
    case Storage::RasPosition:
      return { xRas[0] + uRas[0], xRas[1] + uRas[1], xRas[2] + uRas[2] };
    default:
    {
      // FSL: voxels times pixdim, x reversed for a positive determinant.
      const Vector voxels = grid.ToVoxels(uRas);
      const double xOrder = grid.Determinant() > 0.0 ? -1.0 : 1.0;
      return { xOrder * voxels[0] * PixDim[0], voxels[1] * PixDim[1], voxels[2] * PixDim[2] };
    }
  }
}

struct Convention
{
  std::string Name;
  int IntentCode;
  std::string IntentName;
  float IntentP1;
  Storage How;
  bool FourDimensional;
  Frame ReadFrame;
  std::string ExpectedWarning; ///< words the one warning holds; empty for none
};

template <typename T>
void Put(std::vector<char>& header, int offset, T value)
{
  std::memcpy(header.data() + offset, &value, sizeof(T));
}

/// A NIfTI-1 .nii of float vectors, written field by field (sform only).
void WriteField(const std::string& path, const Grid& grid, const Convention& convention)
{
  std::vector<char> header(352, 0);
  Put<std::int32_t>(header, 0, 348);
  const std::int16_t dim[8] = { static_cast<std::int16_t>(convention.FourDimensional ? 4 : 5),
    Size[0], Size[1], Size[2], static_cast<std::int16_t>(convention.FourDimensional ? 3 : 1),
    static_cast<std::int16_t>(convention.FourDimensional ? 1 : 3), 1, 1 };
  for (int i = 0; i < 8; ++i)
  {
    Put<std::int16_t>(header, 40 + 2 * i, dim[i]);
  }
  Put<float>(header, 56, convention.IntentP1);
  Put<std::int16_t>(header, 68, static_cast<std::int16_t>(convention.IntentCode));
  Put<std::int16_t>(header, 70, 16); // float32
  Put<std::int16_t>(header, 72, 32);
  const float pixdim[8] = { 1.0f, static_cast<float>(PixDim[0]), static_cast<float>(PixDim[1]),
    static_cast<float>(PixDim[2]), 1.0f, 1.0f, 1.0f, 1.0f };
  for (int i = 0; i < 8; ++i)
  {
    Put<float>(header, 76 + 4 * i, pixdim[i]);
  }
  Put<float>(header, 108, 352.0f);
  Put<float>(header, 112, 1.0f);     // scl_slope
  Put<std::int16_t>(header, 254, 1); // sform_code
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      Put<float>(header, 280 + 16 * row + 4 * column, static_cast<float>(grid.Sform[row][column]));
    }
  }
  std::strncpy(header.data() + 328, convention.IntentName.c_str(), 15);
  std::memcpy(header.data() + 344, "n+1", 4);
  // Vector planes: every voxel's first component, then the second, the third.
  std::vector<float> data;
  for (int component = 0; component < 3; ++component)
  {
    for (int k = 0; k < Size[2]; ++k)
    {
      for (int j = 0; j < Size[1]; ++j)
      {
        for (int i = 0; i < Size[0]; ++i)
        {
          data.push_back(static_cast<float>(Stored(convention.How, grid, i, j, k)[component]));
        }
      }
    }
  }
  std::ofstream file(path, std::ios::binary);
  file.write(header.data(), static_cast<std::streamsize>(header.size()));
  file.write(reinterpret_cast<const char*>(data.data()),
    static_cast<std::streamsize>(data.size() * sizeof(float)));
}

/**
 * Largest |measured det - analytic det| over the points two voxels or more
 * from a face (the faces take one-sided differences); -1 if unreadable.
 * The displacements read must be the analytic LPS ones: a determinant alone
 * would not see a frame error in absolute fields, whose Jacobian carries it.
 */
double DeterminantError(const std::string& path, const Grid& grid, Frame frame,
  const std::string& expectedWarning, double& centreDeterminant)
{
  std::string error;
  std::vector<std::string> warnings;
  vtkSmartPointer<vtkImageData> field = vtkDeformationIO::Read(path, error, frame, &warnings);
  DC_CHECK(field != nullptr);
  if (!field)
  {
    std::cerr << "  " << error << "\n";
    return -1.0;
  }
  DC_CHECK(warnings.size() == (expectedWarning.empty() ? 0u : 1u));
  for (const std::string& warning : warnings)
  {
    const bool expected = !expectedWarning.empty() &&
      warning.find(expectedWarning) != std::string::npos && warning.find(path) != std::string::npos;
    DC_CHECK(expected);
    if (!expected)
    {
      std::cerr << "  warning: " << warning << "\n";
    }
  }
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field);
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
  measures->Update();
  vtkDataArray* determinant =
    measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::DeterminantArrayName());
  DC_CHECK(determinant != nullptr);
  if (!determinant)
  {
    return -1.0;
  }
  const Vector centre = Centre(grid);
  double largest = 0.0;
  centreDeterminant = 0.0;
  double nearest = 1e300;
  double largestDisplacementError = 0.0;
  for (int k = 2; k < Size[2] - 2; ++k)
  {
    for (int j = 2; j < Size[1] - 2; ++j)
    {
      for (int i = 2; i < Size[0] - 2; ++i)
      {
        Vector x;
        field->TransformIndexToPhysicalPoint(i, j, k, x.data());
        const double value =
          determinant->GetTuple1(field->ComputePointId(std::array<int, 3>{ i, j, k }.data()));
        largest = std::max(largest, std::abs(value - AnalyticDeterminant(x, centre)));
        double u[3];
        field->GetPointData()->GetVectors()->GetTuple(
          field->ComputePointId(std::array<int, 3>{ i, j, k }.data()), u);
        const Vector expected = Displacement(x, centre);
        largestDisplacementError =
          std::max({ largestDisplacementError, std::abs(u[0] - expected[0]),
            std::abs(u[1] - expected[1]), std::abs(u[2] - expected[2]) });
        const double distance = std::hypot(x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]);
        if (distance < nearest)
        {
          nearest = distance;
          centreDeterminant = value;
        }
      }
    }
  }
  // Float storage of positions ~60 mm from the origin: ~4e-6 mm per component.
  DC_CHECK_NEAR(largestDisplacementError, 0.0, 2e-5);
  return largest;
}

void TestConventions(const std::string& directory, bool mirrored)
{
  const Grid grid = MakeGrid(mirrored);
  const std::vector<Convention> conventions = {
    { "itk", 1007, "", 0.0f, Storage::LpsDisplacement, false, Frame::FromHeader, "" },
    { "dispvect", 1006, "", 0.0f, Storage::RasDisplacement, false, Frame::FromHeader, "" },
    { "dispvect-4d", 1006, "", 0.0f, Storage::RasDisplacement, true, Frame::FromHeader, "4-D" },
    { "vector-4d", 1007, "", 0.0f, Storage::LpsDisplacement, true, Frame::FromHeader, "4-D" },
    { "no-intent", 0, "", 0.0f, Storage::LpsDisplacement, false, Frame::FromHeader,
      "read as ITK's LPS" },
    { "no-intent-named-ras", 0, "", 0.0f, Storage::RasDisplacement, false, Frame::RAS, "" },
    { "dispvect-named-lps", 1006, "", 0.0f, Storage::LpsDisplacement, false, Frame::LPS, "" },
    { "fnirt", 2006, "", 0.0f, Storage::FSLScaledVoxels, false, Frame::FromHeader, "" },
    { "niftyreg-deformation", 1007, "NREG_TRANS", 0.0f, Storage::RasPosition, false,
      Frame::FromHeader, "" },
    { "niftyreg-displacement", 1007, "NREG_TRANS", 1.0f, Storage::RasDisplacement, false,
      Frame::FromHeader, "" },
    { "spm-mapping", 1007, "Mapping", 0.0f, Storage::RasPosition, false, Frame::FromHeader, "" },
  };
  double referenceError = -1.0;
  for (const Convention& convention : conventions)
  {
    const std::string path =
      directory + "/convention-" + convention.Name + (mirrored ? "-mirrored" : "") + ".nii";
    WriteField(path, grid, convention);
    double centreDeterminant = 0.0;
    const double error = DeterminantError(
      path, grid, convention.ReadFrame, convention.ExpectedWarning, centreDeterminant);
    if (referenceError < 0.0)
    {
      // ITK's convention first: its error is the central differences' truncation.
      referenceError = error;
      DC_CHECK(error > 0.0 && error < 0.05);
    }
    std::cout << convention.Name << (mirrored ? " (mirrored)" : "") << ": det J at the centre "
              << centreDeterminant << ", largest error " << error << "\n";
    DC_CHECK_NEAR(centreDeterminant, 2.197, referenceError + 1e-3);
    // Float storage of positions ~60 mm loses ~4e-6 mm per component.
    DC_CHECK_NEAR(error, referenceError, 2e-4);
  }
}

/// Files that hold no displacements, each refused with its way out.
void TestRefused(const std::string& directory)
{
  const Grid grid = MakeGrid(false);
  struct Refusal
  {
    Convention File;
    std::string Words;
  };
  const std::vector<Refusal> refusals = {
    { { "fsl-cubic", 2007, "", 0.0f, Storage::LpsDisplacement, false, Frame::FromHeader, "" },
      "2007 (FSL_CUBIC_SPLINE_COEFFICIENTS) holds FSL coefficients" },
    { { "fsl-dct", 2008, "", 0.0f, Storage::LpsDisplacement, false, Frame::FromHeader, "" },
      "2008 (FSL_DCT_COEFFICIENTS)" },
    { { "fsl-quadratic", 2009, "", 0.0f, Storage::LpsDisplacement, false, Frame::FromHeader, "" },
      "2009 (FSL_QUADRATIC_SPLINE_COEFFICIENTS)" },
    { { "topup", 2016, "", 0.0f, Storage::LpsDisplacement, false, Frame::RAS, "" },
      "fnirtfileutils" },
    { { "niftyreg-cpp", 1007, "NREG_TRANS", 2.0f, Storage::LpsDisplacement, false,
        Frame::FromHeader, "" },
      "NiftyReg control-point grid (NREG_TRANS, intent_p1 2)" },
    { { "niftyreg-velocity-grid", 1007, "NREG_TRANS", 5.0f, Storage::LpsDisplacement, false,
        Frame::FromHeader, "" },
      "NiftyReg velocity control-point grid" },
    { { "niftyreg-velocity", 1007, "NREG_TRANS", 4.0f, Storage::LpsDisplacement, false, Frame::LPS,
        "" },
      "NiftyReg velocity field (NREG_TRANS, intent_p1 4), not a displacement field: convert it "
      "with 'reg_transform -ref REFERENCE -disp FILE FIELD.nii.gz'" },
  };
  for (const Refusal& refusal : refusals)
  {
    const std::string path = directory + "/refused-" + refusal.File.Name + ".nii";
    WriteField(path, grid, refusal.File);
    std::string error;
    vtkSmartPointer<vtkImageData> image =
      vtkDeformationIO::Read(path, error, refusal.File.ReadFrame);
    const bool refused = !image && error.find(refusal.Words) != std::string::npos &&
      error.rfind("'" + path + "': ", 0) == 0 && error.find('\n') == std::string::npos;
    DC_CHECK(refused);
    if (!refused)
    {
      std::cerr << "  " << refusal.File.Name << ": '" << error << "'\n";
    }
  }
}

/// What DeformCast writes: intent 1007, X x Y x Z x 1 x 3, LPS vectors as
/// they are (ITK's reading), and it reads back unchanged without a warning.
void TestWritten(const std::string& directory)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(6, 5, 4);
  image->SetSpacing(0.75, 1.5, 2.5);
  image->SetOrigin(3.0, -4.0, 12.0);
  vtkNew<vtkFloatArray> field;
  field->SetName("Displacement");
  field->SetNumberOfComponents(3);
  field->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    field->SetTuple3(id, 0.5 + 0.01 * id, -0.25 * id, 2.0 - 0.125 * id);
  }
  image->GetPointData()->SetVectors(field);
  const std::string path = directory + "/written-field.nii";
  std::string error;
  DC_CHECK(vtkDeformationIO::Write(image, path, error));

  std::ifstream file(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  DC_CHECK(bytes.size() >= 352 + 120 * 3 * sizeof(float));
  if (bytes.size() < 352 + 120 * 3 * sizeof(float))
  {
    return;
  }
  const auto get16 = [&](int offset)
  {
    std::int16_t value;
    std::memcpy(&value, bytes.data() + offset, 2);
    return value;
  };
  DC_CHECK(get16(68) == 1007);
  const std::int16_t expectedDim[6] = { 5, 6, 5, 4, 1, 3 };
  for (int i = 0; i < 6; ++i)
  {
    DC_CHECK(get16(40 + 2 * i) == expectedDim[i]);
  }
  float voxOffset;
  std::memcpy(&voxOffset, bytes.data() + 108, 4);
  // Planes: x components of all 120 voxels, then y, then z; as stored.
  for (int component = 0; component < 3; ++component)
  {
    for (vtkIdType id = 0; id < 120; id += 17)
    {
      float stored;
      std::memcpy(
        &stored, bytes.data() + static_cast<size_t>(voxOffset) + 4 * (component * 120 + id), 4);
      DC_CHECK(stored == field->GetComponent(id, component));
    }
  }

  std::vector<std::string> warnings;
  vtkSmartPointer<vtkImageData> read =
    vtkDeformationIO::Read(path, error, Frame::FromHeader, &warnings);
  DC_CHECK(read != nullptr && warnings.empty());
  vtkDataArray* back = read ? read->GetPointData()->GetVectors() : nullptr;
  DC_CHECK(back != nullptr);
  for (vtkIdType id = 0; back && id < image->GetNumberOfPoints(); ++id)
  {
    for (int component = 0; component < 3; ++component)
    {
      DC_CHECK(back->GetComponent(id, component) == field->GetComponent(id, component));
    }
  }
}

/// A named RAS frame flips a MetaImage's and a .vti's vectors (LPS by definition).
void TestNamedFrameOtherFormats(const std::string& directory)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 2);
  vtkNew<vtkFloatArray> field;
  field->SetName("Displacement");
  field->SetNumberOfComponents(3);
  field->SetNumberOfTuples(image->GetNumberOfPoints());
  field->Fill(0.0);
  field->SetTuple3(4, 1.0, 2.0, 3.0);
  image->GetPointData()->SetVectors(field);
  for (const std::string extension : { ".mha", ".vti" })
  {
    const std::string path = directory + "/named-frame" + extension;
    std::string error;
    DC_CHECK(vtkDeformationIO::Write(image, path, error));
    vtkSmartPointer<vtkImageData> lps = vtkDeformationIO::Read(path, error);
    vtkSmartPointer<vtkImageData> ras = vtkDeformationIO::Read(path, error, Frame::RAS);
    DC_CHECK(lps && ras);
    if (!lps || !ras)
    {
      continue;
    }
    double asStored[3], asRas[3];
    lps->GetPointData()->GetVectors()->GetTuple(4, asStored);
    ras->GetPointData()->GetVectors()->GetTuple(4, asRas);
    DC_CHECK(asStored[0] == 1.0 && asStored[1] == 2.0 && asStored[2] == 3.0);
    DC_CHECK(asRas[0] == -1.0 && asRas[1] == -2.0 && asRas[2] == 3.0);
  }
}

/// The pipeline reader: the frame as a property, the warnings kept.
void TestReader(const std::string& directory)
{
  const Grid grid = MakeGrid(false);
  const Vector centre = Centre(grid);
  vtkNew<vtkDeformationFieldReader> reader;
  reader->SetFileName((directory + "/convention-no-intent-named-ras.nii").c_str());
  reader->SetVectorFrameToRAS();
  reader->Update();
  DC_CHECK(reader->GetNumberOfWarnings() == 0);
  vtkImageData* field = reader->GetOutput();
  vtkDataArray* vectors = field->GetPointData()->GetVectors();
  DC_CHECK(vectors != nullptr);
  if (vectors)
  {
    Vector x;
    field->TransformIndexToPhysicalPoint(5, 7, 3, x.data());
    double u[3];
    vectors->GetTuple(field->ComputePointId(std::array<int, 3>{ 5, 7, 3 }.data()), u);
    const Vector expected = Displacement(x, centre);
    for (int axis = 0; axis < 3; ++axis)
    {
      DC_CHECK_NEAR(u[axis], expected[axis], 1e-5);
    }
  }
  {
    vtkDeformationMessageCapture capture;
    reader->SetVectorFrameToFromHeader();
    reader->Update();
    DC_CHECK(reader->GetNumberOfWarnings() == 1 && !capture.HasError());
    DC_CHECK(reader->GetWarning(0) &&
      std::string(reader->GetWarning(0)).find("read as ITK's LPS") != std::string::npos);
    DC_CHECK(capture.GetFirstMessage().find("read as ITK's LPS") != std::string::npos);
  }
  vtkDeformationMessageCapture capture;
  reader->SetFileName((directory + "/refused-fsl-dct.nii").c_str());
  reader->Update();
  DC_CHECK(capture.HasError() &&
    capture.GetFirstMessage().find("FSL_DCT_COEFFICIENTS") != std::string::npos);
}

/// What a stored value y of voxel @a id, component @a component is.
double StoredValue(vtkIdType id, int component)
{
  return static_cast<double>(id) - 3.0 * component + 1.0;
}

/**
 * A 4 x 3 x 2 NIfTI-1 .nii of @a components (1, or 3 as X x Y x Z x 1 x 3)
 * StoredValue()s as @a T (NIfTI datatype @a datatype), with the pixdim grid
 * and the given intent code, scl_slope and scl_inter.
 */
template <typename T>
void WriteScaled(const std::string& path, int components, std::int16_t datatype, int intent,
  float slope, float intercept)
{
  constexpr int voxels = 4 * 3 * 2;
  std::vector<char> header(352, 0);
  Put<std::int32_t>(header, 0, 348);
  const std::int16_t dim[8] = { static_cast<std::int16_t>(components == 3 ? 5 : 3), 4, 3, 2, 1,
    static_cast<std::int16_t>(components), 1, 1 };
  for (int i = 0; i < 8; ++i)
  {
    Put<std::int16_t>(header, 40 + 2 * i, dim[i]);
  }
  Put<std::int16_t>(header, 68, static_cast<std::int16_t>(intent));
  Put<std::int16_t>(header, 70, datatype);
  Put<std::int16_t>(header, 72, static_cast<std::int16_t>(8 * sizeof(T)));
  for (int i = 0; i < 8; ++i)
  {
    Put<float>(header, 76 + 4 * i, 1.0f);
  }
  Put<float>(header, 108, 352.0f);
  Put<float>(header, 112, slope);
  Put<float>(header, 116, intercept);
  std::memcpy(header.data() + 344, "n+1", 4);
  std::vector<T> data;
  for (int component = 0; component < components; ++component)
  {
    for (vtkIdType id = 0; id < voxels; ++id)
    {
      data.push_back(static_cast<T>(StoredValue(id, component)));
    }
  }
  std::ofstream file(path, std::ios::binary);
  file.write(header.data(), static_cast<std::streamsize>(header.size()));
  file.write(reinterpret_cast<const char*>(data.data()),
    static_cast<std::streamsize>(data.size() * sizeof(T)));
}

/**
 * Reads @a path and checks that its array is of @a type and holds
 * sign[c] * (slope * y + intercept) for every stored value y.
 */
void CheckScaled(const std::string& path, int type, double slope, double intercept,
  const Vector& sign = { 1.0, 1.0, 1.0 })
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  vtkDataArray* values = image ? image->GetPointData()->GetArray(0) : nullptr;
  DC_CHECK(values != nullptr);
  if (!values)
  {
    std::cerr << "  " << error << "\n";
    return;
  }
  DC_CHECK(values->GetDataType() == type);
  double largestError = 0.0;
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    for (int component = 0; component < values->GetNumberOfComponents(); ++component)
    {
      const double expected = sign[component] * (slope * StoredValue(id, component) + intercept);
      largestError =
        std::max(largestError, std::abs(values->GetComponent(id, component) - expected));
    }
  }
  DC_CHECK_NEAR(largestError, 0.0, 0.0);
}

/**
 * scl_slope and scl_inter (NIfTI-1: x = scl_slope * y + scl_inter, none
 * where scl_slope is 0) give the real values, before the vectors' frame,
 * as float for float and 16-bit data and double for wider; non-finite ones
 * are refused.
 */
void TestScaling(const std::string& directory)
{
  constexpr std::int16_t int16 = 4, float32 = 16, float64 = 64, int32 = 8;
  const std::string scaled = directory + "/scaled";
  WriteScaled<float>(scaled + "-float.nii", 3, float32, 1007, 2.0f, 0.5f);
  CheckScaled(scaled + "-float.nii", VTK_FLOAT, 2.0, 0.5);
  WriteScaled<std::int16_t>(scaled + "-int16.nii", 3, int16, 1007, 2.0f, 0.5f);
  CheckScaled(scaled + "-int16.nii", VTK_FLOAT, 2.0, 0.5);
  WriteScaled<std::int32_t>(scaled + "-int32.nii", 3, int32, 1007, 2.0f, 0.5f);
  CheckScaled(scaled + "-int32.nii", VTK_DOUBLE, 2.0, 0.5);
  WriteScaled<double>(scaled + "-double.nii", 3, float64, 1007, 2.0f, 0.5f);
  CheckScaled(scaled + "-double.nii", VTK_DOUBLE, 2.0, 0.5);
  // RAS vectors: the intercept is a real value too, so it changes sign with x and y.
  WriteScaled<std::int16_t>(scaled + "-int16-dispvect.nii", 3, int16, 1006, 2.0f, 0.5f);
  CheckScaled(scaled + "-int16-dispvect.nii", VTK_FLOAT, 2.0, 0.5, { -1.0, -1.0, 1.0 });
  // A scalar volume's voxels are scaled the same way.
  WriteScaled<std::int16_t>(scaled + "-int16-scalar.nii", 1, int16, 0, 2.0f, 0.5f);
  CheckScaled(scaled + "-int16-scalar.nii", VTK_FLOAT, 2.0, 0.5);

  // A slope of 0 means no scaling, whatever the intercept; (1, 0) changes nothing.
  WriteScaled<std::int16_t>(scaled + "-slope0.nii", 3, int16, 1007, 0.0f, 0.5f);
  CheckScaled(scaled + "-slope0.nii", VTK_SHORT, 1.0, 0.0);
  WriteScaled<float>(scaled + "-unit.nii", 3, float32, 1007, 1.0f, 0.0f);
  CheckScaled(scaled + "-unit.nii", VTK_FLOAT, 1.0, 0.0);

  const float nan = std::nanf("");
  const float infinity = HUGE_VALF;
  const std::vector<std::pair<std::string, std::array<float, 2>>> refusals = {
    { "scl_slope is nan", { nan, 0.5f } },
    { "scl_slope is -inf", { -infinity, 0.0f } },
    { "scl_inter is inf", { 2.0f, infinity } },
  };
  for (size_t i = 0; i < refusals.size(); ++i)
  {
    const std::string path = scaled + "-refused-" + std::to_string(i) + ".nii";
    const std::array<float, 2>& scaling = refusals[i].second;
    WriteScaled<std::int16_t>(path, 3, int16, 1007, scaling[0], scaling[1]);
    std::string error;
    vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
    const bool refused = !image && error.rfind("'" + path + "': " + refusals[i].first, 0) == 0 &&
      error.find('\n') == std::string::npos;
    DC_CHECK(refused);
    if (!refused)
    {
      std::cerr << "  '" << error << "'\n";
    }
  }
}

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
}

int TestDeformationNIfTIConventions(int argc, char* argv[])
{
  const std::string directory = OutputDirectory(argc, argv);
  TestConventions(directory, false);
  TestConventions(directory, true);
  TestRefused(directory);
  TestWritten(directory);
  TestNamedFrameOtherFormats(directory);
  TestReader(directory);
  TestScaling(directory);
  return deformcast_testing::Result();
}
