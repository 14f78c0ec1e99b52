// What DeformCast writes as a NIfTI field reads through ITK's rules as the
// same field: transformix (elastix 5.0 with ITK 5.2 on Debian 12, 5.2 with
// ITK 5.4.3 on Debian 13, 5.3.1 with ITK 5.4.7 on forky) loads it as a
// DeformationFieldTransform on a rotated, anisotropic, shifted grid, and its
// `-def all` output (a MetaImage, ITK's own writer) holds the vectors and the
// geometry DeformCast wrote. The same data marked DISPVECT reads as one of
// the two things ITK releases make of it, which the test names.
//   DeformCastCxxTests TestDeformationNIfTIThroughITK TRANSFORMIX OUTPUT_DIR
#include "DeformCastTesting.h"
#include "vtkDeformationIO.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

namespace
{
// 30 degrees about (1, 1, 1) / sqrt(3).
const double Rotation[9] = { 0.9106836025229591, -0.2440169358562924, 0.3333333333333333,
  0.3333333333333333, 0.9106836025229591, -0.2440169358562924, -0.2440169358562924,
  0.3333333333333333, 0.9106836025229591 };

vtkSmartPointer<vtkImageData> MakeField()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(7, 6, 5);
  image->SetSpacing(0.75, 1.5, 2.5);
  image->SetOrigin(3.0, -4.0, 12.0);
  image->SetDirectionMatrix(Rotation);
  vtkNew<vtkFloatArray> field;
  field->SetName("Displacement");
  field->SetNumberOfComponents(3);
  field->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    field->SetTuple3(id, 0.5 + 0.01 * id, -0.05 * id, 2.0 - 0.0125 * id);
  }
  image->GetPointData()->SetVectors(field);
  return image;
}

/// A transformix parameter file: the field as the transform, its grid as the output grid.
void WriteParameters(const std::string& path, const std::string& fieldPath, vtkImageData* grid)
{
  std::ofstream file(path);
  const double* spacing = grid->GetSpacing();
  const double* origin = grid->GetOrigin();
  int dimensions[3];
  grid->GetDimensions(dimensions);
  file.precision(17);
  file << "(Transform \"DeformationFieldTransform\")\n"
       << "(DeformationFieldFileName \"" << fieldPath << "\")\n"
       << "(DeformationFieldInterpolationOrder 1)\n"
       << "(NumberOfParameters 0)\n"
       << "(InitialTransformParametersFileName \"NoInitialTransform\")\n"
       << "(HowToCombineTransforms \"Compose\")\n"
       << "(FixedImageDimension 3)\n(MovingImageDimension 3)\n"
       << "(FixedInternalImagePixelType \"float\")\n(MovingInternalImagePixelType \"float\")\n"
       << "(Size " << dimensions[0] << " " << dimensions[1] << " " << dimensions[2] << ")\n"
       << "(Index 0 0 0)\n"
       << "(Spacing " << spacing[0] << " " << spacing[1] << " " << spacing[2] << ")\n"
       << "(Origin " << origin[0] << " " << origin[1] << " " << origin[2] << ")\n"
       << "(Direction";
  // elastix lists the direction column by column, as ITK's MetaImage does.
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      file << " " << grid->GetDirectionMatrix()->GetElement(row, column);
    }
  }
  file << ")\n(UseDirectionCosines \"true\")\n"
       << "(ResampleInterpolator \"FinalBSplineInterpolator\")\n"
       << "(FinalBSplineInterpolationOrder 1)\n(Resampler \"DefaultResampler\")\n"
       << "(DefaultPixelValue 0)\n(ResultImageFormat \"mhd\")\n"
       << "(ResultImagePixelType \"float\")\n";
}

/// transformix -def all on @a fieldPath in @a run; the field it wrote, read
/// back, or null (the reason on stderr).
vtkSmartPointer<vtkImageData> ThroughTransformix(const std::string& transformix,
  const std::string& run, const std::string& fieldPath, vtkImageData* grid)
{
  WriteParameters(run + "/parameters.txt", fieldPath, grid);
  const std::string command = "'" + transformix + "' -def all -out '" + run + "' -tp '" + run +
    "/parameters.txt' > '" + run + "/stdout.txt' 2>&1";
  if (std::system(command.c_str()) != 0)
  {
    std::cerr << "  " << command << " failed: see " << run << "/transformix.log\n";
    return nullptr;
  }
  std::string error;
  vtkSmartPointer<vtkImageData> itk = vtkDeformationIO::Read(run + "/deformationField.mhd", error);
  if (!itk)
  {
    std::cerr << "  " << error << "\n";
  }
  return itk;
}

