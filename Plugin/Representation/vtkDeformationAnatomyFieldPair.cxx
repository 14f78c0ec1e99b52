#include "vtkDeformationAnatomyFieldPair.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstring>

vtkStandardNewMacro(vtkDeformationAnatomyFieldPair);

namespace
{
bool HasPointArray(vtkImageData* image, bool vectors)
{
  vtkPointData* pointData = image->GetPointData();
  for (int i = 0; i < pointData->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = pointData->GetArray(i);
    if (array && (!vectors || array->GetNumberOfComponents() == 3))
    {
      return true;
    }
  }
  return false;
}

const char* BlockName(vtkMultiBlockDataSet* blocks, unsigned int block)
{
  vtkInformation* metaData =
    blocks->HasMetaData(block) ? blocks->GetMetaData(block) : nullptr;
  return metaData && metaData->Has(vtkCompositeDataSet::NAME())
    ? metaData->Get(vtkCompositeDataSet::NAME())
    : "";
}
}

vtkDeformationAnatomyFieldPair::vtkDeformationAnatomyFieldPair()
{
  this->SetNumberOfInputPorts(2);
}

int vtkDeformationAnatomyFieldPair::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

bool vtkDeformationAnatomyFieldPair::GetImages(
  vtkDataObject* data, vtkImageData*& anatomy, vtkImageData*& field)
{
  anatomy = field = nullptr;
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(data);
  if (!blocks || blocks->GetNumberOfBlocks() != 2 ||
    std::strcmp(BlockName(blocks, ANATOMY_PORT), AnatomyBlockName()) != 0 ||
    std::strcmp(BlockName(blocks, FIELD_PORT), FieldBlockName()) != 0)
  {
    return false;
  }
  anatomy = vtkImageData::SafeDownCast(blocks->GetBlock(ANATOMY_PORT));
  field = vtkImageData::SafeDownCast(blocks->GetBlock(FIELD_PORT));
  if (!anatomy || !field)
  {
    anatomy = field = nullptr;
  }
  return field != nullptr;
}

int vtkDeformationAnatomyFieldPair::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The executive copied the anatomy's extent: a multiblock has none, and
  // every piece asked of it is the whole pair.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkDeformationAnatomyFieldPair::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* inInfo = inputVector[port]->GetInformationObject(0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

int vtkDeformationAnatomyFieldPair::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* anatomy = vtkImageData::GetData(inputVector[ANATOMY_PORT], 0);
  vtkImageData* field = vtkImageData::GetData(inputVector[FIELD_PORT], 0);
  if (!anatomy || !HasPointArray(anatomy, false))
  {
    vtkErrorMacro("The Anatomy input has no point array to draw as the scalar context.");
    return 0;
  }
  if (!field || !HasPointArray(field, true))
  {
    vtkErrorMacro("The Field input has no 3-component point array: it is not a displacement "
                  "field.");
    return 0;
  }
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  output->SetNumberOfBlocks(2);
  const char* names[2] = { AnatomyBlockName(), FieldBlockName() };
  vtkImageData* images[2] = { anatomy, field };
  for (unsigned int block = 0; block < 2; ++block)
  {
    vtkNew<vtkImageData> copy;
    copy->ShallowCopy(images[block]);
    output->SetBlock(block, copy);
    output->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), names[block]);
  }
  return 1;
}

void vtkDeformationAnatomyFieldPair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blocks: " << AnatomyBlockName() << ", " << FieldBlockName() << "\n";
}
