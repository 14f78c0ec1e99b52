/**
 * @file DeformationTransformFiles.h
 * @brief What vtkDeformationTransformReader reads each format with: the
 * files' syntax (ITK's text, HDF5 and MATLAB files, elastix's parameter
 * files) into ITK's (type, parameters, fixed parameters) records or
 * elastix's parameter maps, and those into VTK transforms (private to the
 * module).
 */
#ifndef DeformationTransformFiles_h
#define DeformationTransformFiles_h

#include "vtkSmartPointer.h"

#include <map>
#include <string>
#include <vector>

class vtkAbstractTransform;
class vtkImageData;

namespace deformcast
{
/// One transform a file holds: a leaf of its chain.
struct TransformPiece
{
  vtkSmartPointer<vtkAbstractTransform> Transform;
  std::string Description; ///< e.g. "ITK BSplineTransform, 12 x 12 x 10 nodes"
  bool Linear = false;
  bool Dropped = false; ///< linear, left out by NonlinearOnly
  size_t Bytes = 0;     ///< what its evaluation holds
};

/// What one file gives.
struct TransformFileContents
{
  /// The file's whole transform; null where it is the identity (every piece dropped).
  vtkSmartPointer<vtkAbstractTransform> Transform;
  /// Its pieces, in the order a point meets them.
  std::vector<TransformPiece> Pieces;
  /// The grid the file names (elastix's fixed image, a dense field's, a
  /// B-spline's domain), geometry only; null where it names none.
  vtkSmartPointer<vtkImageData> Grid;
  std::string GridDescription;
};

/// How the readers build: what to leave out, how much memory a grid may take.
struct TransformReadOptions
{
  bool NonlinearOnly = false;
  double MemoryBudget = 0.0; ///< bytes
  std::vector<std::string>* Warnings = nullptr;
};

/// ITK's serialisation of one transform (TransformFileReader's records).
struct ItkTransformRecord
{
  std::string Type; ///< as written, e.g. "AffineTransform_double_3_3"
  std::vector<double> Parameters;
  std::vector<double> FixedParameters;
};

/// ITK's text format (.tfm, .txt: "#Insight Transform File V1.0").
bool ReadItkTextTransformFile(
  const std::string& path, std::vector<ItkTransformRecord>& records, std::string& problem);
/// ITK's HDF5 format (.h5: /TransformGroup/N/{TransformType, TransformParameters, ...});
/// @a options' memory budget bounds the parameters it declares.
bool ReadItkHdf5TransformFile(const std::string& path, const TransformReadOptions& options,
  std::vector<ItkTransformRecord>& records, std::string& problem);
/// ITK's MATLAB v4 format (.mat, as antsRegistration writes its affines).
bool ReadMatlabTransformFile(
  const std::string& path, std::vector<ItkTransformRecord>& records, std::string& problem);

/// Whether @a text starts as ITK's text transform files do.
bool LooksLikeItkTextTransform(const std::string& text);

/**
 * The chain of ITK @a records (a CompositeTransform first, then its
 * transforms in the order they were added, or a single transform), applied
 * as ITK applies it: the last added first.
 */
bool MakeItkTransformChain(const std::vector<ItkTransformRecord>& records,
  const TransformReadOptions& options, TransformFileContents& contents, std::string& problem);

/// elastix's parameter map: each name with its values, quotes removed.
using ElastixParameterMap = std::map<std::string, std::vector<std::string>>;

/// @a text parsed as elastix parses parameter files; false with @a problem set.
bool ParseElastixParameters(
  const std::string& text, ElastixParameterMap& parameters, std::string& problem);

/**
 * The transform an elastix or transformix parameter file describes, its
 * chain of initial transforms included.
 */
bool ReadElastixTransformFile(const std::string& path, const TransformReadOptions& options,
  TransformFileContents& contents, std::string& problem);

/// The transforms in the order points go through them, as one (null: none).
vtkSmartPointer<vtkAbstractTransform> ComposeInPointOrder(
  const std::vector<vtkSmartPointer<vtkAbstractTransform>>& transforms);

/**
 * A grid of @a size points (whole, positive), @a origin, @a spacing and
 * row-major @a direction, geometry only, whose first index is @a firstIndex
 * (whole, its last index within int's range too); null with @a problem set
 * where these are not a grid or where @a points times @a bytesPerPoint
 * exceeds @a options' memory budget.
 */
vtkSmartPointer<vtkImageData> MakeImageGrid(const double size[3], const double origin[3],
  const double spacing[3], const double direction[9], const double firstIndex[3],
  double bytesPerPoint, const TransformReadOptions& options, std::string& problem);

/**
 * A B-spline piece from a grid and the 3 N parameters ITK and elastix store
 * (every node's x, then y, then z); null with @a problem set where their
 * counts disagree or a value is not finite.
 */
TransformPiece MakeBSplinePiece(vtkImageData* grid, const std::vector<double>& parameters,
  int order, bool inclusiveUpperFace, const std::string& what, std::string& problem);

/**
 * The grid a piece names, geometry only: a dense field's own, a B-spline's
 * domain at a quarter of its node spacing; null for the others.
 */
vtkSmartPointer<vtkImageData> PieceGrid(vtkAbstractTransform* transform, std::string& description);

/// A dense field piece over @a field, its displacement array the active vectors.
TransformPiece MakeFieldPiece(vtkImageData* field, bool nearest, const std::string& what);

/**
 * A file's piece kept or dropped by @a options; the contents' pieces get it
 * either way, and its grid where they have none yet.
 */
void AddPiece(TransformPiece piece, const TransformReadOptions& options,
  std::vector<vtkSmartPointer<vtkAbstractTransform>>& kept, TransformFileContents& contents);
}

#endif
