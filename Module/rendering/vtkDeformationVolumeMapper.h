/**
 * @class vtkDeformationVolumeMapper
 * @brief Direct volume rendering of a displacement field inside VTK's GPU
 * ray caster (Busking, Botha & Post, EuroVis 2009).
 *
 * Input 0 is the scalar context volume, input 1 the displacement field (a
 * vtkImageData with a 3-component point array in physical units, the active
 * vectors or the first 3-component array). Each lives on its own grid:
 * extent, spacing, origin and direction may all differ; a sample at physical
 * point x reads each volume at x. Either may be absent: a field alone renders
 * its focus without context (the rays then cover the field's grid), a scalar
 * alone renders as plain VTK. With both, the rays cover the union of the two
 * boxes (vtkDeformationRayCoverage pads the scalar where the field reaches
 * beyond it, and warns where the grids overlap only partly). The scalar is
 * then the context: contours (static context), sampled through VTK's own
 * texture at the morphed position, merged with the focus per sample by the
 * interest functions (vtkDeformationVolumeProperty). VTK's own drawing of
 * the scalar with the vtkVolume's transfer functions is one more context
 * style (ScalarTransferFunction, off by default), composited after
 * DeformCast's sample at each step.
 *
 * All deformation parameters live in one vtkDeformationVolumeProperty.
 * Everything VTK's mapper offers stays: depth compositing with opaque
 * geometry, clipping planes, cropping, jittering (UseJittering), image
 * sample distance, render-to-image. Only COMPOSITE_BLEND shows deformation.
 * The focus alone skips empty space (vtkDeformationSkipGrid), and a fold
 * behind a shell that saturates a ray still shows (fold_evidence.glsl).
 *
 * A parameter that is NaN or infinite, of the deformation property or of
 * the mapper (its own and those it inherits from VTK's ray caster), never
 * reaches the GPU: the frame draws nothing of the volume and reports an
 * error naming the parameter ("the deformation property's FoldOpacity is
 * NaN"), once per state, as for bad input.
 *
 * How the GLSL gets in: see vtkDeformationShaderPass (the hook) and
 * vtkDeformationShaderVariant (what is composed).
 */
#ifndef vtkDeformationVolumeMapper_h
#define vtkDeformationVolumeMapper_h

#include "DeformCastModule.h"            // For export macro
#include "vtkDeformationShaderVariant.h" // For API
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <memory> // For the resources
#include <string> // For errors

class vtkAbstractTransform;
class vtkDeformationVolumeProperty;
class vtkImageData;
class vtkOpenGLRenderWindow;

