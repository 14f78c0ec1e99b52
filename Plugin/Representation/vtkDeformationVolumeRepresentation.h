/**
 * @class vtkDeformationVolumeRepresentation
 * @brief ParaView's "Deformation Volume": its image volume representation
 * drawn with vtkDeformationVolumeMapper, so ordered compositing, LOD and the
 * transfer-function editors keep working.
 *
 * The input image holds the displacement field (the 3-component point array
 * named with SetFieldArray, else the active vectors, else the first
 * 3-component array) and, optionally, the scalar context as another array
 * (after Resample With Dataset or Append Attributes): the colour array,
 * chosen with ColorBy, goes to the mapper's port 0. With no colour array,
 * or the field itself as colour, the field is drawn alone.
 *
 * The input may instead be vtkDeformationAnatomyFieldPair's output, the
 * anatomy and the field each on its own grid: the anatomy goes to port 0,
 * the field to the field setter, and the rays cover both boxes. Each rank
 * then holds both whole and, of N ranks, rank r casts through slab r of
 * the boxes' union along its longest side (the piece ordered compositing
 * sees), so no ghost layers are asked for. VTK's ray caster crops a volume
 * in its frame only without a direction matrix: a flip of the anatomy's or
 * a piece's axes (NIfTI's RAS in LPS) is undone on the same points
 * (DeformationAxisAlignment.h), and a rotated anatomy is drawn whole by
 * the first rank and not by the others.
 *
 * The field reaches the mapper through its field setter, never through
 * VTK's port list. Distributed, the superclass crops the ghost layers away
 * from what ordered compositing sees; the field and the scalar context keep
 * them, since the field's derivatives at the piece's faces and the
 * context's reads (the scalar's gradient, the morph's p + t u and the
 * overlay's p + t1 u) reach into the neighbours' voxels. The representation
 * asks for as many ghost levels as the farthest of those reads
 * (GetGhostLevelsNeeded), gives the mapper the ghosted scalar with the
 * whole volume's scalar range, and crops the rays to the piece.
 *
 * How far the morph reaches depends on the largest |u| of the whole
 * volume, which is known only once the data is there: RequestData reduces
 * it over the ranks (collectively, as the scalar range; every rank updates
 * its representations together) and, when the ghost levels it was given
 * fall short of what that reach needs, has the pipeline execute once more
 * with the larger request (CONTINUE_EXECUTING), so the image of that very
 * update is right. The count is the same on every rank, so every rank
 * executes the same number of times. A change of the morph or the overlay
 * that needs more than was granted marks the representation modified.
 *
 * While ParaView renders interactively (the render window's desired update
 * rate is the interactive one, as vtkSmartVolumeMapper tells them apart;
 * USE_LOD alone is set only when the data is large enough for LOD), the
 * property is Interacting, so automatic growth storage renders live.
 *
 * An input that names its transform (vtkDeformationTransformFieldReader's
 * field data) is drawn as the transform itself
 * (vtkDeformationVolumeMapper::SetFieldTransform): exactly at every sample
 * where it is a linear + B-spline chain; each rank reads the chain's files.
 *
 * The deformation parameters are a vtkDeformationVolumeProperty, ParaView's
 * subproxy "DeformationVolumeProperty" (SetDeformationProperty).
 */
#ifndef vtkDeformationVolumeRepresentation_h
#define vtkDeformationVolumeRepresentation_h

#include "DeformCastParaViewRepresentationModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h"          // For the field
#include "vtkSmartPointer.h" // For the transform
#include "vtkWeakPointer.h"  // For the observed property

#include <string> // For the field array

class vtkAbstractTransform;
class vtkDeformationVolumeMapper;
class vtkDeformationVolumeProperty;
class vtkTrivialProducer;

