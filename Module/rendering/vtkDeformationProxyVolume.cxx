#include "vtkDeformationProxyVolume.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkDeformationProxyVolume);

int vtkDeformationProxyVolume::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The field's extent, spacing, origin and direction pass through.
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkDeformationProxyVolume::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* field = vtkImageData::GetData(inputVector[0]);
  vtkImageData* proxy = vtkImageData::GetData(outputVector);
  proxy->SetExtent(field->GetExtent());
  proxy->SetOrigin(field->GetOrigin());
  proxy->SetSpacing(field->GetSpacing());
  proxy->SetDirectionMatrix(field->GetDirectionMatrix());
  vtkNew<vtkUnsignedCharArray> zeros;
  zeros->SetName("DeformCastProxy");
  zeros->SetNumberOfTuples(field->GetNumberOfPoints());
  zeros->FillValue(0);
  proxy->GetPointData()->SetScalars(zeros);
  return 1;
}