class DEFORMCAST_EXPORT vtkDeformationVolumeMapper : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkDeformationVolumeMapper* New();
  vtkTypeMacro(vtkDeformationVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InputPorts
  {
    SCALAR_PORT = 0,
    FIELD_PORT = 1
  };

  ///@{
  /// The two inputs; nullptr disconnects one.
  void SetInputConnection(int port, vtkAlgorithmOutput* input) override;
  void SetInputConnection(vtkAlgorithmOutput* input) override
  {
    this->SetInputConnection(SCALAR_PORT, input);
  }
  void SetScalarInputConnection(vtkAlgorithmOutput* input)
  {
    this->SetInputConnection(SCALAR_PORT, input);
  }
  void SetFieldInputConnection(vtkAlgorithmOutput* input)
  {
    this->SetInputConnection(FIELD_PORT, input);
  }
  void SetFieldInputData(vtkImageData* field);
  vtkImageData* GetFieldInput();
  ///@}

  ///@{
  /**
   * A transform to draw instead of the field on port 1, as registration
   * tools write them (vtkDeformationTransformReader's chains): null (the
   * default) draws port 1's field. The transform is sampled once onto a
   * dense field (vtkDeformationTransformSampler) for what reads u (the
   * context, |u|, the skip grid's reach): on the grid of port 1's image
   * where one is connected (its arrays unread), else on the scalar's grid,
   * else on the B-spline's domain at a quarter of its node spacing. Setting
   * one selects the property's ANALYTIC method: a linear + B-spline chain
   * (vtkDeformationBSplineChain) is then drawn exactly, its Jacobian
   * evaluated in the shader at every sample from a texture of its
   * coefficients; any other chain (a dense field, elastix's addition) has
   * its Jacobian computed exactly at the measure texture's texels instead,
   * and a warning says so once.
   */
  void SetFieldTransform(vtkAbstractTransform* transform);
  vtkAbstractTransform* GetFieldTransform();
  ///@}

  /**
   * How the last frame took the focus's derivatives, for a panel: e.g.
   * "exact: the transform's Jacobian at every sample (cubic B-spline, 64
   * node reads)" or "central differences, live".
   */
  const char* GetDerivativeDescription() const;

  ///@{
  /// The deformation parameters (one is created by default).
  void SetDeformationProperty(vtkDeformationVolumeProperty* property);
  vtkDeformationVolumeProperty* GetDeformationProperty();
  ///@}

  ///@{
  /**
   * The scalar range the context normalises s against (the s of
   * contourness, for the contours, the morph and the overlay). On (the
   * default), that is the scalar input's own range, the one VTK normalises
   * its texture by. A piece of a distributed volume turns it off and sets
   * the whole volume's range (vtkDeformationVolumeRepresentation does), so
   * that each piece draws the contours of the whole rather than of its own
   * range. A range of zero width makes s 0, as vtkDeformationContourness
   * does for a constant scalar.
   */
  vtkSetMacro(AutomaticScalarContextRange, vtkTypeBool);
  vtkGetMacro(AutomaticScalarContextRange, vtkTypeBool);
  vtkBooleanMacro(AutomaticScalarContextRange, vtkTypeBool);
  vtkSetVector2Macro(ScalarContextRange, double);
  vtkGetVector2Macro(ScalarContextRange, double);
  ///@}

  /**
   * The affine map (scale, offset) the shader applies to VTK's normalised
   * scalar to normalise it to ScalarContextRange: (1, 0) when automatic.
   * VTK normalises to the finite range of the array it uploads (component
   * 0, kept in float: vtkVolumeTexture, VTK 9.1 and 9.2), so that is the
   * range this undoes.
   */
  void GetScalarContextRenormalisation(double renormalisation[2]);

  /// The variant the last frame compiled.
  vtkDeformationShaderVariant GetShaderVariant() const;

  ///@{
  /**
   * What the mapper has done so far, for tests and tuning: shader builds
   * with the deformation code, field uploads, Gaussian measure computations,
   * scalar gradient computations, opacity table uploads, smear noise uploads.
   */
  int GetNumberOfShaderBuilds() const;
  int GetNumberOfFieldUploads() const;
  int GetNumberOfMeasureComputations() const;
  int GetNumberOfScalarGradientComputations() const;
  int GetNumberOfTableUploads() const;
  int GetNumberOfNoiseUploads() const;
  /// Uploads of a field transform's B-spline coefficients.
  int GetNumberOfCoefficientUploads() const;
  ///@}

  /**
   * The last frame's empty-space skipping grid (vtkDeformationSkipGrid):
   * its blocks, those where anything may show, and those where a fold may
   * (which a ray held past early termination still samples). All 0 when the
   * variant needs no grid.
   */
  void GetSkipGridCounts(int& blocks, int& visible, int& mayFold) const;

  ///@{
  /// Seconds the last measure texture took to compute (CPU) and to upload.
  double GetMeasureComputeSeconds() const;
  double GetMeasureUploadSeconds() const;
  ///@}

  ///@{
  /// Seconds the last scalar gradient texture took to compute and upload,
  /// and the bytes it holds on the GPU (0 while the contours read live).
  double GetScalarGradientComputeSeconds() const;
  double GetScalarGradientUploadSeconds() const;
  vtkIdType GetScalarGradientTextureBytes() const;
  ///@}

  ///@{
  /**
   * GPU memory the mapper's textures may take, in bytes. 0 (the default):
   * what the GPU reports free (NVIDIA, AMD), or no bound where it reports
   * nothing (Mesa, Intel), leaving only the driver's out-of-memory error.
   * The field's textures must fit whole, or the field is refused with an
   * error saying what it needs; the scalar volume is split into blocks
   * (VTK's partitioning, one block on the GPU at a time) to fit the rest.
   */
  vtkSetClampMacro(GPUMemoryLimit, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(GPUMemoryLimit, vtkIdType);
  ///@}

  /// The blocks the last frame split the scalar volume into, per axis.
  void GetScalarBlocks(int blocks[3]) const;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkDeformationVolumeMapper();
  ~vtkDeformationVolumeMapper() override;

  void GPURender(vtkRenderer* renderer, vtkVolume* volume) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ReportReferences(vtkGarbageCollector* collector) override;

  vtkTypeBool AutomaticScalarContextRange = true;
  double ScalarContextRange[2] = { 0.0, 1.0 };

private:
  /// The field, or nullptr with an error reported when it cannot be used.
  vtkImageData* ValidatedField();
  /// Wires the ports: the field drawn (port 1's, or the transform sampled)
  /// into the ray coverage with the scalar, or into the proxy without one.
  void ConnectInputs();
  /// Splits the field transform into an exact chain when it has changed;
  /// the B-spline's order when it is one, else 0.
  int PrepareFieldTransform();
  bool PrepareResources(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* field);
  /// The skip grid for this frame (@a exact: from the exact B-spline's bounds), and the variant.
  bool PrepareSkipGrid(vtkOpenGLRenderWindow* window, vtkImageData* field, bool exact);
  void ReportOnce(const std::string& error, vtkMTimeType fieldTime);
  /**
   * The field, or nullptr with an error reported when its textures'
   * @a needed bytes exceed @a budget (vtkDeformationGPUMemory::Unknown: no
   * bound).
   */
  vtkImageData* FieldWithin(vtkImageData* field, vtkIdType needed, vtkIdType budget);
  /**
   * VTK 9.1 uploads the scalar volume as one 3D texture and draws none of
   * it where an axis exceeds GL_MAX_3D_TEXTURE_SIZE, nor any when the GPU
   * runs out of memory: such a volume is split into as many blocks as it
   * needs for one to fit both (SetPartitions, which this overrides whenever
   * the blocks needed change). False, with an error reported, when no split
   * fits @a budget.
   */
  bool SplitScalarVolume(vtkRenderer* renderer, vtkIdType budget);
  /**
   * Whether the requested variant's scalar gradient texture is drawn: it
   * must serve the scalar (point data, one block) and fit @a budget beside
   * @a fieldBytes and VTK's whole scalar; the variant draws live otherwise
   * (TEXTURE storage with a warning). The texture's
   * bytes when it is drawn, else 0.
   */
  vtkIdType ChooseScalarGradientStorage(
    vtkRenderer* renderer, vtkIdType budget, vtkIdType fieldBytes);
  /// The array of @a scalar (null: none) that VTK's scalar mode selects,
  /// and whether it is cell data.
  vtkDataArray* DrawnScalars(vtkImageData* scalar, bool& cellScalars);

  vtkIdType GPUMemoryLimit = 0;

  struct Resources;
  std::unique_ptr<Resources> Internals;

  vtkDeformationVolumeMapper(const vtkDeformationVolumeMapper&) = delete;
  void operator=(const vtkDeformationVolumeMapper&) = delete;
};

#endif
