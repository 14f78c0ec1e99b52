// elastix's and transformix's transform parameter files as VTK transforms,
// read as elastix 5 reads them (its elxTransformBase, the transforms'
// ReadFromFile): the file's transform, combined with the chain of its
// InitialTransformParameterFileName by HowToCombineTransforms.
#include "DeformationTransformFiles.h"

#include "DeformationLinearTransforms.h"
#include "DeformationTransformText.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationSumTransform.h"

#include "vtkAbstractTransform.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkTransform.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace
{
using deformcast::ElastixParameterMap;
using deformcast::TransformFileContents;
using deformcast::TransformPiece;
using deformcast::TransformReadOptions;
using Parameters = std::vector<double>;

const char* const LoopProblem = "the chain of initial transforms loops:";

/// Bytes a point of a reference grid costs: the sampled displacement and
/// one measure, in float.
constexpr double ReferenceBytesPerPoint = 16.0;

/// One file's parameters, with the path its messages name.
struct ElastixFile
{
  std::string Path;
  ElastixParameterMap Map;

  const std::vector<std::string>* Find(const std::string& name) const
  {
    const auto found = this->Map.find(name);
    return found == this->Map.end() ? nullptr : &found->second;
  }

  std::string Word(const std::string& name, const std::string& fallback = "") const
  {
    const std::vector<std::string>* values = this->Find(name);
    return values ? values->front() : fallback;
  }

  /// @a name's values as finite numbers: all of them (count 0), or exactly
  /// @a count; @a fallback where the file does not give it.
  bool Numbers(const std::string& name, size_t count, const Parameters& fallback,
    Parameters& values, std::string& problem) const
  {
    const std::vector<std::string>* words = this->Find(name);
    if (!words)
    {
      values = fallback;
      if (fallback.empty() && count > 0)
      {
        problem = "it has no " + name;
        return false;
      }
      return true;
    }
    values.clear();
    for (const std::string& word : *words)
    {
      double value = 0.0;
      if (!deformcast::ParseFiniteNumber(word, value))
      {
        problem = name + "'s value " + std::to_string(values.size() + 1) + ", '" + word +
          "', is not a finite number";
        return false;
      }
      values.push_back(value);
    }
    if (count > 0 && values.size() != count)
    {
      problem = name + " has " + std::to_string(values.size()) + " values; it needs " +
        std::to_string(count);
      return false;
    }
    return true;
  }
};

/// A row-major 3 x 3 from elastix's column-major order (Direction, GridDirection).
Parameters RowMajorFromColumnMajor(const Parameters& columns)
{
  Parameters rows(9);
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      rows[3 * row + column] = columns[3 * column + row];
    }
  }
  return rows;
}

const Parameters Identity = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

/// elastix resolves a file another names as its 5.x releases do: as
/// given where it is absolute, where the naming file has no directory or
/// where it exists from the working directory; else beside the naming file.
std::string ResolveNamedFile(const std::string& name, const std::string& namingFile)
{
  const std::string directory = vtksys::SystemTools::GetFilenamePath(namingFile);
  if (vtksys::SystemTools::FileIsFullPath(name) || directory.empty() ||
    vtksys::SystemTools::FileExists(name))
  {
    return name;
  }
  return directory + "/" + name;
}

/// The transform parameters: ITKTransformParameters where given (elastix
/// prefers them), else TransformParameters, checked against NumberOfParameters.
bool TransformParameters(const ElastixFile& file, Parameters& values, std::string& problem)
{
  const bool itk = file.Find("ITKTransformParameters") != nullptr;
  if (!file.Numbers(itk ? "ITKTransformParameters" : "TransformParameters", 0, {}, values, problem))
  {
    return false;
  }
  Parameters count;
  if (!itk && file.Find("NumberOfParameters") &&
    (!file.Numbers("NumberOfParameters", 1, {}, count, problem) || count[0] != values.size()))
  {
    problem = problem.empty() ? "TransformParameters has " + std::to_string(values.size()) +
        " values where NumberOfParameters says " + file.Word("NumberOfParameters")
                              : problem;
    return false;
  }
  return true;
}