/// The largest difference between @a read and @a expected with each vector's
/// components mapped by @a map.
template <typename Map>
double LargestDifference(vtkDataArray* read, vtkDataArray* expected, Map map)
{
  if (!read || read->GetNumberOfTuples() != expected->GetNumberOfTuples())
  {
    return std::numeric_limits<double>::infinity();
  }
  double largest = 0.0;
  for (vtkIdType id = 0; id < expected->GetNumberOfTuples(); ++id)
  {
    const std::array<double, 3> mapped = map(expected->GetTuple3(id));
    for (int component = 0; component < 3; ++component)
    {
      largest = std::max(largest, std::abs(read->GetComponent(id, component) - mapped[component]));
    }
  }
  return largest;
}

/// Rewrites a NIfTI-1 file's intent_code (a 16-bit integer at byte 68).
void SetIntent(const std::string& path, std::int16_t intent)
{
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  file.seekp(68);
  file.write(reinterpret_cast<const char*>(&intent), sizeof(intent));
}
}

int TestDeformationNIfTIThroughITK(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: TestDeformationNIfTIThroughITK TRANSFORMIX OUTPUT_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string transformix = argv[1];
  // Which transformix (and so which ITK) read the files, for the README.
  const std::string versionPath = std::string(argv[2]) + "/transformix-version.txt";
  DC_CHECK(std::system(("'" + transformix + "' --version > '" + versionPath + "'").c_str()) == 0);
  std::string version;
  std::getline(std::ifstream(versionPath) >> std::ws, version);
  std::cout << version << "\n";
  vtkSmartPointer<vtkImageData> field = MakeField();
  vtkDataArray* expected = field->GetPointData()->GetVectors();
  const auto same = [](const double* u) { return std::array<double, 3>{ u[0], u[1], u[2] }; };
  std::string error;
  for (const std::string name : { "field.nii", "field.nii.gz" })
  {
    const std::string run = std::string(argv[2]) + "/through-itk-" + name.substr(6);
    vtksys::SystemTools::MakeDirectory(run);
    const std::string fieldPath = run + "/" + name;
    DC_CHECK(vtkDeformationIO::Write(field, fieldPath, error));
    vtkSmartPointer<vtkImageData> itk = ThroughTransformix(transformix, run, fieldPath, field);
    DC_CHECK(itk != nullptr);
    if (!itk)
    {
      continue;
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      DC_CHECK(itk->GetDimensions()[axis] == field->GetDimensions()[axis]);
      DC_CHECK_NEAR(itk->GetSpacing()[axis], field->GetSpacing()[axis], 1e-6);
      DC_CHECK_NEAR(itk->GetOrigin()[axis], field->GetOrigin()[axis], 1e-5);
    }
    for (int entry = 0; entry < 9; ++entry)
    {
      DC_CHECK_NEAR(itk->GetDirectionMatrix()->GetData()[entry], Rotation[entry], 1e-6);
    }
    // Linear interpolation at the grid's own points: float round-off only.
    const double largest = LargestDifference(itk->GetPointData()->GetVectors(), expected, same);
    std::cout << name << ": largest |u_ITK - u| = " << largest << "\n";
    DC_CHECK_NEAR(largest, 0.0, 1e-4);
  }

  // The same file marked DISPVECT (1006), which DeformCast never writes:
  // ITK before 5.4 reads it as a scalar (one value three times a vector),
  // ITK 5.4 and later (pull request 3884) as RAS vectors, converted to LPS.
  const std::string run = std::string(argv[2]) + "/through-itk-dispvect";
  vtksys::SystemTools::MakeDirectory(run);
  const std::string dispvect = run + "/field.nii";
  DC_CHECK(vtkDeformationIO::Write(field, dispvect, error));
  SetIntent(dispvect, 1006);
  vtkSmartPointer<vtkImageData> itk = ThroughTransformix(transformix, run, dispvect, field);
  DC_CHECK(itk != nullptr);
  vtkDataArray* read = itk ? itk->GetPointData()->GetVectors() : nullptr;
  // A scalar's vectors repeat one value (read on a grid of its own: the
  // values need not be the field's x).
  double spread = read ? 0.0 : std::numeric_limits<double>::infinity();
  for (vtkIdType id = 0; read && id < read->GetNumberOfTuples(); ++id)
  {
    const double* u = read->GetTuple3(id);
    spread = std::max(spread, std::max(std::abs(u[1] - u[0]), std::abs(u[2] - u[0])));
  }
  const double asRas = LargestDifference(read, expected,
    [](const double* u) {
      return std::array<double, 3>{ -u[0], -u[1], u[2] };
    });
  std::cout << "intent 1006: read as "
            << (spread < 1e-6     ? "a scalar"
                   : asRas < 1e-4 ? "RAS vectors"
                                  : "neither")
            << " (largest spread of a vector's components " << spread
            << ", largest difference from the field read as RAS " << asRas << ")\n";
  DC_CHECK(spread < 1e-6 || asRas < 1e-4);
  return deformcast_testing::Result();
}
