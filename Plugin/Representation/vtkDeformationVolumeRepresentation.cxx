#include "vtkDeformationVolumeRepresentation.h"

#include "DeformationAxisAlignment.h"
#include "DeformationGrid.h"

#include "vtkAbstractArray.h"
#include "vtkAbstractTransform.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDeformationAnatomyFieldPair.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformFieldReader.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTrivialProducer.h"
#include "vtkVariant.h"

#include <algorithm>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkDeformationVolumeRepresentation);

namespace
{
// vtkSmartVolumeMapper's default InteractiveUpdateRate: ParaView asks 5 of
// an interactive render and 0.002 of a still one.
const double InteractiveUpdateRate = 1.0;
}

vtkDeformationVolumeRepresentation::vtkDeformationVolumeRepresentation()
{
  this->VolumeMapper = vtkSmartPointer<vtkDeformationVolumeMapper>::New();
  this->ContextScalarProducer->SetOutput(this->ContextScalar);
  this->ObserveProperty();
}

vtkDeformationVolumeRepresentation::~vtkDeformationVolumeRepresentation()
{
  if (this->ObservedProperty)
  {
    this->ObservedProperty->RemoveObserver(this->PropertyObserver);
  }
}

vtkDeformationVolumeMapper* vtkDeformationVolumeRepresentation::GetDeformationMapper()
{
  return static_cast<vtkDeformationVolumeMapper*>(this->VolumeMapper.GetPointer());
}

void vtkDeformationVolumeRepresentation::SetDeformationProperty(
  vtkDeformationVolumeProperty* property)
{
  this->GetDeformationMapper()->SetDeformationProperty(property);
  this->ObserveProperty();
  this->Modified();
}

void vtkDeformationVolumeRepresentation::ObserveProperty()
{
  vtkDeformationVolumeProperty* property = this->GetDeformationProperty();
  if (property == this->ObservedProperty)
  {
    return;
  }
  if (this->ObservedProperty)
  {
    this->ObservedProperty->RemoveObserver(this->PropertyObserver);
  }
  this->ObservedProperty = property;
  this->PropertyObserver = property->AddObserver(
    vtkCommand::ModifiedEvent, this, &vtkDeformationVolumeRepresentation::PropertyModified);
}

void vtkDeformationVolumeRepresentation::PropertyModified()
{
  // A morph or an overlay reaching beyond the granted ghost layers needs
  // the data again; the property's other changes only need a render.
  if (this->Distributed && this->GetGhostLevelsNeeded() > this->GrantedGhostLevels)
  {
    this->MarkModified();
  }
}

vtkDeformationVolumeProperty* vtkDeformationVolumeRepresentation::GetDeformationProperty()
{
  return this->GetDeformationMapper()->GetDeformationProperty();
}

void vtkDeformationVolumeRepresentation::SetFieldArray(int, int, int, int, const char* name)
{
  const std::string chosen = name ? name : "";
  if (chosen != this->FieldArrayName)
  {
    this->FieldArrayName = chosen;
    // The field is made in RequestData.
    this->MarkModified();
  }
}

const char* vtkDeformationVolumeRepresentation::GetDerivativeDescription()
{
  return this->GetDeformationMapper()->GetDerivativeDescription();
}

void vtkDeformationVolumeRepresentation::UpdateFieldTransform(vtkImageData* input)
{
  // The files and the flag, as the field data names them.
  std::string source;
  vtkFieldData* fields = input->GetFieldData();
  for (const char* name : { vtkDeformationTransformFieldReader::TransformFilesArrayName(),
         vtkDeformationTransformFieldReader::NonlinearOnlyArrayName() })
  {
    vtkAbstractArray* array = fields ? fields->GetAbstractArray(name) : nullptr;
    for (vtkIdType i = 0; array && i < array->GetNumberOfValues(); ++i)
    {
      source += array->GetVariantValue(i).ToString() + "\n";
    }
  }
  if (source != this->FieldTransformSource)
  {
    std::string error;
    this->FieldTransform = vtkDeformationTransformFieldReader::ReadTransform(input, error);
    if (!error.empty())
    {
      vtkErrorMacro("The field's transform cannot be drawn: " << error << ".");
    }
    this->FieldTransformSource = source;
  }
  this->GetDeformationMapper()->SetFieldTransform(this->FieldTransform);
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
  // ANALYTIC is the transform's own, without ghost voxels; without a
  // transform it is central differences.
  const int method = property->GetDerivativeMethod();
  measures->SetDerivativeMethod(method == vtkDeformationMeasures::ANALYTIC && !this->FieldTransform
      ? vtkDeformationMeasures::CENTRAL_DIFFERENCES
      : method);
  measures->SetScale(property->GetScale());
  measures->SetSigma(property->GetSigma());
  int reach[3];
  measures->GetStencilReach(reach);
  return *std::max_element(reach, reach + 3);
}

