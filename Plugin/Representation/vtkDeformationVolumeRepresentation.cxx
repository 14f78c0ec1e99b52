#include "vtkDeformationVolumeRepresentation.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkDeformationVolumeRepresentation);

vtkDeformationVolumeRepresentation::vtkDeformationVolumeRepresentation()
{
  this->VolumeMapper = vtkSmartPointer<vtkDeformationVolumeMapper>::New();
}

vtkDeformationVolumeRepresentation::~vtkDeformationVolumeRepresentation() = default;

vtkDeformationVolumeMapper* vtkDeformationVolumeRepresentation::GetDeformationMapper()
{
  return static_cast<vtkDeformationVolumeMapper*>(this->VolumeMapper.GetPointer());
}

void vtkDeformationVolumeRepresentation::SetDeformationProperty(
  vtkDeformationVolumeProperty* property)
{
  this->GetDeformationMapper()->SetDeformationProperty(property);
  this->Modified();
}

vtkDeformationVolumeProperty* vtkDeformationVolumeRepresentation::GetDeformationProperty()
{
  return this->GetDeformationMapper()->GetDeformationProperty();
}

void vtkDeformationVolumeRepresentation::SetFieldArray(
  int, int, int, int, const char* name)
{
  const std::string chosen = name ? name : "";
  if (chosen != this->FieldArrayName)
  {
    this->FieldArrayName = chosen;
    // The field is made in RequestData.
    this->MarkModified();
  }
}

void vtkDeformationVolumeRepresentation::SetCropping(int crop)
{
  this->UserCropping = crop != 0;
  this->Superclass::SetCropping(crop);
}

int vtkDeformationVolumeRepresentation::GetFieldStencilReach()
{
  vtkDeformationVolumeProperty* property = this->GetDeformationProperty();
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetDerivativeMethod(property->GetDerivativeMethod());
  measures->SetScale(property->GetScale());
  measures->SetSigma(property->GetSigma());
  int reach[3];
  measures->GetStencilReach(reach);
  return *std::max_element(reach, reach + 3);
}

int vtkDeformationVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  // The superclass asks for no ghost levels; the field's derivatives at the
  // piece's faces need its neighbours' voxels (RequestData crops them away
  // from everything but the field).
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = inputVector[0]->GetInformationObject(i);
    if (info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
        this->GetFieldStencilReach());
    }
  }
  return 1;
}

int vtkDeformationVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Before the superclass crops the ghost layers away.
  this->HasField = false;
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (input)
  {
    this->Field->ShallowCopy(input);
    vtkPointData* pointData = this->Field->GetPointData();
    vtkDataArray* chosen = this->FieldArrayName.empty()
      ? nullptr
      : pointData->GetArray(this->FieldArrayName.c_str());
    if (chosen && chosen->GetNumberOfComponents() == 3)
    {
      pointData->SetActiveVectors(this->FieldArrayName.c_str());
    }
    else if (!this->FieldArrayName.empty())
    {
      vtkErrorMacro("The field array '" << this->FieldArrayName
                                        << "' is not a 3-component point array of the input.");
    }
    this->HasField = true;
    this->GetDeformationMapper()->SetFieldInputData(this->Field);
  }
  else
  {
    this->GetDeformationMapper()->SetFieldInputData(nullptr);
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

bool vtkDeformationVolumeRepresentation::HasScalarContext()
{
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  if (!name || !name[0])
  {
    return false;
  }
  vtkDataArray* vectors = this->HasField ? this->Field->GetPointData()->GetVectors() : nullptr;
  const char* fieldName = vectors ? vectors->GetName() : nullptr;
  return !fieldName || std::strcmp(name, fieldName) != 0;
}

int vtkDeformationVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request != vtkPVView::REQUEST_RENDER())
  {
    return this->Superclass::ProcessViewRequest(request, inInfo, outInfo);
  }
  // The superclass's render step, but port 0 gets the piece only as the
  // scalar context: without one the mapper casts through the field's box.
  if (!this->vtkVolumeRepresentation::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0;
  }
  this->GetDeformationMapper()->SetInputConnection(vtkDeformationVolumeMapper::SCALAR_PORT,
    this->HasScalarContext() ? vtkPVRenderView::GetPieceProducer(inInfo, this, 0) : nullptr);
  this->UpdateMapperParameters();
  this->OutlineMapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 1));
  return 1;
}

void vtkDeformationVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  const bool scalarContext = this->HasScalarContext();
  this->Actor->SetVisibility(this->GetVisibility() && (this->HasField || scalarContext));
  if (!scalarContext)
  {
    // The superclass selected the (absent) colour array; the rays go
    // through the mapper's proxy of the field, by its own scalars.
    this->VolumeMapper->SetScalarMode(VTK_SCALAR_MODE_DEFAULT);
    this->VolumeMapper->SelectScalarArray(static_cast<const char*>(nullptr));
  }

  // Distributed, the field keeps ghost layers its piece does not own: the
  // rays stay in the piece (DataBounds, without ghosts), which ordered
  // compositing puts in order.
  vtkImageData* piece = vtkImageData::SafeDownCast(this->Cache);
  const bool ghosted = this->HasField && piece &&
    !std::equal(piece->GetExtent(), piece->GetExtent() + 6, this->Field->GetExtent());
  if (!ghosted)
  {
    this->VolumeMapper->SetCropping(this->UserCropping);
    return;
  }
  double planes[6];
  std::copy(this->DataBounds, this->DataBounds + 6, planes);
  if (this->UserCropping)
  {
    for (int side = 0; side < 6; ++side)
    {
      const double user =
        this->CroppingOrigin[side / 2] + this->DataBounds[side] * this->CroppingScale[side / 2];
      planes[side] = side % 2 == 0 ? std::max(planes[side], user) : std::min(planes[side], user);
    }
  }
  this->VolumeMapper->SetCropping(true);
  this->VolumeMapper->SetCroppingRegionFlagsToSubVolume();
  this->VolumeMapper->SetCroppingRegionPlanes(planes);
}

void vtkDeformationVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FieldArray: " << (this->FieldArrayName.empty() ? "(default)" : this->FieldArrayName)
     << "\n";
  os << indent << "HasField: " << (this->HasField ? "yes" : "no") << "\n";
  os << indent << "UserCropping: " << (this->UserCropping ? "On" : "Off") << "\n";
  os << indent << "DeformationProperty:\n";
  this->GetDeformationMapper()->GetDeformationProperty()->PrintSelf(os, indent.GetNextIndent());
}
