/**
 * @class vtkDeformationShaderPass
 * @brief The hook by which vtkDeformationVolumeMapper reaches into VTK's GPU
 * ray caster: a vtkOpenGLRenderPass placed on the volume's property keys for
 * the duration of one GPURender.
 *
 * VTK's mapper asks every such pass to edit the shader template before its
 * own substitutions (PreReplaceShaderValues: the variant's code goes in) and
 * the finished shader after them (PostReplaceShaderValues: what depends on
 * the VTK release, vtkDeformationRaycasterInterface::Complete()),
 * rebuilds when a pass's GetShaderStageMTime moves (only when the variant
 * changes), and lets each pass set uniforms on the bound program every frame,
 * the frame that rebuilds the shader included (SetShaderParameters: the
 * mapper binds its textures and uniforms there). The pass is never part of a
 * renderer's pass chain, so Render() has nothing to do.
 */
#ifndef vtkDeformationShaderPass_h
#define vtkDeformationShaderPass_h

#include "vtkDeformationShaderVariant.h" // For members
#include "vtkOpenGLRenderPass.h"

#include <functional> // For the uniform callback

class vtkProp;

class vtkDeformationShaderPass : public vtkOpenGLRenderPass
{
public:
  static vtkDeformationShaderPass* New();
  vtkTypeMacro(vtkDeformationShaderPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Select the code to inject; a different variant moves the stage time.
  void SetVariant(const vtkDeformationShaderVariant& variant);
  const vtkDeformationShaderVariant& GetVariant() const { return this->Variant; }

  /// Called with the bound program each time VTK draws the volume.
  void SetUniformCallback(std::function<void(vtkShaderProgram*)> callback);

  /// Put the pass first on @a prop's render passes (so a dual depth peeling
  /// pass stays last, where VTK looks for its draw buffers), or take it off.
  void Attach(vtkProp* prop);
  void Detach(vtkProp* prop);

  /// How many times VTK rebuilt the shader with this pass attached.
  int GetNumberOfShaderBuilds() const { return this->ShaderBuilds; }

  void Render(const vtkRenderState*) override {}
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override { return this->StageTime.GetMTime(); }

protected:
  vtkDeformationShaderPass();
  ~vtkDeformationShaderPass() override;

private:
  vtkDeformationShaderVariant Variant;
  std::function<void(vtkShaderProgram*)> UniformCallback;
  vtkTimeStamp StageTime;
  int ShaderBuilds = 0;

  vtkDeformationShaderPass(const vtkDeformationShaderPass&) = delete;
  void operator=(const vtkDeformationShaderPass&) = delete;
};

#endif
