#include "vtkDeformationFieldReader.h"

#include "vtkDeformationIO.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkDeformationFieldReader);

//------------------------------------------------------------------------------
vtkDeformationFieldReader::vtkDeformationFieldReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkDeformationFieldReader::~vtkDeformationFieldReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkDeformationFieldReader::GetWarning(int index) const
{
  return index >= 0 && index < this->GetNumberOfWarnings() ? this->Warnings[index].c_str()
                                                           : nullptr;
}

//------------------------------------------------------------------------------
int vtkDeformationFieldReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->Warnings.clear();
  const vtkDeformationIO::VectorFrame frames[] = { vtkDeformationIO::VectorFrame::FromHeader,
    vtkDeformationIO::VectorFrame::RAS, vtkDeformationIO::VectorFrame::LPS };
  std::string error;
  this->Image = vtkDeformationIO::Read(
    this->FileName ? this->FileName : "", error, frames[this->VectorFrame], &this->Warnings);
  for (const std::string& warning : this->Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!this->Image)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Image->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Image->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Image->GetOrigin(), 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Image->GetDirectionMatrix()->GetData(), 9);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDeformationFieldReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!this->Image || !output)
  {
    return 0;
  }
  output->ShallowCopy(this->Image);
  // Distributed, each piece is its update extent of the whole image.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    output->Crop(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkDeformationFieldReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  const char* frames[] = { "FromHeader", "RAS", "LPS" };
  os << indent << "VectorFrame: " << frames[this->VectorFrame] << "\n";
  os << indent << "Warnings: " << this->Warnings.size() << "\n";
}
