/**
 * @class vtkDeformationAnatomyFieldPair
 * @brief The anatomy and its deformation field side by side, each on its own
 * grid, for the Deformation Volume representation to draw without a
 * resampling step.
 *
 * Port 0 takes the anatomy, an image with the scalar context as a point
 * array; port 1 the field, an image with a 3-component point array (a
 * field reader's or a transform reader's output). The output is a
 * vtkMultiBlockDataSet of two blocks, named AnatomyBlockName() and
 * FieldBlockName(), shallow copies of the inputs on their own origins,
 * spacings and direction matrices. The representation gives the anatomy to
 * the mapper's port 0 and the field to its field setter, so the rays cover
 * both boxes and each is read on its own grid, as
 * vtkDeformationVolumeMapper does with two inputs.
 *
 * Whatever piece is asked of it, the filter asks for both images whole:
 * with N ranks each rank holds both, and the representation keeps the rays
 * of rank r to slab r of the two boxes' union (vtkDeformationVolumeRepresentation),
 * which ordered compositing puts in order (a rotated anatomy is drawn
 * by the first rank alone). The field's derivatives and
 * the context's reads then need no ghost layers.
 */
#ifndef vtkDeformationAnatomyFieldPair_h
#define vtkDeformationAnatomyFieldPair_h

#include "DeformCastParaViewRepresentationModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

class vtkDataObject;
class vtkImageData;

class DEFORMCASTPARAVIEWREPRESENTATION_EXPORT vtkDeformationAnatomyFieldPair
  : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkDeformationAnatomyFieldPair* New();
  vtkTypeMacro(vtkDeformationAnatomyFieldPair, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Ports
  {
    ANATOMY_PORT = 0,
    FIELD_PORT = 1
  };

  static const char* AnatomyBlockName() { return "Anatomy"; }
  static const char* FieldBlockName() { return "Field"; }

  /**
   * The two images of a pair, or false (both null) when @a data is not a
   * multiblock of the two named image blocks.
   */
  static bool GetImages(vtkDataObject* data, vtkImageData*& anatomy, vtkImageData*& field);

protected:
  vtkDeformationAnatomyFieldPair();
  ~vtkDeformationAnatomyFieldPair() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkDeformationAnatomyFieldPair(const vtkDeformationAnatomyFieldPair&) = delete;
  void operator=(const vtkDeformationAnatomyFieldPair&) = delete;
};

#endif
