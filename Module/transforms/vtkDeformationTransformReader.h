/**
 * @class vtkDeformationTransformReader
 * @brief Reads the transforms registration tools write, one file or a
 * chain of them, into one VTK transform that maps a point of the fixed
 * (reference) image to the moving image, as the tools map it.
 *
 * Files, recognised by extension and content:
 * - elastix and transformix parameter files (.txt starting with "("):
 *   TranslationTransform, EulerTransform (ComputeZYX), SimilarityTransform,
 *   AffineTransform (CenterOfRotationPoint), BSplineTransform and
 *   RecursiveBSplineTransform (orders 1 to 3, GridSize, GridIndex,
 *   GridSpacing, GridOrigin, GridDirection) and DeformationFieldTransform
 *   (its DeformationFieldFileName), each after the chain of its
 *   InitialTransformParameterFileName (or the older
 *   InitialTransformParametersFileName; NoInitialTransform ends it),
 *   composed or added as HowToCombineTransforms says. A relative file name
 *   is resolved as elastix 5 resolves it: as given where it exists from the
 *   working directory, else beside the file that names it.
 * - ITK's text (.tfm, or .txt starting with "#Insight Transform File"),
 *   HDF5 (.h5, .hdf5) and MATLAB (.mat, as antsRegistration writes its
 *   affines) files: AffineTransform, MatrixOffsetTransformBase,
 *   Euler3DTransform, VersorTransform, VersorRigid3DTransform,
 *   Similarity3DTransform, ScaleVersor3DTransform,
 *   ScaleSkewVersor3DTransform, TranslationTransform, IdentityTransform,
 *   BSplineTransform, BSplineDeformableTransform, DisplacementFieldTransform
 *   and a CompositeTransform of them (the last added applied first), in
 *   double or float.
 * - Dense displacement fields (.nii, .nii.gz, .mhd, .mha, .vti; an ANTs
 *   1Warp.nii.gz), read as vtkDeformationIO reads them.
 *
 * Several files chain as antsApplyTransforms chains its -t list: a point
 * goes through them in the order they were added, so adding 1Warp.nii.gz
 * and then 0GenericAffine.mat gives affine(warp(x)), the displacement that
 * antsApplyTransforms -t 1Warp.nii.gz -t 0GenericAffine.mat writes. A file
 * added with @a invert (antsApplyTransforms' [file,1]) is inverted; only
 * linear transforms can be.
 *
 * Linear pieces are vtkTransform; B-splines vtkDeformationBSplineTransform;
 * dense fields vtkDeformationFieldTransform; elastix's addition
 * vtkDeformationSumTransform; compositions vtkGeneralTransform. The chain's
 * derivative is exact for linear and B-spline pieces (the chain rule
 * J = J2(T1(x)) J1(x), as VTK composes derivatives), a dense piece's that of
 * DeformCast's field path.
 *
 * NonlinearOnly leaves the linear pieces out, as if they had not been given
 * (tensor-based morphometry's det J without the affine's global scaling).
 *
 * The reference grid is the first a file names: an elastix file's fixed
 * image (Size, Index, Spacing, Origin, Direction: the grid transformix
 * samples), a dense field's grid, else a B-spline's domain at a quarter of
 * its node spacing; none where the chain is linear alone.
 *
 * Bad input (a missing or unknown file, an unknown transform type, a
 * missing initial file, a chain of initial files that loops, a parameter
 * count the type or grid does not take, a parameter that is not finite, a
 * singular linear part, a grid beyond MemoryBudget, an .h5 without ITK's
 * groups, a .mat ITK did not write) fails Update with one message that
 * names the file.
 */
#ifndef vtkDeformationTransformReader_h
#define vtkDeformationTransformReader_h

#include "DeformCastModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For the results

#include <memory> // For the pieces
#include <string> // For the file names
#include <vector> // For the file names

class vtkAbstractTransform;
class vtkImageData;
namespace deformcast
{
struct TransformPiece;
}

class DEFORMCAST_EXPORT vtkDeformationTransformReader : public vtkObject
{
public:
  static vtkDeformationTransformReader* New();
  vtkTypeMacro(vtkDeformationTransformReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The files of the chain, in the order a point goes through them.
  void AddFileName(const char* fileName, bool invert = false);
  void RemoveAllFileNames();
  int GetNumberOfFileNames() const { return static_cast<int>(this->Files.size()); }
  const char* GetFileName(int index) const;
  ///@}

  ///@{
  /// Leave the linear pieces out (default off).
  vtkSetMacro(NonlinearOnly, vtkTypeBool);
  vtkGetMacro(NonlinearOnly, vtkTypeBool);
  vtkBooleanMacro(NonlinearOnly, vtkTypeBool);
  ///@}

  ///@{
  /// The bytes a grid may take (default: the machine's physical memory).
  vtkSetMacro(MemoryBudget, double);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  /// Reads the chain; 1 on success, 0 with GetErrorMessage() set.
  int Update();

  /// "'file': problem", after a failed Update.
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

  /// The chain as one transform (the identity where every piece was left out).
  vtkAbstractTransform* GetTransform();

  ///@{
  /// The grid the files name (geometry only; null where none does), and which it is.
  vtkImageData* GetReferenceGrid();
  const char* GetReferenceGridDescription() const { return this->GridDescription.c_str(); }
  ///@}

  ///@{
  /// The chain's pieces, in the order a point meets them: what each is,
  /// whether it is linear and whether NonlinearOnly left it out.
  int GetNumberOfPieces() const;
  const char* GetPieceDescription(int piece) const;
  bool GetPieceIsLinear(int piece) const;
  bool GetPieceIsLeftOut(int piece) const;
  ///@}

  /// Bytes the chain's evaluation holds (coefficients and dense fields).
  double GetMemorySize() const;

  ///@{
  /// Assumptions the files leave open ("'file': ..." lines) of the last Update.
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  const char* GetWarning(int index) const;
  ///@}

protected:
  vtkDeformationTransformReader();
  ~vtkDeformationTransformReader() override;

private:
  vtkDeformationTransformReader(const vtkDeformationTransformReader&) = delete;
  void operator=(const vtkDeformationTransformReader&) = delete;

  /// One file into the chain; false with ErrorMessage set.
  bool ReadFile(const std::string& path, bool invert,
    std::vector<vtkSmartPointer<vtkAbstractTransform>>& chain);

  std::vector<std::pair<std::string, bool>> Files;
  vtkTypeBool NonlinearOnly = false;
  double MemoryBudget;

  std::string ErrorMessage;
  vtkSmartPointer<vtkAbstractTransform> Transform;
  vtkSmartPointer<vtkImageData> Grid;
  std::string GridDescription;
  std::vector<deformcast::TransformPiece> Pieces;
  std::vector<std::string> Warnings;
};

#endif
