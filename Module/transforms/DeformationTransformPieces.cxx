// The pieces every transform format builds alike: grids, B-splines, dense
// fields, and their composition in the order points meet them.
#include "DeformationTransformFiles.h"

#include "DeformationGrid.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationFieldTransform.h"

#include "vtkDoubleArray.h"
#include "vtkGeneralTransform.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace
{
std::string Gibibytes(double bytes)
{
  std::ostringstream text;
  text << std::setprecision(3) << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return text.str();
}

std::string Dimensions(const int size[3])
{
  return std::to_string(size[0]) + " x " + std::to_string(size[1]) + " x " +
    std::to_string(size[2]);
}
}

namespace deformcast
{
vtkSmartPointer<vtkAbstractTransform> ComposeInPointOrder(
  const std::vector<vtkSmartPointer<vtkAbstractTransform>>& transforms)
{
  if (transforms.size() <= 1)
  {
    return transforms.empty() ? nullptr : transforms.front();
  }
  auto chain = vtkSmartPointer<vtkGeneralTransform>::New();
  chain->PostMultiply(); // each one concatenated acts after those before it
  for (const auto& transform : transforms)
  {
    chain->Concatenate(transform);
  }
  return chain;
}

vtkSmartPointer<vtkImageData> MakeImageGrid(const double size[3], const double origin[3],
  const double spacing[3], const double direction[9], const double firstIndex[3],
  double bytesPerPoint, const TransformReadOptions& options, std::string& problem)
{
  int points[3], first[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(size[axis] >= 1.0 && size[axis] <= INT_MAX && std::floor(size[axis]) == size[axis]))
    {
      std::ostringstream text;
      text << "the grid's size along axis " << axis << " is " << size[axis]
           << "; it must be a whole number of points, at least 1";
      problem = text.str();
      return nullptr;
    }
    // The extent is int: its first and last index both must fit.
    if (!(firstIndex[axis] >= INT_MIN && firstIndex[axis] + size[axis] - 1.0 <= INT_MAX &&
          std::floor(firstIndex[axis]) == firstIndex[axis]))
    {
      std::ostringstream text;
      text << "the grid's first index along axis " << axis << " is " << std::setprecision(15)
           << firstIndex[axis] << "; it must be a whole number, its last index at most " << INT_MAX;
      problem = text.str();
      return nullptr;
    }
    points[axis] = static_cast<int>(size[axis]);
    first[axis] = static_cast<int>(firstIndex[axis]);
  }
  const double bytes = bytesPerPoint * points[0] * static_cast<double>(points[1]) * points[2];
  if (bytes > options.MemoryBudget)
  {
    problem = "the grid of " + Dimensions(points) + " points needs " + Gibibytes(bytes) +
      ", more than the " + Gibibytes(options.MemoryBudget) + " of the memory budget";
    return nullptr;
  }
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetExtent(first[0], first[0] + points[0] - 1, first[1], first[1] + points[1] - 1, first[2],
    first[2] + points[2] - 1);
  grid->SetOrigin(origin);
  grid->SetSpacing(spacing);
  grid->SetDirectionMatrix(direction);
  problem = DescribeGridProblem(grid);
  if (problem.empty() &&
    !std::all_of(origin, origin + 3, [](double v) { return std::isfinite(v); }))
  {
    problem = "the grid's origin is not finite";
  }
  return problem.empty() ? grid : nullptr;
}

