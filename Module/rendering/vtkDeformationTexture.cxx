#include "vtkDeformationTexture.h"

#include "DeformationOpenGL.h"

#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"

#include <algorithm>

vtkDeformationTexture::vtkDeformationTexture() = default;

vtkDeformationTexture::~vtkDeformationTexture()
{
  this->ReleaseGraphicsResources();
}

bool vtkDeformationTexture::CreateFinished(const std::function<bool()>& create, double& seconds)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  if (!create())
  {
    return false;
  }
  glFinish();
  timer->StopTimer();
  seconds = timer->GetElapsedTime();
  return true;
}

bool vtkDeformationTexture::IsCurrent(vtkOpenGLRenderWindow* window) const
{
  return this->Texture && this->Texture->GetContext() == window && this->Texture->GetHandle() != 0;
}

bool vtkDeformationTexture::Create(vtkOpenGLRenderWindow* window, unsigned int internalFormat,
  const int size[3], int components, const float* data, bool repeat)
{
  return this->CreateTyped(window, internalFormat, GL_FLOAT, size, components, data, repeat);
}

bool vtkDeformationTexture::CreateHalf(
  vtkOpenGLRenderWindow* window, const int size[3], int components, const std::uint16_t* data)
{
  const unsigned int formats[] = { GL_R16F, GL_RG16F, GL_RGB16F, GL_RGBA16F };
  return this->CreateTyped(
    window, formats[components - 1], GL_HALF_FLOAT, size, components, data, false);
}

namespace
{
/// The channels a texel of @a internalFormat holds: more than the data's
/// @a components where the format pads them.
int StoredChannels(unsigned int internalFormat, int components)
{
  switch (internalFormat)
  {
    case GL_RGBA32F:
    case GL_RGBA16F:
      return 4;
    default:
      return components;
  }
}
}

bool vtkDeformationTexture::CreateTyped(vtkOpenGLRenderWindow* window, unsigned int internalFormat,
  unsigned int dataType, const int size[3], int components, const void* data, bool repeat)
{
  this->ReleaseGraphicsResources();
  this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  this->Texture->SetContext(window);
  // Full float precision unless asked otherwise: growth is a difference of
  // neighbouring samples.
  this->Texture->SetInternalFormat(internalFormat);
  this->Texture->SetDataType(dataType);
  const int wrap = repeat ? vtkTextureObject::Repeat : vtkTextureObject::ClampToEdge;
  this->Texture->SetWrapS(wrap);
  this->Texture->SetWrapT(wrap);
  this->Texture->SetWrapR(wrap);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  // VTK_FLOAT picks the format (GL_RED, GL_RG, GL_RGB); the data type set
  // above says how the texels are stored in memory.
  void* texels = const_cast<void*>(data);
  // VTK's texture object does not look for GL_OUT_OF_MEMORY, after which
  // the texture is undefined: errors pending from before are not ours.
  while (glGetError() != GL_NO_ERROR)
  {
  }
  bool created = size[2] > 0
    ? this->Texture->Create3DFromRaw(size[0], size[1], size[2], components, VTK_FLOAT, texels)
    : this->Texture->Create2DFromRaw(size[0], size[1], components, VTK_FLOAT, texels);
  created = created && glGetError() != GL_OUT_OF_MEMORY;
  if (!created)
  {
    this->ReleaseGraphicsResources();
    return false;
  }
  this->Bytes = vtkIdType(size[0]) * size[1] * std::max(size[2], 1) *
    StoredChannels(internalFormat, components) * (dataType == GL_HALF_FLOAT ? 2 : 4);
  return true;
}

void vtkDeformationTexture::Bind(vtkShaderProgram* program, const char* samplerName)
{
  this->Texture->Activate();
  program->SetUniformi(samplerName, this->Texture->GetTextureUnit());
  this->Bound = true;
}

void vtkDeformationTexture::Unbind()
{
  if (this->Bound)
  {
    this->Texture->Deactivate();
    this->Bound = false;
  }
}

void vtkDeformationTexture::ReleaseGraphicsResources()
{
  // The texture releases itself in the context it was made in.
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(this->Texture->GetContext());
    this->Texture = nullptr;
  }
  this->Bound = false;
}

vtkIdType vtkDeformationTexture::GetBytes() const
{
  return this->Texture ? this->Bytes : 0;
}