class DEFORMCASTPARAVIEWREPRESENTATION_EXPORT vtkDeformationVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkDeformationVolumeRepresentation* New();
  vtkTypeMacro(vtkDeformationVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The deformation parameters, shared with the mapper.
  void SetDeformationProperty(vtkDeformationVolumeProperty* property);
  vtkDeformationVolumeProperty* GetDeformationProperty();
  ///@}

  /**
   * The field's point array, as ParaView's array selection passes it
   * (index, port, connection, association, name); an empty name picks the
   * active vectors or the first 3-component array.
   */
  void SetFieldArray(int index, int port, int connection, int association, const char* name);

  /// How the last frame took the focus's derivatives (the mapper's words).
  const char* GetDerivativeDescription();

  /// The user's cropping, combined with the piece's box when distributed.
  void SetCropping(int crop);

  int ProcessViewRequest(
    vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo) override;

  /**
   * Ghost levels the mapper's reads reach from a sample in the piece: the
   * field's derivative stencil and, with the contours of a scalar context,
   * the scalar's gradient (one voxel and one more to interpolate) around
   * p + t u, t the morph or the overlay's t1, |u| at most the whole
   * volume's largest (from the last RequestData), bounded by the whole
   * extent.
   */
  int GetGhostLevelsNeeded();

  /// The ghost levels the last RequestData was given (0 when not distributed).
  int GetGrantedGhostLevels() const { return this->GrantedGhostLevels; }

protected:
  vtkDeformationVolumeRepresentation();
  ~vtkDeformationVolumeRepresentation() override;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Visible with a field even without a colour array; rays kept to the piece.
  void UpdateMapperParameters() override;

private:
  vtkDeformationVolumeMapper* GetDeformationMapper();
  /// Whether a colour array other than the field is chosen: the scalar context.
  bool HasScalarContext();
  /// Voxels the mapper's derivatives reach from a sample.
  int GetFieldStencilReach();
  /// The scalar context's range and the largest |u| over all ranks (collective).
  void ReduceOverRanks(vtkImageData* input);
  /// Watches the property for a morph that needs more ghost levels.
  void ObserveProperty();
  void PropertyModified();
  /// The input's spacing and whole extent, from its pipeline information.
  void RememberGrid(vtkInformation* inInfo);

  /// The field of @a field (null: none), its array chosen, to the mapper.
  void SetField(vtkImageData* field);
  /// RequestData for a pair: both images whole, the rays in this rank's slab.
  int RequestPairData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, vtkImageData* anatomy, vtkImageData* field);

  /// The input with its ghost layers and the field array active.
  vtkNew<vtkImageData> Field;
  /// Port 0's image when the representation holds it itself: the piece
  /// without ghost arrays (VTK would blank those voxels) when distributed,
  /// as the context reads across the piece's faces, or a pair's anatomy.
  vtkNew<vtkImageData> ContextScalar;
  vtkNew<vtkTrivialProducer> ContextScalarProducer;
  bool HasField = false;
  std::string FieldArrayName;
  /// The transform the input names, and the field data it was read from.
  vtkSmartPointer<vtkAbstractTransform> FieldTransform;
  std::string FieldTransformSource;
  /// Reads the transform @a input names when that changed, and gives it to the mapper.
  void UpdateFieldTransform(vtkImageData* input);
  bool UserCropping = false;
  bool Distributed = false;
  /// A pair's input, and this rank's slab of the boxes' union; false on
  /// the ranks that leave a pair with a direction matrix to the first.
  bool Paired = false;
  int Slab = 0;
  int SlabCount = 1;
  bool PairDrawnHere = true;
  int GrantedGhostLevels = 0;
  /// Over all ranks; when not distributed, the piece's own.
  double ScalarContextRange[2] = { 0.0, 1.0 };
  double MaximumDisplacement = 0.0;
  double SmallestSpacing = 1.0;
  int LargestDimension = 1;
  vtkWeakPointer<vtkDeformationVolumeProperty> ObservedProperty;
  unsigned long PropertyObserver = 0;

  vtkDeformationVolumeRepresentation(const vtkDeformationVolumeRepresentation&) = delete;
  void operator=(const vtkDeformationVolumeRepresentation&) = delete;
};

#endif
