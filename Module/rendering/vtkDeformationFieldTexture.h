/**
 * @class vtkDeformationFieldTexture
 * @brief The displacement field on the GPU (field_texture.glsl,
 * ray_to_field.glsl): an RGB float 3D texture of u, and the maps from the
 * ray caster's physical frame to the field's texture and index frames.
 *
 * Uploads only when the field changes or the context is new.
 */
#ifndef vtkDeformationFieldTexture_h
#define vtkDeformationFieldTexture_h

#include "vtkDeformationTexture.h" // For members
#include "vtkTimeStamp.h"          // For members

#include <string> // For errors

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class vtkDeformationFieldTexture
{
public:
  vtkDeformationFieldTexture();
  ~vtkDeformationFieldTexture();

  /// Upload @a displacement of @a field (a valid grid) if needed; false with
  /// @a error when it cannot be (too large for the GPU).
  bool Prepare(vtkOpenGLRenderWindow* window, vtkImageData* field, vtkDataArray* displacement,
    std::string& error);

  void Bind(vtkShaderProgram* program);
  void Unbind();
  void ReleaseGraphicsResources();

  /// The largest finite |u| of the uploaded field.
  /// Column-major, as dc_physicalToIndex.
  const float* GetPhysicalToIndex() const { return this->PhysicalToIndex; }
  double GetMaximumMagnitude() const { return this->MaximumMagnitude; }
  /// inverse(D diag(spacing)), column-major: physical to index derivatives.
  int GetNumberOfUploads() const { return this->Uploads; }
  /// GPU bytes the field's texture holds now, and would hold for @a field.
  vtkIdType GetTextureBytes() const { return this->Texture.GetBytes(); }
  static vtkIdType TextureBytes(vtkImageData* field);

private:
  void UpdateGeometry(vtkImageData* field);
  bool Upload(vtkOpenGLRenderWindow* window, vtkImageData* field, vtkDataArray* displacement,
    std::string& error);

  vtkDeformationTexture Texture;
  vtkTimeStamp UploadTime;
  vtkImageData* UploadedField = nullptr;
  vtkDataArray* UploadedArray = nullptr;
  float PhysicalToFieldTexture[16];
  float PhysicalToIndex[9];
  float Dimensions[3];
  double MaximumMagnitude = 0.0;
  int Uploads = 0;
};

#endif
