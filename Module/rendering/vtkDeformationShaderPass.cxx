#include "vtkDeformationShaderPass.h"

#include "vtkDeformationRaycasterInterface.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkObjectFactory.h"
#include "vtkProp.h"
#include "vtkSmartPointer.h"

#include <vector>

vtkStandardNewMacro(vtkDeformationShaderPass);

vtkDeformationShaderPass::vtkDeformationShaderPass()
{
  this->StageTime.Modified();
}

vtkDeformationShaderPass::~vtkDeformationShaderPass() = default;

void vtkDeformationShaderPass::SetVariant(const vtkDeformationShaderVariant& variant)
{
  if (variant != this->Variant)
  {
    this->Variant = variant;
    this->StageTime.Modified();
  }
}

void vtkDeformationShaderPass::SetUniformCallback(std::function<void(vtkShaderProgram*)> callback)
{
  this->UniformCallback = std::move(callback);
}

void vtkDeformationShaderPass::Attach(vtkProp* prop)
{
  vtkInformation* keys = prop->GetPropertyKeys();
  if (!keys)
  {
    prop->SetPropertyKeys(vtkSmartPointer<vtkInformation>::New());
    keys = prop->GetPropertyKeys();
  }
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  std::vector<vtkSmartPointer<vtkObjectBase>> others;
  for (int i = 0; i < passes->Length(keys); ++i)
  {
    others.emplace_back(passes->Get(keys, i));
  }
  passes->Clear(keys);
  passes->Append(keys, this);
  for (const auto& other : others)
  {
    passes->Append(keys, other);
  }
}

void vtkDeformationShaderPass::Detach(vtkProp* prop)
{
  vtkInformation* keys = prop->GetPropertyKeys();
  if (!keys)
  {
    return;
  }
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  passes->Remove(keys, this);
  if (passes->Length(keys) == 0)
  {
    keys->Remove(passes);
  }
}

bool vtkDeformationShaderPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  std::string error;
  if (!this->Variant.InjectInto(fragmentShader, &error))
  {
    vtkErrorMacro("Cannot inject the deformation shader: " << error);
    return false;
  }
  ++this->ShaderBuilds;
  return true;
}

bool vtkDeformationShaderPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  std::string error;
  if (!vtkDeformationRaycasterInterface::Complete(fragmentShader, &error))
  {
    vtkErrorMacro("Cannot complete the deformation shader: " << error);
    return false;
  }
  return true;
}

bool vtkDeformationShaderPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (this->UniformCallback)
  {
    this->UniformCallback(program);
  }
  return true;
}

void vtkDeformationShaderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Variant: " << this->Variant.GetName() << "\n";
  os << indent << "ShaderBuilds: " << this->ShaderBuilds << "\n";
}