/// The fixed parameters of a linear type: its CenterOfRotationPoint (and,
/// for Euler, ComputeZYX), or ITKTransformFixedParameters where given.
bool LinearCentre(
  const ElastixFile& file, const std::string& type, Parameters& fixed, std::string& problem)
{
  if (type == "TranslationTransform")
  {
    return true;
  }
  if (file.Find("ITKTransformFixedParameters"))
  {
    return file.Numbers("ITKTransformFixedParameters", 0, {}, fixed, problem);
  }
  if (!file.Numbers("CenterOfRotationPoint", 3, {}, fixed, problem))
  {
    return false;
  }
  if (type == "EulerTransform" && file.Word("ComputeZYX", "false") == "true")
  {
    fixed.push_back(1.0);
  }
  return true;
}

TransformPiece LinearPiece(const ElastixFile& file, const std::string& type, std::string& problem)
{
  static const std::map<std::string, std::string> itkTypes = {
    { "TranslationTransform", "TranslationTransform" }, { "EulerTransform", "Euler3DTransform" },
    { "SimilarityTransform", "Similarity3DTransform" }, { "AffineTransform", "AffineTransform" }
  };
  TransformPiece piece;
  Parameters parameters, fixed;
  if (TransformParameters(file, parameters, problem) && LinearCentre(file, type, fixed, problem))
  {
    piece.Transform =
      deformcast::MakeLinearTransform(itkTypes.at(type), parameters, fixed, problem);
  }
  piece.Linear = true;
  piece.Description = "elastix " + type;
  return piece;
}

/// The B-spline grid from GridSize, GridIndex, GridSpacing, GridOrigin and
/// GridDirection (column-major), elastix's defaults where one is missing.
vtkSmartPointer<vtkImageData> BSplineGrid(
  const ElastixFile& file, const TransformReadOptions& options, std::string& problem)
{
  Parameters size, index, spacing, origin, direction;
  if (!file.Numbers("GridSize", 3, {}, size, problem) ||
    !file.Numbers("GridIndex", 3, { 0, 0, 0 }, index, problem) ||
    !file.Numbers("GridSpacing", 3, { 1, 1, 1 }, spacing, problem) ||
    !file.Numbers("GridOrigin", 3, { 0, 0, 0 }, origin, problem) ||
    !file.Numbers("GridDirection", 9, Identity, direction, problem))
  {
    return nullptr;
  }
  return deformcast::MakeImageGrid(size.data(), origin.data(), spacing.data(),
    RowMajorFromColumnMajor(direction).data(), index.data(), 24.0, options, problem);
}

TransformPiece BSplinePiece(const ElastixFile& file, const std::string& type,
  const TransformReadOptions& options, std::string& problem)
{
  Parameters order;
  if (file.Word("UseCyclicTransform", "false") == "true")
  {
    problem = "a cyclic B-spline (UseCyclicTransform \"true\") is not supported";
    return TransformPiece();
  }
  if (!file.Numbers("BSplineTransformSplineOrder", 1, { 3 }, order, problem) ||
    !(order[0] == 1 || order[0] == 2 || order[0] == 3))
  {
    problem = problem.empty() ? "BSplineTransformSplineOrder is " +
        file.Word("BSplineTransformSplineOrder") + "; elastix writes 1, 2 or 3"
                              : problem;
    return TransformPiece();
  }
  vtkSmartPointer<vtkImageData> grid = BSplineGrid(file, options, problem);
  Parameters parameters;
  if (!grid || !TransformParameters(file, parameters, problem))
  {
    return TransformPiece();
  }
  return deformcast::MakeBSplinePiece(
    grid, parameters, static_cast<int>(order[0]), false, "elastix " + type, problem);
}

/// Without UseDirectionCosines elastix sets every image's direction to the identity.
void ApplyDirectionCosines(const ElastixFile& file, vtkImageData* image)
{
  if (file.Word("UseDirectionCosines", "true") == "false")
  {
    image->SetDirectionMatrix(Identity.data());
  }
}

