// ITK's transform records (from .tfm, .h5 and .mat files alike) as VTK
// transforms, chained as ITK's CompositeTransform applies them.
#include "DeformationTransformFiles.h"

#include "DeformationLinearTransforms.h"

#include "vtkAbstractTransform.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkTransform.h"

#include <regex>

namespace
{
using deformcast::ItkTransformRecord;
using deformcast::TransformPiece;
using deformcast::TransformReadOptions;

/// "AffineTransform_double_3_3" as its class, precision and dimensions; a
/// fifth number is a B-spline's order (as elastix names non-cubic ones).
struct ItkTypeName
{
  std::string Class;
  int Order = 3;
};

bool ParseTypeName(const std::string& type, ItkTypeName& name, std::string& problem)
{
  static const std::regex pattern("^([A-Za-z0-9]+)_(double|float)_([0-9]+)_([0-9]+)(_([1-3]))?$");
  // ITK's names are short; std::regex recurses once a character, so a long
  // line (a damaged file) would overflow the stack before it failed to match.
  const size_t longest = 128;
  if (type.size() > longest)
  {
    problem = "a transform type of " + std::to_string(type.size()) +
      " characters is not an ITK transform type (such as AffineTransform_double_3_3)";
    return false;
  }
  std::smatch match;
  if (!std::regex_match(type, match, pattern))
  {
    problem = "'" + type + "' is not an ITK transform type (such as AffineTransform_double_3_3)";
    return false;
  }
  if (match[3] != "3" || match[4] != "3")
  {
    // Input and output dimensions: "_3_2" is not a 3-D transform either.
    const std::string dimensions = match[3] == match[4]
      ? match[3].str() + "-D"
      : match[3].str() + "-D to " + match[4].str() + "-D";
    problem = "'" + type + "' is a " + dimensions + " transform; DeformCast reads 3-D ones";
    return false;
  }
  name.Class = match[1];
  name.Order = match[6].matched ? std::stoi(match[6]) : 3;
  return true;
}

/// A grid from ITK's fixed parameters of B-splines and displacement fields:
/// size, origin, spacing (3 each), direction (9, row-major).
vtkSmartPointer<vtkImageData> GridOfFixedParameters(const ItkTransformRecord& record,
  double bytesPerPoint, const TransformReadOptions& options, std::string& problem)
{
  const std::vector<double>& fixed = record.FixedParameters;
  if (fixed.size() != 18)
  {
    problem = record.Type + " has " + std::to_string(fixed.size()) +
      " fixed parameters; it needs 18 (the grid's size, origin, spacing and direction)";
    return nullptr;
  }
  const double firstIndex[3] = { 0, 0, 0 };
  vtkSmartPointer<vtkImageData> grid = deformcast::MakeImageGrid(fixed.data(), fixed.data() + 3,
    fixed.data() + 6, fixed.data() + 9, firstIndex, bytesPerPoint, options, problem);
  if (!grid)
  {
    problem = record.Type + ": " + problem;
  }
  return grid;
}

TransformPiece MakeDisplacementFieldPiece(
  const ItkTransformRecord& record, const TransformReadOptions& options, std::string& problem)
{
  // The budget also keeps the grid's point count (vtkIdType) from
  // overflowing, which could make it match any count of parameters.
  vtkSmartPointer<vtkImageData> field =
    GridOfFixedParameters(record, 3.0 * sizeof(double), options, problem);
  if (!field)
  {
    return TransformPiece();
  }
  const vtkIdType points = field->GetNumberOfPoints();
  if (static_cast<double>(record.Parameters.size()) != 3.0 * points)
  {
    problem = record.Type + " has " + std::to_string(record.Parameters.size()) +
      " parameters; its grid of " + std::to_string(points) + " points needs " +
      std::to_string(3 * points);
    return TransformPiece();
  }
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(points);
  std::copy(record.Parameters.begin(), record.Parameters.end(), displacement->GetPointer(0));
  field->GetPointData()->SetVectors(displacement);
  return deformcast::MakeFieldPiece(field, false, "ITK " + record.Type);
}

/// One record as a piece; problem set (and no transform) where it cannot be.
TransformPiece MakePiece(
  const ItkTransformRecord& record, const TransformReadOptions& options, std::string& problem)
{
  ItkTypeName name;
  if (!ParseTypeName(record.Type, name, problem))
  {
    return TransformPiece();
  }
  TransformPiece piece;
  if (deformcast::IsLinearTransformType(name.Class))
  {
    piece.Transform = deformcast::MakeLinearTransform(
      name.Class, record.Parameters, record.FixedParameters, problem);
    piece.Linear = true;
    piece.Description = "ITK " + record.Type;
    return piece;
  }
  if (name.Class == "BSplineTransform" || name.Class == "BSplineDeformableTransform")
  {
    vtkSmartPointer<vtkImageData> grid = GridOfFixedParameters(record, 24.0, options, problem);
    // ITK's BSplineTransform counts a point on its domain's upper face
    // inside; the older BSplineDeformableTransform does not.
    return grid ? deformcast::MakeBSplinePiece(grid, record.Parameters, name.Order,
                    name.Class == "BSplineTransform", "ITK " + record.Type, problem)
                : piece;
  }
  if (name.Class == "DisplacementFieldTransform")
  {
    return MakeDisplacementFieldPiece(record, options, problem);
  }
  problem = "unknown transform type '" + record.Type +
    "' (DeformCast reads ITK's linear types, BSplineTransform, BSplineDeformableTransform, "
    "DisplacementFieldTransform and CompositeTransform)";
  return piece;
}

bool IsComposite(const ItkTransformRecord& record)
{
  return record.Type.rfind("CompositeTransform_", 0) == 0;
}
}

namespace deformcast
{
bool MakeItkTransformChain(const std::vector<ItkTransformRecord>& records,
  const TransformReadOptions& options, TransformFileContents& contents, std::string& problem)
{
  if (records.empty())
  {
    problem = "the file holds no transform";
    return false;
  }
  const bool composite = IsComposite(records.front());
  if (!composite && records.size() > 1)
  {
    problem = "the file holds " + std::to_string(records.size()) +
      " transforms but no CompositeTransform, which would say the order they act in";
    return false;
  }
  ItkTypeName compositeName;
  if (composite && !ParseTypeName(records.front().Type, compositeName, problem))
  {
    return false;
  }
  // ITK's CompositeTransform applies the last added first: a point meets
  // the records from the last to the first.
  std::vector<vtkSmartPointer<vtkAbstractTransform>> kept;
  for (size_t index = records.size(); index-- > (composite ? 1 : 0);)
  {
    if (IsComposite(records[index]))
    {
      problem = "a CompositeTransform within a CompositeTransform is not supported";
      return false;
    }
    TransformPiece piece = MakePiece(records[index], options, problem);
    if (!piece.Transform)
    {
      if (composite)
      {
        problem = "transform " + std::to_string(index) + " of the CompositeTransform: " + problem;
      }
      return false;
    }
    AddPiece(piece, options, kept, contents);
  }
  contents.Transform = ComposeInPointOrder(kept);
  return true;
}
}