void vtkDeformationVolumeRepresentation::RememberGrid(vtkInformation* inInfo)
{
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    const double* spacing = inInfo->Get(vtkDataObject::SPACING());
    this->SmallestSpacing =
      std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  }
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    const int* whole = inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    this->LargestDimension =
      std::max({ whole[1] - whole[0] + 1, whole[3] - whole[2] + 1, whole[5] - whole[4] + 1, 1 });
  }
}

int vtkDeformationVolumeRepresentation::GetGhostLevelsNeeded()
{
  int levels = this->GetFieldStencilReach();
  vtkDeformationVolumeProperty* property = this->GetDeformationProperty();
  if (property->GetStaticContext() && this->HasScalarContext())
  {
    double morph = std::abs(property->GetMorph());
    if (property->GetOverlay())
    {
      morph = std::max(morph, std::abs(property->GetOverlayMorph()));
    }
    // |u| along an index axis is at most |u| / the smallest spacing, in
    // any direction matrix. The smear samples its noise, not the scalar,
    // along u, and reads u only at the sample.
    const double voxels = this->SmallestSpacing > 0.0
      ? std::ceil(morph * this->MaximumDisplacement / this->SmallestSpacing)
      : 0.0;
    levels =
      std::max(levels, static_cast<int>(std::min<double>(voxels, this->LargestDimension)) + 2);
  }
  return std::min(levels, this->LargestDimension);
}

void vtkDeformationVolumeRepresentation::ReduceOverRanks(vtkImageData* input)
{
  // With nothing on this rank, the identities of the reduction.
  double local[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, 0.0 };
  vtkDataArray* scalars =
    input && this->HasScalarContext() ? this->GetInputArrayToProcess(0, input) : nullptr;
  if (scalars && scalars->GetNumberOfTuples() > 0)
  {
    // Component 0, as VTK normalises the texel the context reads.
    double range[2];
    scalars->GetFiniteRange(range, 0);
    local[0] = -range[0];
    local[1] = range[1];
  }
  vtkDataArray* displacement =
    input && this->HasField ? deformcast::FindDisplacement(this->Field->GetPointData()) : nullptr;
  if (displacement && displacement->GetNumberOfTuples() > 0)
  {
    double magnitude[2];
    displacement->GetFiniteRange(magnitude, -1);
    local[2] = std::isfinite(magnitude[1]) ? magnitude[1] : 0.0;
  }
  double global[3] = { local[0], local[1], local[2] };
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    controller->AllReduce(local, global, 3, vtkCommunicator::MAX_OP);
  }
  if (-global[0] <= global[1])
  {
    this->ScalarContextRange[0] = -global[0];
    this->ScalarContextRange[1] = global[1];
  }
  this->MaximumDisplacement = global[2];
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
      this->RememberGrid(info);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
        this->GetGhostLevelsNeeded());
    }
  }
  return 1;
}

void vtkDeformationVolumeRepresentation::SetField(vtkImageData* field)
{
  this->HasField = field != nullptr;
  if (!field)
  {
    this->GetDeformationMapper()->SetFieldInputData(nullptr);
    this->GetDeformationMapper()->SetFieldTransform(nullptr);
    return;
  }
  this->Field->ShallowCopy(field);
  vtkPointData* pointData = this->Field->GetPointData();
  vtkDataArray* chosen =
    this->FieldArrayName.empty() ? nullptr : pointData->GetArray(this->FieldArrayName.c_str());
  if (chosen && chosen->GetNumberOfComponents() == 3)
  {
    pointData->SetActiveVectors(this->FieldArrayName.c_str());
  }
  else if (!this->FieldArrayName.empty())
  {
    vtkErrorMacro("The field array '" << this->FieldArrayName
                                      << "' is not a 3-component point array of the input.");
  }
  this->GetDeformationMapper()->SetFieldInputData(this->Field);
  this->UpdateFieldTransform(field);
}

int vtkDeformationVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkDataObject* data =
    inputVector[0]->GetNumberOfInformationObjects() == 1 ? vtkDataObject::GetData(inInfo) : nullptr;
  vtkImageData* anatomy = nullptr;
  vtkImageData* pairedField = nullptr;
  this->Paired = vtkDeformationAnatomyFieldPair::GetImages(data, anatomy, pairedField);
  this->Slab = 0;
  this->SlabCount = 1;
  this->PairDrawnHere = true;
  if (this->Paired)
  {
    return this->RequestPairData(request, inputVector, outputVector, anatomy, pairedField);
  }
  // Before the superclass crops the ghost layers away.
  vtkImageData* input = vtkImageData::SafeDownCast(data);
  if (data && !input)
  {
    vtkErrorMacro("The Deformation Volume draws an image, or the anatomy and field that "
                  "DeformCast Anatomy And Field pairs; the input is a "
                  << data->GetClassName() << ".");
  }
  this->Distributed =
    inInfo && inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
  this->ContextScalar->Initialize();
  this->SetField(input);
  if (input && this->Distributed)
  {
    this->ContextScalar->ShallowCopy(input);
    this->ContextScalar->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
    this->ContextScalar->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
    // The rays are cropped to the piece, and VTK clamps the planes to the
    // volume's box without its direction matrix: a flip (NIfTI's RAS in
    // LPS) would crop everything away, and is undone on the same points.
    deformcast::AlignFlippedAxes(this->Field);
    deformcast::AlignFlippedAxes(this->ContextScalar);
  }
  // Every rank, with data or without: the reduction is collective.
  this->ReduceOverRanks(input);

  if (inInfo)
  {
    this->RememberGrid(inInfo);
  }
  this->GrantedGhostLevels = this->Distributed
    ? inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  // Once more, asking for the reach of this data's |u|, when the request
  // fell short. The executive sets the key on each continuation, so it
  // must go when done. Both counts are the same on every rank.
  if (this->Distributed && this->GetGhostLevelsNeeded() > this->GrantedGhostLevels)
  {
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
  }
  else
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

int vtkDeformationVolumeRepresentation::RequestPairData(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, vtkImageData* anatomy,
  vtkImageData* field)
{
  // Each rank holds both images whole (vtkDeformationAnatomyFieldPair):
  // no ghost layers; rank r of N casts through slab r of the boxes' union.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  this->Distributed = false;
  this->GrantedGhostLevels = 0;
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  this->SetField(field);
  this->ContextScalar->ShallowCopy(anatomy);
  // Port 0's frame is the anatomy's (vtkDeformationRayCoverage pads it),
  // whose slab VTK crops only without a direction matrix (a flip is undone).
  const bool croppable = deformcast::AlignFlippedAxes(this->ContextScalar);
  this->ReduceOverRanks(anatomy);
  // The superclass's cache of a tree: both images, their union's bounds.
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  this->SlabCount =
    std::max(1, inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  this->Slab = inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  if (this->SlabCount > 1 && !croppable)
  {
    // A rotated anatomy: the first rank draws the whole pair, the others nothing.
    this->PairDrawnHere = this->Slab == 0;
    this->SlabCount = 1;
    this->Slab = 0;
    if (!this->PairDrawnHere)
    {
      vtkMath::UninitializeBounds(this->DataBounds);
    }
  }
  if (this->SlabCount > 1)
  {
    double* bounds = this->DataBounds;
    const double sides[3] = { bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] };
    const int axis = static_cast<int>(std::max_element(sides, sides + 3) - sides);
    const double low = bounds[2 * axis];
    bounds[2 * axis] = low + sides[axis] * this->Slab / this->SlabCount;
    bounds[2 * axis + 1] = low + sides[axis] * (this->Slab + 1) / this->SlabCount;
    this->OutlineSource->SetBounds(bounds);
    this->OutlineSource->Update();
  }
  return 1;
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
  // Distributed, the context reads the ghosted scalar (the rays stay in the
  // piece: UpdateMapperParameters) normalised to the whole volume's range.
  if (!this->vtkVolumeRepresentation::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0;
  }
  vtkDeformationVolumeMapper* mapper = this->GetDeformationMapper();
  vtkAlgorithmOutput* scalar = nullptr;
  if (this->HasScalarContext())
  {
    scalar = this->Paired || (this->Distributed && this->HasField)
      ? this->ContextScalarProducer->GetOutputPort()
      : vtkPVRenderView::GetPieceProducer(inInfo, this, 0);
  }
  mapper->SetInputConnection(vtkDeformationVolumeMapper::SCALAR_PORT, scalar);
  mapper->SetAutomaticScalarContextRange(!this->Distributed);
  mapper->SetScalarContextRange(this->ScalarContextRange);

  vtkPVView* view = vtkPVView::SafeDownCast(inInfo->Get(vtkPVView::VIEW()));
  vtkRenderWindow* window = view ? view->GetRenderWindow() : nullptr;
  this->GetDeformationProperty()->SetInteracting(inInfo->Has(vtkPVRenderView::USE_LOD()) ||
    (window && window->GetDesiredUpdateRate() >= InteractiveUpdateRate));
  this->UpdateMapperParameters();
  this->OutlineMapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 1));
  return 1;
}