TransformPiece FieldPiece(const ElastixFile& file, std::string& problem)
{
  const std::string name = file.Word("DeformationFieldFileName");
  Parameters order;
  if (name.empty())
  {
    problem = "it has no DeformationFieldFileName";
    return TransformPiece();
  }
  if (!file.Numbers("DeformationFieldInterpolationOrder", 1, { 0 }, order, problem) ||
    !(order[0] == 0 || order[0] == 1))
  {
    problem = problem.empty() ? "DeformationFieldInterpolationOrder must be 0 or 1" : problem;
    return TransformPiece();
  }
  vtkSmartPointer<vtkImageData> field =
    vtkDeformationIO::Read(ResolveNamedFile(name, file.Path), problem);
  if (!field)
  {
    return TransformPiece();
  }
  ApplyDirectionCosines(file, field);
  return deformcast::MakeFieldPiece(field, order[0] == 0, "elastix DeformationFieldTransform");
}

/// The transform of the file itself, without its initial transforms.
TransformPiece OwnPiece(
  const ElastixFile& file, const TransformReadOptions& options, std::string& problem)
{
  const std::string type = file.Word("Transform");
  if (type.empty())
  {
    problem = "it has no Transform: not a transform parameter file elastix wrote";
    return TransformPiece();
  }
  if (type == "TranslationTransform" || type == "EulerTransform" || type == "SimilarityTransform" ||
    type == "AffineTransform")
  {
    return LinearPiece(file, type, problem);
  }
  if (type == "BSplineTransform" || type == "RecursiveBSplineTransform")
  {
    return BSplinePiece(file, type, options, problem);
  }
  if (type == "DeformationFieldTransform")
  {
    return FieldPiece(file, problem);
  }
  problem = "unknown transform type '" + type +
    "' (DeformCast reads elastix's TranslationTransform, EulerTransform, SimilarityTransform, "
    "AffineTransform, BSplineTransform, RecursiveBSplineTransform and DeformationFieldTransform)";
  return TransformPiece();
}

/// The fixed image's grid (Size, Index, Spacing, Origin, Direction), the
/// grid transformix samples on; null where the file gives no Size.
vtkSmartPointer<vtkImageData> FixedImageGrid(const ElastixFile& file,
  const TransformReadOptions& options, std::string& description, std::string& problem)
{
  Parameters size, index, spacing, origin, direction;
  if (!file.Find("Size"))
  {
    return nullptr;
  }
  if (!file.Numbers("Size", 3, {}, size, problem) ||
    !file.Numbers("Index", 3, { 0, 0, 0 }, index, problem) ||
    !file.Numbers("Spacing", 3, { 1, 1, 1 }, spacing, problem) ||
    !file.Numbers("Origin", 3, { 0, 0, 0 }, origin, problem) ||
    !file.Numbers("Direction", 9, Identity, direction, problem))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkImageData> grid = deformcast::MakeImageGrid(size.data(), origin.data(),
    spacing.data(), RowMajorFromColumnMajor(direction).data(), index.data(), ReferenceBytesPerPoint,
    options, problem);
  if (grid)
  {
    ApplyDirectionCosines(file, grid);
    description =
      "the fixed image grid of '" + file.Path + "' (its Size, Index, Spacing, Origin, Direction)";
  }
  return grid;
}

