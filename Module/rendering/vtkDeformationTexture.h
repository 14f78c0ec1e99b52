/**
 * @class vtkDeformationTexture
 * @brief One float texture of the mapper's (field, measures, opacity
 * table): linear filtering, clamped to its edge (or tiled), tied to the window it was
 * made in, bound to a sampler uniform for one draw.
 */
#ifndef vtkDeformationTexture_h
#define vtkDeformationTexture_h

#include "vtkSmartPointer.h" // For members
#include "vtkType.h"         // For vtkIdType

#include <cstdint>    // For half floats
#include <functional> // For API

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

class vtkDeformationTexture
{
public:
  vtkDeformationTexture();
  ~vtkDeformationTexture();

  /// Holds data in @a window's context.
  bool IsCurrent(vtkOpenGLRenderWindow* window) const;

  /**
   * Replace the texture with @a data: @a components floats per texel,
   * stored as @a internalFormat (GL_R32F to GL_RGBA32F); a depth of
   * 0 makes a 2D texture; @a repeat tiles it (for noise) instead of
   * clamping to its edge. False when the GPU refuses it, out of memory
   * (GL_OUT_OF_MEMORY) included.
   */
  bool Create(vtkOpenGLRenderWindow* window, unsigned int internalFormat, const int size[3],
    int components, const float* data, bool repeat = false);

  /// A 3D texture of @a components (1 to 4) half floats per texel
  /// (GL_R16F to GL_RGBA16F), rounded by the caller (DeformationHalfFloat.h):
  /// half the bytes of float to upload.
  bool CreateHalf(
    vtkOpenGLRenderWindow* window, const int size[3], int components, const std::uint16_t* data);

  /**
   * Run @a create, one of the Create calls, and wait until the GPU has it:
   * in @a seconds what the upload costs a frame, not what queueing it does.
   * What @a create returns.
   */
  static bool CreateFinished(const std::function<bool()>& create, double& seconds);

  /// Bytes the texture holds on the GPU (0 when there is none).
  vtkIdType GetBytes() const;

  /// Activate a texture unit and point @a samplerName at it.
  void Bind(vtkShaderProgram* program, const char* samplerName);
  void Unbind();
  void ReleaseGraphicsResources();

private:
  bool CreateTyped(vtkOpenGLRenderWindow* window, unsigned int internalFormat,
    unsigned int dataType, const int size[3], int components, const void* data, bool repeat);

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkIdType Bytes = 0;
  bool Bound = false;
};

#endif
