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
 * The field reaches the mapper through its field setter, never through
 * VTK's port list. Distributed, the superclass crops the ghost layers away
 * from what port 0 and ordered compositing see; the field keeps them, since
 * its derivatives at the piece's faces need its neighbour's voxels: the
 * representation asks for as many ghost levels as the mapper's derivative
 * stencil reaches (ceil(Scale) for central differences, the kernel radius
 * for Gaussian) and crops the rays to the piece.
 *
 * The deformation parameters are a vtkDeformationVolumeProperty, ParaView's
 * subproxy "DeformationVolumeProperty" (SetDeformationProperty).
 */
#ifndef vtkDeformationVolumeRepresentation_h
#define vtkDeformationVolumeRepresentation_h

#include "DeformCastParaViewRepresentationModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h" // For the field

#include <string> // For the field array

class vtkDeformationVolumeMapper;
class vtkDeformationVolumeProperty;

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

  /// The user's cropping, combined with the piece's box when distributed.
  void SetCropping(int crop);

  int ProcessViewRequest(vtkInformationRequestKey* request, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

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

  /// The input with its ghost layers and the field array active.
  vtkNew<vtkImageData> Field;
  bool HasField = false;
  std::string FieldArrayName;
  bool UserCropping = false;

  vtkDeformationVolumeRepresentation(const vtkDeformationVolumeRepresentation&) = delete;
  void operator=(const vtkDeformationVolumeRepresentation&) = delete;
};

#endif