/// The file's parameters; false with @a problem set.
bool ReadParameters(const std::string& path, const TransformReadOptions& options, ElastixFile& file,
  std::string& problem)
{
  // An initial file may name anything: a device (/dev/zero) would be read without end.
  if (!std::filesystem::is_regular_file(path) ||
    static_cast<double>(vtksys::SystemTools::FileLength(path)) > options.MemoryBudget)
  {
    problem = "'" + path + "' is not a regular file of a size the memory budget holds";
    return false;
  }
  std::ifstream stream(path, std::ios::binary);
  const std::string text(
    (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  file.Path = path;
  if (!deformcast::ParseElastixParameters(text, file.Map, problem))
  {
    return false;
  }
  for (const char* dimension : { "FixedImageDimension", "MovingImageDimension" })
  {
    if (file.Word(dimension, "3") != "3")
    {
      problem = std::string(dimension) + " is " + file.Word(dimension) +
        "; DeformCast reads 3-D transforms";
      return false;
    }
  }
  return true;
}

/// The file of the initial transform, or empty for none.
std::string InitialFile(const ElastixFile& file)
{
  std::string name = file.Word("InitialTransformParameterFileName");
  name = name.empty() ? file.Word("InitialTransformParametersFileName") : name;
  return name == "NoInitialTransform" ? std::string() : name;
}

bool ReadChain(const std::string& path, const TransformReadOptions& options,
  std::vector<std::string>& chain, TransformFileContents& contents, std::string& problem);

/// The initial transforms of @a file into @a initial (nothing where it has none).
bool ReadInitial(const ElastixFile& file, const TransformReadOptions& options,
  std::vector<std::string>& chain, TransformFileContents& initial, std::string& problem)
{
  const std::string name = InitialFile(file);
  if (name.empty())
  {
    return true;
  }
  const std::string resolved = ResolveNamedFile(name, file.Path);
  if (!vtksys::SystemTools::FileExists(resolved, true))
  {
    problem = "its initial transform file '" + name + "' does not exist" +
      (resolved == name ? std::string() : " (looked for '" + resolved + "')");
    return false;
  }
  if (!ReadChain(resolved, options, chain, initial, problem))
  {
    // A loop names every file of it already.
    const bool loop = problem.rfind(LoopProblem, 0) == 0;
    problem = loop ? problem : "in its initial transform '" + resolved + "': " + problem;
    return false;
  }
  return true;
}

/// The file's own transform after its initial ones: composed, or added
/// (elastix takes every word but "Compose" as addition).
vtkSmartPointer<vtkAbstractTransform> Combine(
  const ElastixFile& file, const TransformFileContents& initial, const TransformPiece& own)
{
  vtkSmartPointer<vtkAbstractTransform> current = own.Dropped ? nullptr : own.Transform;
  if (!initial.Transform || !current)
  {
    return initial.Transform ? initial.Transform : current;
  }
  if (file.Word("HowToCombineTransforms", "Compose") == "Compose")
  {
    return deformcast::ComposeInPointOrder({ initial.Transform, current });
  }
  vtkNew<vtkDeformationSumTransform> sum;
  sum->AddTransform(initial.Transform);
  sum->AddTransform(current);
  return sum;
}

bool ReadChain(const std::string& path, const TransformReadOptions& options,
  std::vector<std::string>& chain, TransformFileContents& contents, std::string& problem)
{
  const std::string canonical = vtksys::SystemTools::CollapseFullPath(path);
  chain.push_back(canonical);
  if (std::find(chain.begin(), chain.end() - 1, canonical) != chain.end() - 1)
  {
    problem = LoopProblem;
    for (auto link = std::find(chain.begin(), chain.end(), canonical); link != chain.end(); ++link)
    {
      problem += (link == chain.begin() ? " '" : " -> '") + *link + "'";
    }
    return false;
  }
  ElastixFile file;
  TransformFileContents initial;
  if (!ReadParameters(path, options, file, problem) ||
    !ReadInitial(file, options, chain, initial, problem))
  {
    return false;
  }
  TransformPiece own = OwnPiece(file, options, problem);
  if (!own.Transform)
  {
    return false;
  }
  own.Dropped = own.Linear && options.NonlinearOnly;
  own.Description += " from '" + path + "'";
  contents.Transform = Combine(file, initial, own);
  contents.Pieces = initial.Pieces;
  contents.Pieces.push_back(own);
  contents.Grid = FixedImageGrid(file, options, contents.GridDescription, problem);
  if (!problem.empty())
  {
    return false;
  }
  if (!contents.Grid)
  {
    contents.Grid = initial.Grid;
    contents.GridDescription = initial.GridDescription;
  }
  if (!contents.Grid)
  {
    contents.Grid = deformcast::PieceGrid(own.Transform, contents.GridDescription);
  }
  chain.pop_back();
  return true;
}
}

namespace deformcast
{
bool ReadElastixTransformFile(const std::string& path, const TransformReadOptions& options,
  TransformFileContents& contents, std::string& problem)
{
  std::vector<std::string> chain;
  return ReadChain(path, options, chain, contents, problem);
}
}
