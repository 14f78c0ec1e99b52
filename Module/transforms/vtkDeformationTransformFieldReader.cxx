#include "vtkDeformationTransformFieldReader.h"

#include "vtkDeformationIO.h"
#include "vtkDeformationTransformReader.h"
#include "vtkDeformationTransformSampler.h"

#include "vtkAbstractTransform.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkDeformationTransformFieldReader);

//------------------------------------------------------------------------------
vtkDeformationTransformFieldReader::vtkDeformationTransformFieldReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkDeformationTransformFieldReader::~vtkDeformationTransformFieldReader()
{
  this->SetFileName(nullptr);
  this->SetReferenceFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationTransformFieldReader::GetTransform()
{
  return this->Reader ? this->Reader->GetTransform() : nullptr;
}

//------------------------------------------------------------------------------
int vtkDeformationTransformFieldReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->Reader = vtkSmartPointer<vtkDeformationTransformReader>::New();
  this->Reader->AddFileName(this->FileName ? this->FileName : "");
  this->Reader->SetNonlinearOnly(this->NonlinearOnly);
  if (!this->Reader->Update())
  {
    vtkErrorMacro(<< this->Reader->GetErrorMessage());
    this->Reader = nullptr;
    return 0;
  }
  this->Grid = nullptr;
  if (this->ReferenceFileName && this->ReferenceFileName[0])
  {
    std::string error;
    vtkSmartPointer<vtkImageData> reference =
      vtkDeformationIO::Read(this->ReferenceFileName, error);
    if (!reference)
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    this->Grid = vtkSmartPointer<vtkImageData>::New();
    this->Grid->CopyStructure(reference);
  }
  else if (vtkImageData* grid = this->Reader->GetReferenceGrid())
  {
    this->Grid = grid;
  }
  else
  {
    vtkErrorMacro("'" << this->FileName
                      << "' names no grid to sample on (linear transforms alone): set a "
                         "ReferenceFileName");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Grid->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Grid->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Grid->GetOrigin(), 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Grid->GetDirectionMatrix()->GetData(), 9);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDeformationTransformFieldReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!this->Reader || !output)
  {
    return 0;
  }
  // The piece asked for: only its points are sampled.
  vtkNew<vtkImageData> piece;
  piece->CopyStructure(this->Grid);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    piece->SetExtent(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()));
  }
  vtkNew<vtkDeformationTransformSampler> sampler;
  sampler->SetInputData(piece);
  sampler->SetTransform(this->Reader->GetTransform());
  sampler->Update();
  output->ShallowCopy(sampler->GetOutput());
  vtkNew<vtkStringArray> files;
  files->SetName(TransformFilesArrayName());
  files->InsertNextValue(this->FileName);
  vtkNew<vtkIntArray> nonlinearOnly;
  nonlinearOnly->SetName(NonlinearOnlyArrayName());
  nonlinearOnly->InsertNextValue(this->NonlinearOnly ? 1 : 0);
  output->GetFieldData()->AddArray(files);
  output->GetFieldData()->AddArray(nonlinearOnly);
  return 1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkAbstractTransform> vtkDeformationTransformFieldReader::ReadTransform(
  vtkDataObject* data, std::string& error)
{
  vtkFieldData* fields = data ? data->GetFieldData() : nullptr;
  auto* files = fields
    ? vtkStringArray::SafeDownCast(fields->GetAbstractArray(TransformFilesArrayName()))
    : nullptr;
  if (!files || files->GetNumberOfValues() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkDeformationTransformReader> reader;
  for (vtkIdType i = 0; i < files->GetNumberOfValues(); ++i)
  {
    reader->AddFileName(files->GetValue(i).c_str());
  }
  vtkDataArray* nonlinearOnly = fields->GetArray(NonlinearOnlyArrayName());
  reader->SetNonlinearOnly(nonlinearOnly && nonlinearOnly->GetTuple1(0) != 0.0);
  if (!reader->Update())
  {
    error = reader->GetErrorMessage();
    return nullptr;
  }
  return reader->GetTransform();
}

//------------------------------------------------------------------------------
void vtkDeformationTransformFieldReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent
     << "ReferenceFileName: " << (this->ReferenceFileName ? this->ReferenceFileName : "(none)")
     << "\n";
  os << indent << "NonlinearOnly: " << (this->NonlinearOnly ? "On" : "Off") << "\n";
}
