/**
 * @class vtkDeformationTransferTable
 * @brief A user opacity function as a 1-row float texture
 * (transfer_table.glsl), re-uploaded only when the function or its domain
 * changes.
 */
#ifndef vtkDeformationTransferTable_h
#define vtkDeformationTransferTable_h

#include "vtkDeformationTexture.h" // For members
#include "vtkTimeStamp.h"          // For members

#include <vector> // For members

class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkShaderProgram;

class vtkDeformationTransferTable
{
public:
  vtkDeformationTransferTable();
  ~vtkDeformationTransferTable();

  /// Sample @a function over @a domain (domain[0] < domain[1]).
  void Prepare(
    vtkOpenGLRenderWindow* window, vtkPiecewiseFunction* function, const double domain[2]);
  void Bind(vtkShaderProgram* program, const char* tableName, const char* domainName);
  void Unbind();
  void ReleaseGraphicsResources();

  /// The table's largest value.
  double GetMaximum() const { return this->Maximum; }
  /// Whether the table, read as transfer_table.glsl reads it (clamped to
  /// its domain, linear between texel centres), can be non-zero anywhere on
  /// [low, high].
  bool CanBeNonZero(double low, double high) const;
  int GetNumberOfUploads() const { return this->Uploads; }

private:
  static constexpr int Width = 1024;
  vtkDeformationTexture Texture;
  std::vector<float> Values;
  vtkPiecewiseFunction* UploadedFunction = nullptr;
  vtkTimeStamp UploadTime;
  double Domain[2] = { 0.0, 1.0 };
  double Maximum = 0.0;
  int Uploads = 0;
};

#endif
