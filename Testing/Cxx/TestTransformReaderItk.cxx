// ITK's transform files (text, HDF5, MATLAB) and chains of files through
// vtkDeformationTransformReader, against the formulas ITK's sources give:
// - a CompositeTransform applies the last added first, in .tfm and .h5
//   (with ITK's old misspelled dataset names too);
// - Euler3DTransform's fourth fixed parameter (ComputeZYX), float types,
//   a MATLAB v4 file in either byte order and precision, as vnl writes it;
// - several files chain as antsApplyTransforms' -t list; [file,1] inverts;
//   a dense field is a piece with its own grid;
// - every refusal, one line naming the file.
#include "TransformTesting.h"

#include <vtksys/SystemTools.hxx>

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataWriter.h"
#include "vtk_hdf5.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace
{
using namespace transform_testing;

const double Matrix[3][3] = { { 1.1, 0.05, -0.02 }, { -0.03, 0.95, 0.04 }, { 0.02, 0.01, 1.2 } };
const double Centre[3] = { 10.0, -20.0, 5.0 };
const double Shift[3] = { 1.5, -2.5, 0.75 };
const double Identity[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
const double Zero[3] = { 0, 0, 0 };
const double Move[3] = { 3, 4, -5 };

std::vector<double> AffineParameters()
{
  std::vector<double> values(Matrix[0], Matrix[0] + 9);
  values.insert(values.end(), Shift, Shift + 3);
  return values;
}

std::string Join(const std::vector<double>& values)
{
  std::ostringstream text;
  text.precision(17);
  for (size_t i = 0; i < values.size(); ++i)
  {
    text << (i ? " " : "") << values[i];
  }
  return text.str();
}

std::string TextTransform(const std::string& type, const std::vector<double>& parameters,
  const std::vector<double>& fixed, int index = 0)
{
  return "#Transform " + std::to_string(index) + "\nTransform: " + type +
    "\nParameters: " + Join(parameters) + "\nFixedParameters: " + Join(fixed) + "\n";
}

const std::string Banner = "#Insight Transform File V1.0\n";

void CheckText(const std::string& dir)
{
  const Formula affine = Affine(Matrix, Centre, Shift);
  const Formula translation = Affine(Identity, Zero, Move);
  const std::vector<double> centre(Centre, Centre + 3);
  // Added first the affine, last the translation: points meet the translation first.
  const std::string composite = Write(dir + "/composite.tfm",
    Banner + "#Transform 0\nTransform: CompositeTransform_double_3_3\n" +
      TextTransform("AffineTransform_double_3_3", AffineParameters(), centre, 1) +
      TextTransform("TranslationTransform_double_3_3", { 3, 4, -5 }, {}, 2));
  if (auto reader = Read({ composite }))
  {
    CheckAgainst(reader->GetTransform(), Then(translation, affine));
    DC_CHECK(reader->GetNumberOfPieces() == 2);
  }
  // As antsApplyTransforms takes -t composite.tfm -t [affine.txt,1]: the
  // composite first, then the affine's inverse.
  const std::string doubleAffine = Write(dir + "/affine.txt",
    Banner + TextTransform("AffineTransform_double_3_3", AffineParameters(), centre));
  if (auto reader = Read({ composite, "!" + doubleAffine }))
  {
    CheckAgainst(reader->GetTransform(), translation, 1e-9);
  }
  // A float type's parameters are the floats ITK wrote: the same transform,
  // to float's rounding of its values.
  if (auto reader = Read({ Write(dir + "/affine-float.tfm",
        Banner + TextTransform("AffineTransform_float_3_3", AffineParameters(), centre)) }))
  {
    CheckAgainst(reader->GetTransform(), affine, 1e-5);
  }
  // Euler3DTransform with ComputeZYX in its fourth fixed parameter.
  const double angle = 0.3;
  const double aboutX[3][3] = { { 1, 0, 0 }, { 0, std::cos(angle), -std::sin(angle) },
    { 0, std::sin(angle), std::cos(angle) } };
  if (auto reader = Read({ Write(dir + "/euler.tfm",
        Banner +
          TextTransform(
            "Euler3DTransform_double_3_3", { angle, 0, 0, 1.5, -2.5, 0.75 }, { 10, -20, 5, 1 })) }))
  {
    CheckAgainst(reader->GetTransform(), Affine(aboutX, Centre, Shift));
  }
}

/// One variable as vnl_matlab_write writes it: header, name, column of values.
template <typename Real>
void AppendVariable(
  std::string& bytes, const std::string& name, const std::vector<double>& values, bool bigEndian)
{
  const std::int32_t header[5] = { (bigEndian ? 1000 : 0) + (sizeof(Real) == 4 ? 10 : 0),
    static_cast<std::int32_t>(values.size()), 1, 0, static_cast<std::int32_t>(name.size() + 1) };
  const auto append = [&bytes, bigEndian](const void* value, size_t size)
  {
    std::string piece(static_cast<const char*>(value), size);
    if (bigEndian)
    {
      std::reverse(piece.begin(), piece.end());
    }
    bytes += piece;
  };
  for (const std::int32_t field : header)
  {
    append(&field, 4);
  }
  bytes += name + '\0';
  for (const double value : values)
  {
    const Real real = static_cast<Real>(value);
    append(&real, sizeof(Real));
  }
}

template <typename Real>
std::string MatlabAffine(bool bigEndian, size_t parameterCount = 12)
{
  std::vector<double> parameters = AffineParameters();
  parameters.resize(parameterCount);
  std::string bytes;
  AppendVariable<Real>(bytes,
    sizeof(Real) == 4 ? "AffineTransform_float_3_3" : "AffineTransform_double_3_3", parameters,
    bigEndian);
  AppendVariable<Real>(bytes, "fixed", { Centre[0], Centre[1], Centre[2] }, bigEndian);
  return bytes;
}

void CheckMatlab(const std::string& dir)
{
  const Formula affine = Affine(Matrix, Centre, Shift);
  for (const bool bigEndian : { false, true })
  {
    const std::string suffix = bigEndian ? "-big.mat" : ".mat";
    if (auto reader = Read({ Write(dir + "/double" + suffix, MatlabAffine<double>(bigEndian)) }))
    {
      CheckAgainst(reader->GetTransform(), affine);
    }
    if (auto reader = Read({ Write(dir + "/float" + suffix, MatlabAffine<float>(bigEndian)) }))
    {
      CheckAgainst(reader->GetTransform(), affine, 1e-4);
    }
  }
  CheckRefused({ Write(dir + "/nine.mat", MatlabAffine<double>(false, 9)) },
    { "nine.mat", "AffineTransform has 9 parameters; it needs 12" });
  const std::string whole = MatlabAffine<double>(false);
  CheckRefused({ Write(dir + "/cut.mat", whole.substr(0, whole.size() - 5)) },
    { "cut.mat", "truncated in a variable" });
  CheckRefused({ Write(dir + "/garbage.mat", "this is not a MATLAB file at all, just words") },
    { "garbage.mat", "not a MATLAB version 4 file" });
}

void WriteString(hid_t file, const std::string& path, const std::string& value)
{
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t set =
    H5Dcreate2(file, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text);
  H5Dclose(set);
  H5Sclose(space);
  H5Tclose(type);
}

void WriteNumbers(hid_t file, const std::string& path, const std::vector<double>& values)
{
  const hsize_t count = values.size();
  const hid_t space = H5Screate_simple(1, &count, nullptr);
  const hid_t set =
    H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  H5Sclose(space);
}

/// A CompositeTransform as ITK's HDF5TransformIO writes it, its second
/// transform under ITK's old misspelled dataset names.
std::string WriteHdf5Composite(const std::string& path, const std::string& group)
{
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(H5Gcreate2(file, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  for (const char* index : { "/0", "/1", "/2" })
  {
    H5Gclose(H5Gcreate2(file, (group + index).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  }
  WriteString(file, group + "/0/TransformType", "CompositeTransform_double_3_3");
  WriteString(file, group + "/1/TransformType", "AffineTransform_double_3_3");
  WriteNumbers(file, group + "/1/TransformParameters", AffineParameters());
  WriteNumbers(file, group + "/1/TransformFixedParameters", { Centre[0], Centre[1], Centre[2] });
  WriteString(file, group + "/2/TransformType", "TranslationTransform_double_3_3");
  WriteNumbers(file, group + "/2/TranformParameters", { 3, 4, -5 });
  WriteNumbers(file, group + "/2/TranformFixedParameters", {});
  H5Fclose(file);
  return path;
}

void CheckHdf5(const std::string& dir)
{
  if (auto reader = Read({ WriteHdf5Composite(dir + "/composite.h5", "/TransformGroup") }))
  {
    CheckAgainst(
      reader->GetTransform(), Then(Affine(Identity, Zero, Move), Affine(Matrix, Centre, Shift)));
  }
  CheckRefused({ WriteHdf5Composite(dir + "/other.h5", "/SomethingElse") },
    { "other.h5", "without /TransformGroup: not a transform file ITK wrote" });
  CheckRefused(
    { Write(dir + "/fake.h5", "plain text, not HDF5") }, { "fake.h5", "not an HDF5 file" });
}

/// A dense field u = (1, 2, 3) mm on a small grid, as a piece of a chain.
void CheckDenseField(const std::string& dir)
{
  vtkNew<vtkImageData> field;
  field->SetDimensions(5, 6, 7);
  field->SetSpacing(2, 2, 2);
  field->SetOrigin(-4, -5, -6);
  vtkNew<vtkDoubleArray> u;
  u->SetName("Displacement");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(field->GetNumberOfPoints());
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id)
  {
    u->SetTuple3(id, 1, 2, 3);
  }
  field->GetPointData()->SetVectors(u);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(field);
  writer->SetFileName((dir + "/warp.vti").c_str());
  writer->Write();
  const std::string affine = Write(dir + "/for-warp.tfm",
    Banner +
      TextTransform(
        "AffineTransform_double_3_3", AffineParameters(), { Centre[0], Centre[1], Centre[2] }));
  // As antsApplyTransforms -t warp.vti -t affine: the warp first.
  auto reader = Read({ dir + "/warp.vti", affine });
  if (!reader)
  {
    return;
  }
  const double inside[3] = { 0.5, 0.5, 0.5 };
  double out[3], expected[3], jacobian[3][3];
  reader->GetTransform()->TransformPoint(inside, out);
  const double moved[3] = { 1.5, 2.5, 3.5 };
  Affine(Matrix, Centre, Shift)(moved, expected, jacobian);
  for (int i = 0; i < 3; ++i)
  {
    DC_CHECK_NEAR(out[i], expected[i], 1e-12);
  }
  DC_CHECK(reader->GetReferenceGrid() && reader->GetReferenceGrid()->GetNumberOfPoints() == 210);
  CheckRefused(
    { "!" + dir + "/warp.vti" }, { "warp.vti", "only a linear transform can be inverted" });
}

void CheckRefusals(const std::string& dir)
{
  CheckRefused({ Write(dir + "/kernel.tfm",
                 Banner + TextTransform("ThinPlateSplineKernelTransform_double_3_3", { 1 }, {})) },
    { "kernel.tfm", "unknown transform type 'ThinPlateSplineKernelTransform_double_3_3'" });
  CheckRefused({ Write(dir + "/flat.tfm",
                 Banner + TextTransform("AffineTransform_double_2_2", { 1, 0, 0, 1, 0, 0 }, {})) },
    { "flat.tfm", "is a 2-D transform; DeformCast reads 3-D ones" });
  CheckRefused({ Write(dir + "/nan.tfm",
                 Banner +
                   "Transform: TranslationTransform_double_3_3\n"
                   "Parameters: 1 nan 3\nFixedParameters: \n") },
    { "nan.tfm", "line 3", "value 2, 'nan', is not a finite number" });
  CheckRefused({ Write(dir + "/two.tfm",
                 Banner + TextTransform("TranslationTransform_double_3_3", { 1, 2, 3 }, {}) +
                   TextTransform("TranslationTransform_double_3_3", { 1, 2, 3 }, {}, 1)) },
    { "two.tfm", "holds 2 transforms but no CompositeTransform" });
  CheckRefused({ Write(dir + "/early.tfm", Banner + "Parameters: 1 2 3\n") },
    { "early.tfm", "line 2: Parameters before any Transform line" });
  CheckRefused({ Write(dir + "/nested.tfm",
                 Banner +
                   "Transform: CompositeTransform_double_3_3\n"
                   "Transform: CompositeTransform_double_3_3\n") },
    { "nested.tfm", "a CompositeTransform within a CompositeTransform is not supported" });
  CheckRefused({ Write(dir + "/singular.tfm",
                 Banner +
                   TextTransform("MatrixOffsetTransformBase_double_3_3",
                     { 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 }, {})) },
    { "singular.tfm", "MatrixOffsetTransformBase's matrix is singular" });
  CheckRefused({ Write(dir + "/long-type.tfm",
                 Banner + TextTransform(std::string(200, 'A') + "_double_3_3", { 1 }, {})) },
    { "long-type.tfm", "a transform type of 211 characters is not an ITK transform type" });
  CheckRefused({ Write(dir + "/huge-field.tfm",
                 Banner +
                   TextTransform("DisplacementFieldTransform_double_3_3", {},
                     { 4194304, 2097152, 2097152, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1 })) },
    { "huge-field.tfm", "the grid of 4194304 x 2097152 x 2097152 points needs", "memory budget" });
  CheckRefused({ dir + "/absent.tfm" }, { "absent.tfm", "no such file" });
  CheckRefused({ Write(dir + "/empty.tfm", "") }, { "empty.tfm", "the file is empty" });
  CheckRefused(
    { Write(dir + "/transform.png", "x") }, { "transform.png", "unknown transform file" });
}
}

int TestTransformReaderItk(int argc, char* argv[])
{
  const std::string dir = OutputDirectory(argc, argv) + "/transforms-itk";
  vtksys::SystemTools::MakeDirectory(dir);
  CheckText(dir);
  CheckMatlab(dir);
  CheckHdf5(dir);
  CheckDenseField(dir);
  CheckRefusals(dir);
  return deformcast_testing::Result();
}
