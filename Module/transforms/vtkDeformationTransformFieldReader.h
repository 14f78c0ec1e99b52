/**
 * @class vtkDeformationTransformFieldReader
 * @brief A transform file as a pipeline's displacement field: the chain
 * vtkDeformationTransformReader reads (elastix parameter files, ITK .tfm,
 * .txt, .h5 and .mat, a warp field), sampled on its reference grid.
 *
 * The output grid is ReferenceFileName's where one is given (its arrays
 * unread), else the grid the file names: elastix's fixed image, a dense
 * field's grid, or a B-spline's domain at a quarter of its node spacing. Its
 * point array Displacement (the active vectors) is u = T(x) - x at every
 * point. So that a renderer downstream can draw the transform itself
 * rather than its samples (vtkDeformationVolumeMapper::SetFieldTransform),
 * the output's field data names the chain: the string array
 * TransformFilesArrayName() holds the file, and
 * NonlinearOnlyArrayName() the NonlinearOnly flag; ReadTransform() reads
 * the chain back from them.
 *
 * Distributed, each piece is the update extent of the whole grid. A file
 * that cannot be read, or a chain that names no grid without a reference,
 * fails the request with an error naming the file.
 */
#ifndef vtkDeformationTransformFieldReader_h
#define vtkDeformationTransformFieldReader_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For the chain

class vtkAbstractTransform;
class vtkDataObject;
class vtkDeformationTransformReader;

class DEFORMCAST_EXPORT vtkDeformationTransformFieldReader : public vtkImageAlgorithm
{
public:
  static vtkDeformationTransformFieldReader* New();
  vtkTypeMacro(vtkDeformationTransformFieldReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The transform file (an elastix chain: its last file).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// An image whose grid to sample on (default none: the file's own).
  vtkSetStringMacro(ReferenceFileName);
  vtkGetStringMacro(ReferenceFileName);
  ///@}

  ///@{
  /// Leave the linear pieces out (default off).
  vtkSetMacro(NonlinearOnly, vtkTypeBool);
  vtkGetMacro(NonlinearOnly, vtkTypeBool);
  vtkBooleanMacro(NonlinearOnly, vtkTypeBool);
  ///@}

  /// The chain read by the last request (null before one succeeded).
  vtkAbstractTransform* GetTransform();

  ///@{
  /// The field data arrays that name the chain on the output.
  static const char* TransformFilesArrayName() { return "DeformationTransformFiles"; }
  static const char* NonlinearOnlyArrayName() { return "DeformationTransformNonlinearOnly"; }
  ///@}

  /**
   * The chain @a data's field data names (as this reader's output does),
   * read again; null where it names none or it cannot be read (@a error set).
   */
  static vtkSmartPointer<vtkAbstractTransform> ReadTransform(
    vtkDataObject* data, std::string& error);

protected:
  vtkDeformationTransformFieldReader();
  ~vtkDeformationTransformFieldReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkDeformationTransformFieldReader(const vtkDeformationTransformFieldReader&) = delete;
  void operator=(const vtkDeformationTransformFieldReader&) = delete;

  char* FileName = nullptr;
  char* ReferenceFileName = nullptr;
  vtkTypeBool NonlinearOnly = false;
  vtkSmartPointer<vtkDeformationTransformReader> Reader;
  vtkSmartPointer<vtkImageData> Grid;
};

#endif
