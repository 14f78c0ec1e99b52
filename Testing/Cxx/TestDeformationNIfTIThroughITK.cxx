// What DeformCast writes as a NIfTI field reads through ITK's rules as the
// same field: transformix (elastix 5.0, ITK 5.2) loads it as a
// DeformationFieldTransform on a rotated, anisotropic, shifted grid, and its
// `-def all` output (a MetaImage, ITK's own writer) holds the vectors and the
// geometry DeformCast wrote.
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
#include <cmath>
#include <cstdlib>
#include <fstream>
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
}

int TestDeformationNIfTIThroughITK(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: TestDeformationNIfTIThroughITK TRANSFORMIX OUTPUT_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string transformix = argv[1];
  vtkSmartPointer<vtkImageData> field = MakeField();
  std::string error;
  for (const std::string name : { "field.nii", "field.nii.gz" })
  {
    const std::string run = std::string(argv[2]) + "/through-itk-" + name.substr(6);
    vtksys::SystemTools::MakeDirectory(run);
    const std::string fieldPath = run + "/" + name;
    DC_CHECK(vtkDeformationIO::Write(field, fieldPath, error));
    WriteParameters(run + "/parameters.txt", fieldPath, field);
    const std::string command = "'" + transformix + "' -def all -out '" + run + "' -tp '" + run +
      "/parameters.txt' > '" + run + "/stdout.txt' 2>&1";
    const int status = std::system(command.c_str());
    DC_CHECK(status == 0);
    if (status != 0)
    {
      std::cerr << "  " << command << " failed: see " << run << "/transformix.log\n";
      continue;
    }
    vtkSmartPointer<vtkImageData> itk =
      vtkDeformationIO::Read(run + "/deformationField.mhd", error);
    DC_CHECK(itk != nullptr);
    if (!itk)
    {
      std::cerr << "  " << error << "\n";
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
    vtkDataArray* expected = field->GetPointData()->GetVectors();
    vtkDataArray* read = itk->GetPointData()->GetVectors();
    DC_CHECK(read && read->GetNumberOfTuples() == expected->GetNumberOfTuples());
    double largest = 0.0;
    for (vtkIdType id = 0; read && id < expected->GetNumberOfTuples(); ++id)
    {
      for (int component = 0; component < 3; ++component)
      {
        largest = std::max(largest,
          std::abs(read->GetComponent(id, component) - expected->GetComponent(id, component)));
      }
    }
    // Linear interpolation at the grid's own points: float round-off only.
    std::cout << name << ": largest |u_ITK - u| = " << largest << "\n";
    DC_CHECK_NEAR(largest, 0.0, 1e-4);
  }
  return deformcast_testing::Result();
}