void vtkDeformationVolumeRepresentation::UpdateMapperParameters()
{
  // Distributed, the field keeps ghost layers its piece does not own: the
  // rays stay in the piece (DataBounds, without ghosts), which ordered
  // compositing puts in order, and within the user's planes. Those the
  // superclass places, as its release reads CroppingOrigin and CroppingScale
  // (ParaView 5.13 changed the formula), where the mapper crops: set before
  // it runs, and the same from frame to frame.
  vtkImageData* piece = vtkImageData::SafeDownCast(this->Cache);
  const bool ghosted = this->HasField && piece &&
    !std::equal(piece->GetExtent(), piece->GetExtent() + 6, this->Field->GetExtent());
  const bool inPiece = ghosted || (this->Paired && this->SlabCount > 1);
  this->VolumeMapper->SetCropping(this->UserCropping || inPiece);
  this->Superclass::UpdateMapperParameters();
  const bool scalarContext = this->HasScalarContext();
  this->Actor->SetVisibility(
    this->GetVisibility() && this->PairDrawnHere && (this->HasField || scalarContext));
  if (!scalarContext)
  {
    // The superclass selected the (absent) colour array; the rays go
    // through the mapper's proxy of the field, by its own scalars.
    this->VolumeMapper->SetScalarMode(VTK_SCALAR_MODE_DEFAULT);
    this->VolumeMapper->SelectScalarArray(static_cast<const char*>(nullptr));
  }
  if (!inPiece)
  {
    return;
  }
  double planes[6];
  std::copy(this->DataBounds, this->DataBounds + 6, planes);
  if (this->UserCropping)
  {
    const double* user = this->VolumeMapper->GetCroppingRegionPlanes();
    for (int side = 0; side < 6; ++side)
    {
      planes[side] =
        side % 2 == 0 ? std::max(planes[side], user[side]) : std::min(planes[side], user[side]);
    }
  }
  this->VolumeMapper->SetCroppingRegionFlagsToSubVolume();
  this->VolumeMapper->SetCroppingRegionPlanes(planes);
}

void vtkDeformationVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "FieldArray: " << (this->FieldArrayName.empty() ? "(default)" : this->FieldArrayName)
     << "\n";
  os << indent << "HasField: " << (this->HasField ? "yes" : "no") << "\n";
  os << indent << "UserCropping: " << (this->UserCropping ? "On" : "Off") << "\n";
  os << indent << "CroppingRegionPlanes:";
  if (this->VolumeMapper->GetCropping())
  {
    const double* planes = this->VolumeMapper->GetCroppingRegionPlanes();
    for (int side = 0; side < 6; ++side)
    {
      os << " " << planes[side];
    }
    os << "\n";
  }
  else
  {
    os << " (none)\n";
  }
  os << indent << "Distributed: " << (this->Distributed ? "yes" : "no") << "\n";
  os << indent << "Paired: " << (this->Paired ? "yes" : "no") << "\n";
  os << indent << "Slab: " << this->Slab << " of " << this->SlabCount
     << (this->PairDrawnHere ? "" : " (drawn by the first rank)") << "\n";
  os << indent << "GrantedGhostLevels: " << this->GrantedGhostLevels << "\n";
  os << indent << "GhostLevelsNeeded: " << this->GetGhostLevelsNeeded() << "\n";
  os << indent << "ScalarContextRange: " << this->ScalarContextRange[0] << ", "
     << this->ScalarContextRange[1] << "\n";
  os << indent << "MaximumDisplacement: " << this->MaximumDisplacement << "\n";
  os << indent << "ShaderVariant: " << this->GetDeformationMapper()->GetShaderVariant().GetName()
     << "\n";
  os << indent << "DeformationProperty:\n";
  this->GetDeformationMapper()->GetDeformationProperty()->PrintSelf(os, indent.GetNextIndent());
}
