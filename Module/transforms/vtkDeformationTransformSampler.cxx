#include "vtkDeformationTransformSampler.h"

#include "DeformationTransformSampling.h"

#include "vtkAbstractTransform.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>

vtkStandardNewMacro(vtkDeformationTransformSampler);

//------------------------------------------------------------------------------
vtkDeformationTransformSampler::vtkDeformationTransformSampler() = default;

//------------------------------------------------------------------------------
vtkDeformationTransformSampler::~vtkDeformationTransformSampler() = default;

//------------------------------------------------------------------------------
void vtkDeformationTransformSampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Transform: " << this->Transform.Get() << "\n";
  os << indent
     << "OutputPrecision: " << (this->OutputPrecision == DOUBLE_PRECISION ? "Double" : "Single")
     << "\n";
}

//------------------------------------------------------------------------------
void vtkDeformationTransformSampler::SetTransform(vtkAbstractTransform* transform)
{
  if (this->Transform != transform)
  {
    this->Transform = transform;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationTransformSampler::GetTransform()
{
  return this->Transform;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkDeformationTransformSampler::GetMTime()
{
  const vtkMTimeType time = this->Superclass::GetMTime();
  return this->Transform ? std::max(time, this->Transform->GetMTime()) : time;
}

//------------------------------------------------------------------------------
int vtkDeformationTransformSampler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output || !this->Transform)
  {
    vtkErrorMacro(<< (this->Transform ? "the input must be a vtkImageData"
                                      : "no transform to sample"));
    return 0;
  }
  output->CopyStructure(input);
  vtkSmartPointer<vtkDataArray> displacement = deformcast::SampleDisplacement(
    this->Transform, output, this->OutputPrecision == DOUBLE_PRECISION, this);
  if (!displacement)
  {
    vtkErrorMacro(<< "cannot allocate the displacement of " << output->GetNumberOfPoints()
                  << " points");
    return 0;
  }
  output->GetPointData()->SetVectors(displacement);
  return 1;
}
