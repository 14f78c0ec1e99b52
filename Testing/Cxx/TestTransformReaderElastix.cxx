// elastix parameter files through vtkDeformationTransformReader, against
// the formulas elastix's sources give (elxTransformBase,
// AdvancedCombinationTransform, the transforms' ReadFromFile):
// - a chain through InitialTransformParameterFileName (relative: beside the
//   file), composed (current(initial(x))) and added (current(x) +
//   initial(x) - x), NoInitialTransform, the older ...ParametersFileName;
// - Euler (ComputeZYX both ways), Similarity, Affine with its centre, a
//   B-spline whose GridDirection is column-major, the fixed image's grid;
// - NonlinearOnly leaving the linear pieces out;
// - every refusal the reader promises, one line naming the file.
#include "TransformTesting.h"

#include <vtksys/SystemTools.hxx>

#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"

#include <cmath>
#include <sstream>

namespace
{
using namespace transform_testing;

const double Matrix[3][3] = { { 1.1, 0.05, -0.02 }, { -0.03, 0.95, 0.04 }, { 0.02, 0.01, 1.2 } };
const double Centre[3] = { 10.0, -20.0, 5.0 };
const double Translation[3] = { 1.5, -2.5, 0.75 };

std::string Header(const std::string& transform, const std::string& initial,
  const std::string& combine, const std::string& parameters)
{
  return "// written by a test\n(Transform \"" + transform + "\")\n" +
    "(InitialTransformParameterFileName \"" + initial + "\")\n(HowToCombineTransforms \"" +
    combine +
    "\")\n(FixedImageDimension 3)\n(MovingImageDimension 3)\n"
    "(Size 10 12 8)\n(Index 0 0 0)\n(Spacing 2.0 1.5 3.0)\n(Origin -10 -12 -9)\n"
    "(Direction 0 1 0 -1 0 0 0 0 1)\n(UseDirectionCosines \"true\")\n(TransformParameters " +
    parameters + ")\n";
}

std::string AffineParameters()
{
  std::ostringstream text;
  text.precision(17);
  for (const auto& row : Matrix)
  {
    text << row[0] << " " << row[1] << " " << row[2] << " ";
  }
  text << Translation[0] << " " << Translation[1] << " " << Translation[2];
  return text.str();
}

std::string CentreLine()
{
  return "(CenterOfRotationPoint 10 -20 5)\n";
}

const double Identity[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
const double Origin[3] = { 0, 0, 0 };

void CheckChains(const std::string& dir)
{
  const std::string affine = Write(dir + "/affine.txt",
    Header("AffineTransform", "NoInitialTransform", "Compose", AffineParameters()) + CentreLine());
  const double shift[3] = { 3.0, 4.0, -5.0 };
  // A relative initial file, found beside the naming file (not in the working directory).
  Write(dir + "/composed.txt", Header("TranslationTransform", "affine.txt", "Compose", "3 4 -5"));
  Write(dir + "/added.txt", Header("TranslationTransform", "affine.txt", "Add", "3 4 -5"));
  const Formula affineFormula = Affine(Matrix, Centre, Translation);
  const Formula translation = Affine(Identity, Origin, shift);
  if (auto reader = Read({ affine }))
  {
    CheckAgainst(reader->GetTransform(), affineFormula);
    DC_CHECK(reader->GetNumberOfPieces() == 1 && reader->GetPieceIsLinear(0));
  }
  if (auto reader = Read({ dir + "/composed.txt" }))
  {
    CheckAgainst(reader->GetTransform(), Then(affineFormula, translation));
    DC_CHECK(reader->GetNumberOfPieces() == 2);
  }
  if (auto reader = Read({ dir + "/added.txt" }))
  {
    // Adding a translation to anything shifts it: A (x - c) + c + t + s.
    CheckAgainst(reader->GetTransform(), Then(affineFormula, translation));
  }
  // The older name of the initial file's parameter, and an addition of two affines.
  std::string older =
    Header("AffineTransform", "affine.txt", "Add", AffineParameters()) + CentreLine();
  older.replace(
    older.find("InitialTransformParameterFileName"), 33, "InitialTransformParametersFileName");
  if (auto reader = Read({ Write(dir + "/older.txt", older) }))
  {
    double twice[3][3], twiceShift[3];
    for (int row = 0; row < 3; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        twice[row][column] = 2 * Matrix[row][column] - (row == column);
      }
      twiceShift[row] = 2 * Translation[row];
    }
    CheckAgainst(reader->GetTransform(), Affine(twice, Centre, twiceShift));
  }
  // NonlinearOnly leaves both linear pieces out: the identity.
  if (auto reader = Read({ dir + "/composed.txt" }, true))
  {
    CheckAgainst(reader->GetTransform(), Affine(Identity, Origin, Origin));
    DC_CHECK(reader->GetPieceIsLeftOut(0) && reader->GetPieceIsLeftOut(1));
  }
}

/// A rotation matrix from Euler angles as ITK's Euler3DTransform composes them.
void EulerMatrix(const double angles[3], bool zyx, double matrix[3][3])
{
  const double cx = std::cos(angles[0]), sx = std::sin(angles[0]);
  const double cy = std::cos(angles[1]), sy = std::sin(angles[1]);
  const double cz = std::cos(angles[2]), sz = std::sin(angles[2]);
  const double x[3][3] = { { 1, 0, 0 }, { 0, cx, -sx }, { 0, sx, cx } };
  const double y[3][3] = { { cy, 0, sy }, { 0, 1, 0 }, { -sy, 0, cy } };
  const double z[3][3] = { { cz, -sz, 0 }, { sz, cz, 0 }, { 0, 0, 1 } };
  double first[3][3];
  vtkMath::Multiply3x3(z, zyx ? y : x, first);
  vtkMath::Multiply3x3(first, zyx ? x : y, matrix);
}

void CheckRigidTypes(const std::string& dir)
{
  const double angles[3] = { 0.2, -0.3, 0.4 };
  for (const bool zyx : { false, true })
  {
    const std::string path = Write(dir + "/euler" + (zyx ? "-zyx" : "") + ".txt",
      Header("EulerTransform", "NoInitialTransform", "Compose", "0.2 -0.3 0.4 1.5 -2.5 0.75") +
        CentreLine() + (zyx ? "(ComputeZYX \"true\")\n" : ""));
    double matrix[3][3];
    EulerMatrix(angles, zyx, matrix);
    if (auto reader = Read({ path }))
    {
      CheckAgainst(reader->GetTransform(), Affine(matrix, Centre, Translation));
    }
  }
  // Similarity: versor (0.1, 0.2, 0.3), w = sqrt(1 - 0.14), then scale 1.3.
  const std::string similarity = Write(dir + "/similarity.txt",
    Header(
      "SimilarityTransform", "NoInitialTransform", "Compose", "0.1 0.2 0.3 1.5 -2.5 0.75 1.3") +
      CentreLine());
  const double w = std::sqrt(1.0 - 0.14);
  const double quaternion[4] = { w, 0.1, 0.2, 0.3 };
  double rotation[3][3];
  vtkMath::QuaternionToMatrix3x3(quaternion, rotation);
  for (auto& row : rotation)
  {
    for (double& value : row)
    {
      value *= 1.3;
    }
  }
  if (auto reader = Read({ similarity }))
  {
    CheckAgainst(reader->GetTransform(), Affine(rotation, Centre, Translation));
  }
}

/// A cubic elastix B-spline whose coefficients are samples of u(x) = L x,
/// on a grid rotated 90 degrees about z (GridDirection column-major): every
/// order reproduces it, so u = L x wherever the support lies on the grid.
void CheckBSpline(const std::string& dir)
{
  const double linear[3][3] = { { 0.02, 0.01, 0 }, { -0.01, 0.03, 0.02 }, { 0, 0.01, -0.04 } };
  const int size[3] = { 8, 9, 7 };
  const double spacing[3] = { 10, 12, 11 };
  const double origin[3] = { 40, -50, -30 };
  // Columns: axis 0 along +y, axis 1 along -x, axis 2 along z.
  const double columns[3][3] = { { 0, 1, 0 }, { -1, 0, 0 }, { 0, 0, 1 } };
  std::ostringstream parameters;
  parameters.precision(17);
  for (int component = 0; component < 3; ++component)
  {
    for (int k = 0; k < size[2]; ++k)
    {
      for (int j = 0; j < size[1]; ++j)
      {
        for (int i = 0; i < size[0]; ++i)
        {
          const int index[3] = { i, j, k };
          double x[3];
          for (int row = 0; row < 3; ++row)
          {
            x[row] = origin[row];
            for (int axis = 0; axis < 3; ++axis)
            {
              x[row] += columns[axis][row] * spacing[axis] * index[axis];
            }
          }
          parameters << vtkMath::Dot(linear[component], x) << " ";
        }
      }
    }
  }
  std::string text = Header("BSplineTransform", "NoInitialTransform", "Compose", parameters.str()) +
    "(GridSize 8 9 7)\n(GridIndex 0 0 0)\n(GridSpacing 10 12 11)\n(GridOrigin 40 -50 -30)\n"
    "(GridDirection 0 1 0 -1 0 0 0 0 1)\n(BSplineTransformSplineOrder 3)\n";
  vtkSmartPointer<vtkDeformationTransformReader> reader =
    Read({ Write(dir + "/bspline.txt", text) });
  if (!reader)
  {
    return;
  }
  vtkAbstractTransform* transform = reader->GetTransform();
  // Inside the valid region: grid index (3.3, 2.5, 4.1) is at origin + D S index.
  const double inside[3] = { 40 - 12 * 2.5, -50 + 10 * 3.3, -30 + 11 * 4.1 };
  double out[3];
  transform->TransformPoint(inside, out);
  for (int row = 0; row < 3; ++row)
  {
    DC_CHECK_NEAR(out[row] - inside[row], vtkMath::Dot(linear[row], inside), 1e-10);
  }
  // The fixed image's grid: Direction column-major, as elastix writes it.
  vtkImageData* grid = reader->GetReferenceGrid();
  DC_CHECK(grid && grid->GetNumberOfPoints() == 10 * 12 * 8);
  if (grid)
  {
    DC_CHECK(grid->GetDirectionMatrix()->GetElement(0, 1) == -1.0);
    DC_CHECK(grid->GetDirectionMatrix()->GetElement(1, 0) == 1.0);
    DC_CHECK(grid->GetSpacing()[1] == 1.5 && grid->GetOrigin()[2] == -9.0);
  }
  // A count the grid does not take, and a grid beyond the memory budget.
  text.replace(text.find("(GridSize 8 9 7)"), 16, "(GridSize 8 9 6)");
  CheckRefused({ Write(dir + "/bspline-count.txt", text) },
    { "bspline-count.txt",
      "has 1512 parameters; its grid of 8 x 9 x 6 nodes needs 3 x 432 = 1296" });
}

void CheckRefusals(const std::string& dir)
{
  const std::string affine = AffineParameters();
  CheckRefused({ Write(dir + "/unknown.txt",
                 Header("SplineKernelTransform", "NoInitialTransform", "Compose", "1 2 3")) },
    { "unknown.txt", "unknown transform type 'SplineKernelTransform'" });
  CheckRefused(
    { Write(dir + "/orphan.txt", Header("TranslationTransform", "gone.txt", "Compose", "1 2 3")) },
    { "orphan.txt", "its initial transform file 'gone.txt' does not exist" });
  Write(dir + "/loop-a.txt", Header("TranslationTransform", "loop-b.txt", "Compose", "1 2 3"));
  Write(dir + "/loop-b.txt", Header("TranslationTransform", "loop-a.txt", "Compose", "1 2 3"));
  CheckRefused({ dir + "/loop-a.txt" },
    { "the chain of initial transforms loops:", "loop-a.txt' -> '", "loop-b.txt' -> '" });
  CheckRefused(
    { Write(dir + "/short.txt",
      Header("AffineTransform", "NoInitialTransform", "Compose", "1 0 0 0 1 0 0 0 1 0 0") +
        CentreLine()) },
    { "short.txt", "AffineTransform has 11 parameters; it needs 12" });
  CheckRefused({ Write(dir + "/nan.txt",
                 Header("TranslationTransform", "NoInitialTransform", "Compose", "1 nan 3")) },
    { "nan.txt", "TransformParameters's value 2, 'nan', is not a finite number" });
  CheckRefused(
    { Write(dir + "/singular.txt",
      Header("AffineTransform", "NoInitialTransform", "Compose", "1 0 0 2 0 0 0 0 1 0 0 0") +
        CentreLine()) },
    { "singular.txt", "AffineTransform's matrix is singular (determinant 0)" });
  std::string huge = Header("TranslationTransform", "NoInitialTransform", "Compose", "1 2 3");
  huge.replace(huge.find("(Size 10 12 8)"), 14, "(Size 100000 100000 100000)");
  CheckRefused({ Write(dir + "/huge.txt", huge) },
    { "huge.txt", "the grid of 100000 x 100000 x 100000 points needs", "of the memory budget" });
  CheckRefused({ Write(dir + "/plane.txt",
                 "(Transform \"TranslationTransform\")\n(FixedImageDimension 2)\n"
                 "(TransformParameters 1 2)\n") },
    { "plane.txt", "FixedImageDimension is 2; DeformCast reads 3-D transforms" });
  CheckRefused({ Write(dir + "/quotes.txt", "(Transform \"Affine)\n") },
    { "quotes.txt", "line 1 has an odd number of quotes" });
  CheckRefused({ Write(dir + "/brackets.txt", "Transform \"AffineTransform\"\n") },
    { "brackets.txt", "line 1 is not between brackets" });
  CheckRefused({ Write(dir + "/twice.txt", "(Transform \"A\")\n(Transform \"B\")\n") },
    { "twice.txt", "line 2: Transform is given more than once" });
  const std::string tinyGrid = Header("BSplineTransform", "NoInitialTransform", "Compose",
                                 "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0") +
    "(GridSize 2 2 2)\n";
  CheckRefused({ Write(dir + "/tiny-grid.txt", tinyGrid) },
    { "tiny-grid.txt", "grid of 2 x 2 x 2 nodes has no inside: order 3 needs at least 4" });
  std::string fraction = tinyGrid;
  fraction.replace(fraction.find("(GridSize 2 2 2)"), 16, "(GridSize 2 2 2)\n(GridIndex 0 1.5 0)");
  CheckRefused({ Write(dir + "/grid-index.txt", fraction) },
    { "grid-index.txt", "the grid's first index along axis 1 is 1.5; it must be a whole number" });
  CheckRefused(
    { Write(dir + "/device.txt", Header("TranslationTransform", "/dev/zero", "Compose", "1 2 3")) },
    { "device.txt", "'/dev/zero' is not a regular file" });
  CheckRefused({ Write(dir + "/centreless.txt",
                 Header("EulerTransform", "NoInitialTransform", "Compose", "0 0 0 0 0 0")) },
    { "centreless.txt", "it has no CenterOfRotationPoint" });
}
}

int TestTransformReaderElastix(int argc, char* argv[])
{
  const std::string dir = OutputDirectory(argc, argv) + "/transforms-elastix";
  vtksys::SystemTools::MakeDirectory(dir);
  CheckChains(dir);
  CheckRigidTypes(dir);
  CheckBSpline(dir);
  CheckRefusals(dir);
  return deformcast_testing::Result();
}