TransformPiece MakeBSplinePiece(vtkImageData* grid, const std::vector<double>& parameters,
  int order, bool inclusiveUpperFace, const std::string& what, std::string& problem)
{
  TransformPiece piece;
  int size[3];
  grid->GetDimensions(size);
  // A point's support spans order + 1 nodes along each axis: a smaller
  // grid has no inside (ITK's mesh size is at least 1).
  if (*std::min_element(size, size + 3) < order + 1)
  {
    problem = what + "'s grid of " + Dimensions(size) + " nodes has no inside: order " +
      std::to_string(order) + " needs at least " + std::to_string(order + 1) +
      " nodes along each axis";
    return piece;
  }
  const vtkIdType nodes = grid->GetNumberOfPoints();
  if (static_cast<double>(parameters.size()) != 3.0 * nodes)
  {
    problem = what + " has " + std::to_string(parameters.size()) + " parameters; its grid of " +
      Dimensions(size) + " nodes needs 3 x " + std::to_string(nodes) + " = " +
      std::to_string(3 * nodes);
    return piece;
  }
  const auto bad =
    std::find_if(parameters.begin(), parameters.end(), [](double v) { return !std::isfinite(v); });
  if (bad != parameters.end())
  {
    std::ostringstream text;
    text << what << "'s parameter " << (bad - parameters.begin()) + 1 << " is " << *bad
         << "; it must be a finite number";
    problem = text.str();
    return piece;
  }
  vtkNew<vtkDoubleArray> coefficients;
  coefficients->SetName("Coefficients");
  coefficients->SetNumberOfComponents(3);
  coefficients->SetNumberOfTuples(nodes);
  for (vtkIdType node = 0; node < nodes; ++node)
  {
    const double value[3] = { parameters[node], parameters[nodes + node],
      parameters[2 * nodes + node] };
    coefficients->SetTypedTuple(node, value);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(grid);
  image->GetPointData()->SetVectors(coefficients);
  auto bspline = vtkSmartPointer<vtkDeformationBSplineTransform>::New();
  bspline->SetCoefficients(image);
  bspline->SetSplineOrder(order);
  bspline->SetInclusiveUpperFace(inclusiveUpperFace);
  bspline->Update();
  piece.Transform = bspline;
  piece.Description =
    what + " (order " + std::to_string(order) + ", " + Dimensions(size) + " nodes)";
  piece.Bytes = bspline->GetMemorySize();
  return piece;
}

vtkSmartPointer<vtkImageData> PieceGrid(vtkAbstractTransform* transform, std::string& description)
{
  if (auto* dense = vtkDeformationFieldTransform::SafeDownCast(transform))
  {
    auto grid = vtkSmartPointer<vtkImageData>::New();
    grid->CopyStructure(dense->GetDisplacementField());
    description = "the dense field's grid";
    return grid;
  }
  auto* bspline = vtkDeformationBSplineTransform::SafeDownCast(transform);
  vtkImageData* nodes = bspline ? bspline->GetCoefficients() : nullptr;
  if (!nodes)
  {
    return nullptr;
  }
  const int order = bspline->GetSplineOrder();
  int size[3];
  nodes->GetDimensions(size);
  const int* extent = nodes->GetExtent();
  double first[3];
  int samples[3];
  double spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    // The valid region, [(n - 1) / 2, size - 1 - (n - 1) / 2), its upper face
    // only where the transform counts it inside.
    first[axis] = extent[2 * axis] + 0.5 * (order - 1);
    samples[axis] =
      std::max(1, 4 * (size[axis] - order) + (bspline->GetInclusiveUpperFace() ? 1 : 0));
    spacing[axis] = nodes->GetSpacing()[axis] / 4.0;
  }
  double origin[3];
  nodes->TransformContinuousIndexToPhysicalPoint(first, origin);
  auto domain = vtkSmartPointer<vtkImageData>::New();
  domain->SetDimensions(samples);
  domain->SetOrigin(origin);
  domain->SetSpacing(spacing);
  domain->SetDirectionMatrix(nodes->GetDirectionMatrix());
  std::ostringstream text;
  text << "the B-spline's domain, " << Dimensions(samples) << " points " << spacing[0] << " x "
       << spacing[1] << " x " << spacing[2] << " mm apart (a quarter of its node spacing)";
  description = text.str();
  return domain;
}

TransformPiece MakeFieldPiece(vtkImageData* field, bool nearest, const std::string& what)
{
  auto transform = vtkSmartPointer<vtkDeformationFieldTransform>::New();
  transform->SetDisplacementField(field);
  transform->SetInterpolation(
    nearest ? vtkDeformationFieldTransform::NEAREST : vtkDeformationFieldTransform::LINEAR);
  transform->Update();
  int size[3];
  field->GetDimensions(size);
  TransformPiece piece;
  piece.Transform = transform;
  piece.Description =
    what + " (" + Dimensions(size) + " points, " + (nearest ? "nearest" : "trilinear") + ")";
  vtkDataArray* displacement = FindDisplacement(field->GetPointData());
  piece.Bytes = displacement ? static_cast<size_t>(displacement->GetActualMemorySize()) * 1024 : 0;
  return piece;
}

void AddPiece(TransformPiece piece, const TransformReadOptions& options,
  std::vector<vtkSmartPointer<vtkAbstractTransform>>& kept, TransformFileContents& contents)
{
  piece.Dropped = piece.Linear && options.NonlinearOnly;
  if (!piece.Dropped)
  {
    kept.push_back(piece.Transform);
  }
  if (!contents.Grid)
  {
    contents.Grid = PieceGrid(piece.Transform, contents.GridDescription);
  }
  contents.Pieces.push_back(piece);
}
}
