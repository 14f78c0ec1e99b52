#include "vtkDeformationVolumeMapper.h"

#include "DeformationGrid.h"

#include "DeformationTransformFiles.h"

#include "vtkAbstractTransform.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationBSplineTexture.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationContextMode.h"
#include "vtkDeformationDigitalFolds.h"
#include "vtkDeformationFieldTexture.h"
#include "vtkDeformationFocusMode.h"
#include "vtkDeformationGPUMemory.h"
#include "vtkDeformationGrowthMeasure.h"
#include "vtkDeformationLighting.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationProxyVolume.h"
#include "vtkDeformationRayCoverage.h"
#include "vtkDeformationScalarGradient.h"
#include "vtkDeformationScalarVisibility.h"
#include "vtkDeformationShaderPass.h"
#include "vtkDeformationSkipGrid.h"
#include "vtkDeformationSmearMode.h"
#include "vtkDeformationStripes.h"
#include "vtkDeformationTransformSampler.h"
#include "vtkDeformationVolumeProperty.h"
#include "vtkGarbageCollector.h"
#include "vtkGeneralTransform.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTrivialProducer.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkDeformationVolumeMapper);

namespace
{
/**
 * Names the first parameter handed to Check that is NaN or infinite.
 * vtkSetClampMacro lets NaN through (every comparison with it is false) and
 * the vector setters check nothing, while one non-finite uniform can blank
 * or flood a whole frame, or keep a ray from ever ending.
 */
class NonFiniteParameterSearch
{
public:
  /// Whose parameters follow, for the message: "the mapper's ".
  void SetOwner(const std::string& owner) { this->Owner = owner; }

  void Check(const char* name, double value) { this->Check(name, &value, 1); }

  void Check(const char* name, const double* values, int count)
  {
    for (int i = 0; i < count && this->Found.empty(); ++i)
    {
      if (!std::isfinite(values[i]))
      {
        this->Found = this->Owner + name + (count > 1 ? "[" + std::to_string(i) + "]" : "") +
          " is " + (std::isnan(values[i]) ? "NaN" : "infinite");
      }
    }
  }

  /// Each node's x, y, midpoint and sharpness (a null function: the default).
  void Check(const char* name, vtkPiecewiseFunction* function)
  {
    for (int node = 0; function && node < function->GetSize() && this->Found.empty(); ++node)
    {
      double values[4];
      function->GetNodeValue(node, values);
      if (!std::all_of(values, values + 4, [](double value) { return std::isfinite(value); }))
      {
        this->Found = this->Owner + name + "'s node " + std::to_string(node) + " is not finite";
      }
    }
  }

  /// Empty when every parameter checked is finite.
  const std::string& GetFound() const { return this->Found; }

private:
  std::string Owner;
  std::string Found;
};

/**
 * The one list of the double-valued parameters of the mapper and of its
 * deformation property, by the names of their setters: a parameter added
 * to either goes here. The first one that is not finite, or empty.
 */
std::string DescribeNonFiniteParameter(
  vtkDeformationVolumeMapper* mapper, vtkDeformationVolumeProperty* property)
{
  NonFiniteParameterSearch search;
  search.SetOwner("the deformation property's ");
  search.Check("Scale", property->GetScale());
  search.Check("Sigma", property->GetSigma(), 3);
  search.Check("GrowthOpacity", property->GetGrowthOpacity());
  search.Check("MagnitudeOpacity", property->GetMagnitudeOpacity());
  search.Check("ShrinkageColor", property->GetShrinkageColor(), 3);
  search.Check("GrowthColor", property->GetGrowthColor(), 3);
  search.Check("MagnitudeColor", property->GetMagnitudeColor(), 3);
  search.Check("LimbDarkening", property->GetLimbDarkening());
  search.Check("FoldColor", property->GetFoldColor(), 3);
  search.Check("FoldOpacity", property->GetFoldOpacity());
  search.Check("ContourSharpness", property->GetContourSharpness());
  search.Check("ContourColor", property->GetContourColor(), 3);
  search.Check("ContourOpacity", property->GetContourOpacity());
  search.Check("Morph", property->GetMorph());
  search.Check("OverlayMorph", property->GetOverlayMorph());
  search.Check("OverlayColor", property->GetOverlayColor(), 3);
  search.Check("SmearLength", property->GetSmearLength());
  search.Check("SmearDensity", property->GetSmearDensity());
  search.Check("SmearColor", property->GetSmearColor(), 3);
  search.Check("SmearOpacity", property->GetSmearOpacity());
  search.Check("FocusInterest", property->GetFocusInterest(), 2);
  search.Check("StaticContextInterest", property->GetStaticContextInterest(), 2);
  search.Check("DynamicContextInterest", property->GetDynamicContextInterest(), 2);
  search.Check("DynamicContextWeight", property->GetDynamicContextWeight());
  search.Check("FocusWeight", property->GetFocusWeight());
  search.Check("StaticContextWeight", property->GetStaticContextWeight());
  search.Check("StripeWidth", property->GetStripeWidth());
  search.Check("StripeColor", property->GetStripeColor(), 3);
  search.Check("StripeMagnitudeMaximum", property->GetStripeMagnitudeMaximum());
  search.Check("Ambient", property->GetAmbient());
  search.Check("Diffuse", property->GetDiffuse());
  search.Check("Specular", property->GetSpecular());
  search.Check("SpecularPower", property->GetSpecularPower());
  search.Check("OpacityUnitDistance", property->GetOpacityUnitDistance());
  // The mapper's own, and those it inherits from VTK's ray caster, which
  // clamps them as the property does: NaN passes.
  search.SetOwner("the mapper's ");
  search.Check("ScalarContextRange", mapper->GetScalarContextRange(), 2);
  search.Check("SampleDistance", mapper->GetSampleDistance());
  search.Check("ImageSampleDistance", mapper->GetImageSampleDistance());
  search.Check("MinimumImageSampleDistance", mapper->GetMinimumImageSampleDistance());
  search.Check("MaximumImageSampleDistance", mapper->GetMaximumImageSampleDistance());
  search.Check("FinalColorWindow", mapper->GetFinalColorWindow());
  search.Check("FinalColorLevel", mapper->GetFinalColorLevel());
  search.Check("MaxMemoryFraction", mapper->GetMaxMemoryFraction());
  search.Check("MaskBlendFactor", mapper->GetMaskBlendFactor());
  search.Check("AverageIPScalarRange", mapper->GetAverageIPScalarRange(), 2);
  search.Check("CroppingRegionPlanes", mapper->GetCroppingRegionPlanes(), 6);
  return search.GetFound();
}

/// How @a variant takes the focus's derivatives, in a panel's words.
std::string DescribeDerivatives(const vtkDeformationShaderVariant& variant,
  vtkDeformationVolumeProperty* property, bool transform, int splineOrder)
{
  using FocusKind = vtkDeformationShaderVariant::FocusKind;
  std::ostringstream text;
  const int method = property->GetDerivativeMethod();
  switch (variant.Focus)
  {
    case FocusKind::Magnitude:
      text << "none: the focus is |u|";
      break;
    case FocusKind::GrowthBSpline:
      text << "exact: the transform's Jacobian at every sample (B-spline of order " << splineOrder
           << ", "
           << (variant.BSplineFiltered
                  ? std::string("24 filtered reads")
                  : std::to_string((splineOrder + 1) * (splineOrder + 1) * (splineOrder + 1)) +
                    " node reads")
           << ")";
      break;
    case FocusKind::GrowthCentralDifferences:
      text << "central differences at h = " << property->GetScale() << " voxels, live";
      break;
    case FocusKind::GrowthMeasureTexture:
      if (method == vtkDeformationMeasures::ANALYTIC && transform)
      {
        text << "exact at the measure texture's texels (the transform's Jacobian), interpolated";
      }
      else if (method == vtkDeformationMeasures::GAUSSIAN)
      {
        text << "Gaussian derivatives, sigma " << property->GetSigma()[0] << ", "
             << property->GetSigma()[1] << ", " << property->GetSigma()[2] << " voxels";
      }
      else
      {
        text << "central differences at h = " << property->GetScale() << " voxels";
      }
      text << ", "
           << (property->GetGrowthStorageInUse() ==
                    vtkDeformationVolumeProperty::GROWTH_HALF_TEXTURE
                  ? "half"
                  : "float")
           << " measure texture";
      break;
  }
  return text.str();
}
}

struct vtkDeformationVolumeMapper::Resources
{
  vtkSmartPointer<vtkDeformationVolumeProperty> Property =
    vtkSmartPointer<vtkDeformationVolumeProperty>::New();
  vtkNew<vtkDeformationShaderPass> Pass;
  // Reported to the garbage collector (ReportReferences): each is in a loop
  // with this mapper through port 0, which only the collector can break.
  vtkSmartPointer<vtkDeformationProxyVolume> Proxy =
    vtkSmartPointer<vtkDeformationProxyVolume>::New();
  vtkSmartPointer<vtkDeformationRayCoverage> Coverage =
    vtkSmartPointer<vtkDeformationRayCoverage>::New();
  bool ScalarConnected = false;
  /// What the ports were given; port 1 draws FieldInput, or the transform.
  vtkSmartPointer<vtkAlgorithmOutput> ScalarInput;
  vtkSmartPointer<vtkAlgorithmOutput> FieldInput;
  vtkSmartPointer<vtkAbstractTransform> FieldTransform;
  vtkNew<vtkDeformationTransformSampler> Sampler;
  /// The B-spline's domain, where neither port gives a grid.
  vtkNew<vtkTrivialProducer> Domain;
  vtkSmartPointer<vtkImageData> DomainGrid;
  vtkNew<vtkDeformationBSplineChain> Chain;
  vtkMTimeType ChainTime = 0;
  bool ChainExact = false;
  vtkDeformationBSplineTexture BSpline;
  /// GetDerivativeDescription()'s words for the last frame.
  std::string DerivativeDescription;
  vtkDeformationFieldTexture Field;
  vtkDeformationGrowthMeasure Growth;
  vtkDeformationDigitalFolds DigitalFolds;
  vtkDeformationFocusMode Focus;
  vtkDeformationContextMode Context;
  vtkDeformationSmearMode Smear;
  vtkDeformationLighting Lighting;
  vtkDeformationSkipGrid Skip;
  vtkDeformationScalarVisibility ScalarVisibility;
  vtkDeformationScalarGradient ScalarGradient;
  /// Why the scalar gradient's texture last could not serve (warned once).
  std::string ScalarGradientWarning;
  /// What the property asks for this frame; the pass draws it, less the
  /// fold code where the skip grid proves that no block may fold.
  vtkDeformationShaderVariant Requested;
  /// The camera's projection this frame: the view direction follows it.
  bool ParallelProjection = false;
  /// Checked in Render(), drawn in GPURender().
  vtkImageData* FrameField = nullptr;
  vtkDataArray* FrameDisplacement = nullptr;
  /// The last error, reported once per field state rather than per frame.
  std::string ReportedError;
  vtkMTimeType ReportedErrorTime = 0;
  vtkWeakPointer<vtkRenderWindow> LastWindow;
  /// The blocks the scalar volume is split into (SplitScalarVolume), and
  /// the bytes one of them holds on the GPU.
  std::array<unsigned short, 3> Partitions = { 1, 1, 1 };
  vtkIdType ScalarBlockBytes = 0;

  void Bind(vtkShaderProgram* program)
  {
    const vtkDeformationShaderVariant& variant = this->Pass->GetVariant();
    this->Field.Bind(program);
    if (variant.Focus == vtkDeformationShaderVariant::FocusKind::GrowthBSpline)
    {
      this->BSpline.Bind(program);
    }
    this->Growth.Bind(program, variant, this->Property);
    this->DigitalFolds.Bind(program, variant);
    this->Focus.Bind(program, variant, this->Property);
    this->Context.Bind(program, variant, this->Property);
    this->Smear.Bind(program, variant, this->Property);
    vtkDeformationStripes::Bind(
      program, variant, this->Property, this->Field.GetMaximumMagnitude());
    this->Lighting.Bind(program, variant, this->Property);
    program->SetUniformi("dc_parallelProjection", this->ParallelProjection ? 1 : 0);
    this->Skip.Bind(program, variant);
    this->ScalarGradient.Bind(program, variant);
  }

  void Unbind()
  {
    this->Field.Unbind();
    this->BSpline.Unbind();
    this->Growth.Unbind();
    this->DigitalFolds.Unbind();
    this->Focus.Unbind();
    this->Context.Unbind();
    this->Smear.Unbind();
    this->Skip.Unbind();
    this->ScalarGradient.Unbind();
  }
};

vtkDeformationVolumeMapper::vtkDeformationVolumeMapper()
  : Internals(new Resources)
{
  Resources* internals = this->Internals.get();
  this->Internals->Pass->SetUniformCallback(
    [internals](vtkShaderProgram* program) { internals->Bind(program); });
}

vtkDeformationVolumeMapper::~vtkDeformationVolumeMapper() = default;

void vtkDeformationVolumeMapper::ReportReferences(vtkGarbageCollector* collector)
{
  this->Superclass::ReportReferences(collector);
  vtkGarbageCollectorReport(collector, this->Internals->Proxy, "Proxy");
  vtkGarbageCollectorReport(collector, this->Internals->Coverage, "Coverage");
}

int vtkDeformationVolumeMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == SCALAR_PORT || port == FIELD_PORT)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkDeformationVolumeMapper::SetInputConnection(int port, vtkAlgorithmOutput* input)
{
  if (port == FIELD_PORT)
  {
    this->Internals->FieldInput = input;
  }
  else if (port == SCALAR_PORT)
  {
    this->Internals->ScalarInput = input;
  }
  else
  {
    vtkErrorMacro("Input port " << port << " does not exist: 0 is the scalar volume, 1 the field.");
    return;
  }
  this->ConnectInputs();
}

void vtkDeformationVolumeMapper::ConnectInputs()
{
  Resources& internals = *this->Internals;
  vtkAlgorithmOutput* field = internals.FieldInput;
  if (internals.FieldTransform)
  {
    vtkAlgorithmOutput* grid = internals.FieldInput ? internals.FieldInput.Get()
      : internals.ScalarInput                       ? internals.ScalarInput.Get()
      : internals.DomainGrid                        ? internals.Domain->GetOutputPort()
                                                    : nullptr;
    internals.Sampler->SetInputConnection(grid);
    field = grid ? internals.Sampler->GetOutputPort() : nullptr;
  }
  // Not through the superclass: it would make the field a second volume
  // for VTK to upload and shade.
  this->vtkAlgorithm::SetInputConnection(FIELD_PORT, field);
  internals.ScalarConnected = internals.ScalarInput != nullptr;
  if (internals.ScalarConnected)
  {
    // The rays cover the union of both boxes (vtkDeformationRayCoverage).
    internals.Proxy->SetInputConnection(nullptr);
    internals.Coverage->SetInputConnection(0, internals.ScalarInput);
    internals.Coverage->SetInputConnection(1, field);
    this->Superclass::SetInputConnection(SCALAR_PORT, internals.Coverage->GetOutputPort());
  }
  else
  {
    // VTK casts rays through whatever is on port 0; without a scalar
    // volume, that is a proxy spanning the field's grid.
    internals.Coverage->RemoveAllInputConnections(0);
    internals.Coverage->RemoveAllInputConnections(1);
    internals.Proxy->SetInputConnection(field);
    this->Superclass::SetInputConnection(
      SCALAR_PORT, field ? internals.Proxy->GetOutputPort() : nullptr);
  }
}

namespace
{
/// The grid the first piece of @a transform that names one names (a
/// B-spline's domain, a dense field's grid), or null.
vtkSmartPointer<vtkImageData> TransformGrid(vtkAbstractTransform* transform)
{
  if (auto* general = vtkGeneralTransform::SafeDownCast(transform))
  {
    for (int i = 0; i < general->GetNumberOfConcatenatedTransforms(); ++i)
    {
      if (vtkSmartPointer<vtkImageData> grid = TransformGrid(general->GetConcatenatedTransform(i)))
      {
        return grid;
      }
    }
    return nullptr;
  }
  std::string description;
  return deformcast::PieceGrid(transform, description);
}
}

void vtkDeformationVolumeMapper::SetFieldTransform(vtkAbstractTransform* transform)
{
  Resources& internals = *this->Internals;
  if (transform == internals.FieldTransform)
  {
    return;
  }
  internals.FieldTransform = transform;
  internals.Sampler->SetTransform(transform);
  internals.ChainTime = 0;
  internals.DomainGrid = transform ? TransformGrid(transform) : nullptr;
  if (internals.DomainGrid)
  {
    internals.Domain->SetOutput(internals.DomainGrid);
  }
  if (transform)
  {
    internals.Property->SetDerivativeMethod(vtkDeformationMeasures::ANALYTIC);
  }
  this->ConnectInputs();
  this->Modified();
}

vtkAbstractTransform* vtkDeformationVolumeMapper::GetFieldTransform()
{
  return this->Internals->FieldTransform;
}

int vtkDeformationVolumeMapper::PrepareFieldTransform()
{
  Resources& internals = *this->Internals;
  vtkAbstractTransform* transform = internals.FieldTransform;
  internals.Growth.SetTransform(transform);
  if (!transform)
  {
    internals.ChainExact = false;
    return 0;
  }
  if (transform->GetMTime() > internals.ChainTime)
  {
    internals.ChainExact = internals.Chain->SetTransform(transform);
    internals.ChainTime = transform->GetMTime();
    if (!internals.ChainExact)
    {
      vtkWarningMacro("The field transform is not drawn exactly at every sample: "
        << internals.Chain->GetReason()
        << ". It is sampled once onto a dense field, its Jacobian computed exactly at the "
           "measure texture's texels.");
    }
  }
  return internals.ChainExact ? internals.Chain->GetBSpline()->GetSplineOrder() : 0;
}

void vtkDeformationVolumeMapper::SetFieldInputData(vtkImageData* field)
{
  this->SetInputDataInternal(FIELD_PORT, field);
}

vtkImageData* vtkDeformationVolumeMapper::GetFieldInput()
{
  return this->GetNumberOfInputConnections(FIELD_PORT) > 0
    ? vtkImageData::SafeDownCast(this->GetInputDataObject(FIELD_PORT, 0))
    : nullptr;
}

void vtkDeformationVolumeMapper::SetDeformationProperty(vtkDeformationVolumeProperty* property)
{
  if (property && property != this->Internals->Property)
  {
    this->Internals->Property = property;
    this->Modified();
  }
}

vtkDeformationVolumeProperty* vtkDeformationVolumeMapper::GetDeformationProperty()
{
  return this->Internals->Property;
}

vtkDeformationShaderVariant vtkDeformationVolumeMapper::GetShaderVariant() const
{
  return this->Internals->Pass->GetVariant();
}

vtkImageData* vtkDeformationVolumeMapper::ValidatedField()
{
  this->Internals->FrameDisplacement = nullptr;
  if (this->GetNumberOfInputConnections(FIELD_PORT) == 0)
  {
    return nullptr;
  }
  this->GetInputAlgorithm(FIELD_PORT, 0)->Update();
  vtkImageData* field = this->GetFieldInput();
  vtkDataArray* displacement =
    field ? deformcast::FindDisplacement(field->GetPointData()) : nullptr;
  std::string error;
  if (!field)
  {
    error = "the displacement field is not a vtkImageData";
  }
  else if (!displacement)
  {
    error = "the displacement field has no 3-component point array";
  }
  else
  {
    error = deformcast::DescribeGridProblem(field);
  }
  if (!error.empty())
  {
    this->ReportOnce(error, field ? field->GetMTime() : 0);
    return nullptr;
  }
  this->Internals->ReportedError.clear();
  this->Internals->FrameDisplacement = displacement;
  return field;
}

void vtkDeformationVolumeMapper::ReportOnce(const std::string& error, vtkMTimeType fieldTime)
{
  if (error != this->Internals->ReportedError || fieldTime != this->Internals->ReportedErrorTime)
  {
    vtkErrorMacro("Cannot render the deformation: " << error << ".");
    this->Internals->ReportedError = error;
    this->Internals->ReportedErrorTime = fieldTime;
  }
}

void vtkDeformationVolumeMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  const bool hasField = this->GetNumberOfInputConnections(FIELD_PORT) > 0;
  if (!this->Internals->ScalarConnected && !hasField)
  {
    vtkErrorMacro("Nothing to render: connect a scalar volume (port 0), a displacement field "
                  "(port 1), or both.");
    return;
  }
  vtkDeformationVolumeProperty* property = this->Internals->Property;
  const std::string nonFinite = DescribeNonFiniteParameter(this, property);
  if (!nonFinite.empty())
  {
    // Not even the scalar alone, as for a bad field: the parameter may be
    // one of VTK's ray caster, which draws the scalar too.
    this->ReportOnce(
      nonFinite + ", so the volume is not drawn", std::max(this->GetMTime(), property->GetMTime()));
    return;
  }
  this->Internals->FrameField = this->ValidatedField();
  if (!this->Internals->FrameField && !this->Internals->ScalarConnected)
  {
    return;
  }
  this->Superclass::Render(renderer, volume);
}

bool vtkDeformationVolumeMapper::PrepareResources(
  vtkRenderer* renderer, vtkVolume* volume, vtkImageData* field)
{
  auto window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  Resources& internals = *this->Internals;
  const vtkDeformationShaderVariant& variant = internals.Requested;
  std::string error;
  const bool exact = variant.Focus == vtkDeformationShaderVariant::FocusKind::GrowthBSpline;
  const bool prepared =
    internals.Field.Prepare(window, field, internals.FrameDisplacement, error) &&
    internals.Growth.Prepare(window, variant, field, internals.Property, error) &&
    (!exact || internals.BSpline.Prepare(window, internals.Chain, field, error));
  if (!prepared)
  {
    this->ReportOnce(error, field->GetMTime());
    return false;
  }
  if (!internals.DigitalFolds.Prepare(window, variant, field, internals.FrameDisplacement))
  {
    this->ReportOnce("the GPU refused the digital fold mask", field->GetMTime());
    return false;
  }
  internals.Skip.SetDigitalFoldBlocks(
    variant.DigitalFolds ? &internals.DigitalFolds.GetFoldedBlocks() : nullptr,
    internals.DigitalFolds.GetNumberOfComputations());
  internals.Focus.Prepare(
    window, variant, internals.Property, internals.Field.GetMaximumMagnitude());
  double renormalisation[2];
  this->GetScalarContextRenormalisation(renormalisation);
  internals.Context.Prepare(window, variant, internals.Property, renormalisation);
  vtkImageData* scalar = vtkImageData::SafeDownCast(this->GetInput());
  bool cellScalars = false;
  vtkDataArray* scalars = this->DrawnScalars(scalar, cellScalars);
  if (variant.ScalarGradientTexture &&
    !internals.ScalarGradient.Prepare(window, variant, scalar, scalars, renormalisation, error))
  {
    this->ReportOnce(error, field->GetMTime());
    return false;
  }
  // A binary mask only skips samples; a label map recolours them.
  vtkImageData* binaryMask =
    this->MaskType == vtkGPUVolumeRayCastMapper::BinaryMaskType ? this->MaskInput : nullptr;
  if (variant.Skipping && (variant.ScalarContext || binaryMask))
  {
    internals.ScalarVisibility.Prepare(field,
      vtkDeformationSkipGrid::BlockCounts(field->GetDimensions()), scalar, scalars, cellScalars,
      volume->GetProperty(), binaryMask, this->MaskInput == binaryMask);
    internals.Skip.SetScalarVisibleBlocks(
      variant.ScalarContext ? &internals.ScalarVisibility.GetVisibleBlocks() : nullptr,
      binaryMask ? &internals.ScalarVisibility.GetMaskOpenBlocks() : nullptr,
      internals.ScalarVisibility.GetNumberOfComputations());
  }
  else
  {
    internals.Skip.SetScalarVisibleBlocks(nullptr, nullptr, 0);
  }
  if (!this->PrepareSkipGrid(window, field, exact))
  {
    return false;
  }
  if (!internals.Smear.Prepare(window, variant, internals.Property, field))
  {
    this->ReportOnce("the GPU refused the smear's noise texture", field->GetMTime());
    return false;
  }
  internals.ParallelProjection = renderer->GetActiveCamera()->GetParallelProjection() != 0;
  return true;
}

bool vtkDeformationVolumeMapper::PrepareSkipGrid(
  vtkOpenGLRenderWindow* window, vtkImageData* field, bool exact)
{
  Resources& internals = *this->Internals;
  const vtkDeformationShaderVariant& variant = internals.Requested;
  vtkDeformationTransferTable& opacity = internals.Focus.ActiveTable(variant);
  vtkDeformationBSplineTexture& bspline = internals.BSpline;
  if (exact && (variant.Skipping || variant.FoldFlag))
  {
    bspline.PrepareBounds(internals.Chain);
  }
  internals.Skip.SetGradientBound([&bspline](const int low[3], const int high[3], double lowest[9],
                                    double highest[9], double determinantMinusOne[2])
    { bspline.BoundGradient(low, high, lowest, highest, determinantMinusOne); });
  if (!internals.Skip.Prepare(
        window, variant, field, internals.FrameDisplacement, internals.Growth,
        exact ? bspline.GetVersion() : internals.Growth.GetNumberOfComputations(),
        internals.Field.GetPhysicalToIndex(), internals.Property->GetScale(),
        [&opacity](double low, double high) { return opacity.CanBeNonZero(low, high); },
        internals.Focus.GetNumberOfTableUploads()))
  {
    this->ReportOnce("the GPU refused the skip grid", field->GetMTime());
    return false;
  }
  // Without a block that may fold, the variant drops the fold code.
  internals.Pass->SetVariant(
    internals.Skip.GetFoldsPossible() ? variant : variant.WithoutFoldFlag());
  return true;
}

vtkDataArray* vtkDeformationVolumeMapper::DrawnScalars(vtkImageData* scalar, bool& cellScalars)
{
  int cellFlag = 0;
  vtkDataArray* scalars = scalar
    ? vtkAbstractMapper::GetScalars(
        scalar, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag)
    : nullptr;
  cellScalars = cellFlag != 0;
  return scalars;
}

void vtkDeformationVolumeMapper::GetScalarContextRenormalisation(double renormalisation[2])
{
  renormalisation[0] = 1.0;
  renormalisation[1] = 0.0;
  vtkImageData* scalar =
    this->Internals->ScalarConnected ? vtkImageData::SafeDownCast(this->GetInput()) : nullptr;
  if (this->AutomaticScalarContextRange || !scalar)
  {
    return;
  }
  bool cellScalars = false;
  vtkDataArray* scalars = this->DrawnScalars(scalar, cellScalars);
  if (!scalars)
  {
    return;
  }
  double uploaded[2];
  scalars->GetFiniteRange(uploaded, 0);
  const double low = static_cast<float>(uploaded[0]);
  const double high = static_cast<float>(uploaded[1]);
  const double width = this->ScalarContextRange[1] - this->ScalarContextRange[0];
  const double inverse = width > 0.0 ? 1.0 / width : 0.0;
  // VTK's value is (s - low) / (high - low), 0 where high == low (every
  // texel is low then), so the map holds in that case too.
  renormalisation[0] = (high - low) * inverse;
  renormalisation[1] = (low - this->ScalarContextRange[0]) * inverse;
}

vtkImageData* vtkDeformationVolumeMapper::FieldWithin(
  vtkImageData* field, vtkIdType needed, vtkIdType budget)
{
  Resources& internals = *this->Internals;
  if (budget == vtkDeformationGPUMemory::Unknown || needed <= budget)
  {
    return field;
  }
  this->ReportOnce("the field's textures need " + vtkDeformationGPUMemory::Describe(needed) +
      " of GPU memory, more than the " + vtkDeformationGPUMemory::Describe(budget) +
      (this->GPUMemoryLimit > 0 ? " its GPUMemoryLimit allows" : " the GPU has free") +
      ": crop or downsample the field (vtkExtractVOI, vtkImageResample)",
    field->GetMTime());
  internals.Field.ReleaseGraphicsResources();
  internals.BSpline.ReleaseGraphicsResources();
  internals.Growth.ReleaseGraphicsResources();
  internals.DigitalFolds.ReleaseGraphicsResources();
  return nullptr;
}

bool vtkDeformationVolumeMapper::SplitScalarVolume(vtkRenderer* renderer, vtkIdType budget)
{
  auto window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkImageData* scalar = vtkImageData::SafeDownCast(this->GetInput());
  if (!window || !scalar)
  {
    return true;
  }
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(window);
  int dimensions[3];
  scalar->GetDimensions(dimensions);
  std::array<unsigned short, 3> partitions = { 1, 1, 1 };
  for (int axis = 0; axis < 3; ++axis)
  {
    // Neighbouring blocks share a plane of voxels.
    if (largest > 1 && dimensions[axis] > largest)
    {
      partitions[axis] = static_cast<unsigned short>(
        std::min(65535, (dimensions[axis] - 1 + largest - 2) / (largest - 1)));
    }
  }
  vtkDataArray* scalars = this->GetScalars(scalar, this->ScalarMode, this->ArrayAccessMode,
    this->ArrayId, this->ArrayName, this->CellFlag);
  const vtkIdType texelBytes = vtkDeformationGPUMemory::TexelBytes(scalars);
  if (budget != vtkDeformationGPUMemory::Unknown &&
    !vtkDeformationGPUMemory::SplitWithin(dimensions, texelBytes, budget, partitions))
  {
    this->ReportOnce("the scalar volume does not fit the " +
        vtkDeformationGPUMemory::Describe(std::max<vtkIdType>(budget, 0)) +
        " of GPU memory left to it, even split into blocks of two planes",
      scalar->GetMTime());
    return false;
  }
  if (partitions != this->Internals->Partitions)
  {
    this->SetPartitions(partitions[0], partitions[1], partitions[2]);
    this->Internals->Partitions = partitions;
  }
  this->Internals->ScalarBlockBytes =
    vtkDeformationGPUMemory::BlockBytes(dimensions, texelBytes, partitions);
  return true;
}

vtkIdType vtkDeformationVolumeMapper::ChooseScalarGradientStorage(
  vtkRenderer* renderer, vtkIdType budget, vtkIdType fieldBytes)
{
  Resources& internals = *this->Internals;
  if (!internals.Requested.ScalarGradientTexture)
  {
    return 0;
  }
  vtkImageData* scalar = vtkImageData::SafeDownCast(this->GetInput());
  bool cellScalars = false;
  vtkDataArray* scalars = this->DrawnScalars(scalar, cellScalars);
  std::string unservable =
    vtkDeformationScalarGradient::DescribeUnservable(scalar, scalars, cellScalars);
  const vtkIdType bytes = vtkDeformationScalarGradient::TextureBytes(internals.Requested, scalar);
  int dimensions[3] = { 0, 0, 0 };
  if (scalar)
  {
    scalar->GetDimensions(dimensions);
  }
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(
    vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()));
  if (unservable.empty() && largest > 0 && *std::max_element(dimensions, dimensions + 3) > largest)
  {
    unservable = "VTK splits the scalar into blocks";
  }
  const bool automatic = internals.Property->GetScalarGradientStorage() ==
    vtkDeformationVolumeProperty::SCALAR_GRADIENT_AUTOMATIC;
  // Within the budget, VTK's scalar stays one block, whose texture
  // coordinates are the gradient texture's.
  if (unservable.empty() && budget != vtkDeformationGPUMemory::Unknown)
  {
    const vtkIdType scalarBytes =
      scalar->GetNumberOfPoints() * vtkDeformationGPUMemory::TexelBytes(scalars);
    if (fieldBytes + bytes + scalarBytes > budget)
    {
      unservable = "it does not fit the GPU memory";
    }
  }
  if (unservable.empty())
  {
    internals.ScalarGradientWarning.clear();
    return bytes;
  }
  if (!automatic && unservable != internals.ScalarGradientWarning)
  {
    vtkWarningMacro("ScalarGradientStorage TEXTURE cannot serve: "
      << unservable << "; the contours read the scalar live.");
  }
  // Remembered only once said, so that switching from AUTOMATIC to TEXTURE
  // still tells the user why.
  internals.ScalarGradientWarning = automatic ? std::string() : unservable;
  internals.Requested.ScalarGradientTexture = false;
  internals.ScalarGradient.ReleaseGraphicsResources();
  return 0;
}

void vtkDeformationVolumeMapper::GetScalarBlocks(int blocks[3]) const
{
  std::copy(this->Internals->Partitions.begin(), this->Internals->Partitions.end(), blocks);
}

void vtkDeformationVolumeMapper::GPURender(vtkRenderer* renderer, vtkVolume* volume)
{
  Resources& internals = *this->Internals;
  vtkImageData* field = internals.FrameField;
  if (field && this->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    vtkWarningMacro("Deformation is shown with COMPOSITE_BLEND only; rendering the scalar alone.");
    field = nullptr;
  }
  // What this mapper holds counts as free: a new upload replaces it.
  const vtkIdType budget = vtkDeformationGPUMemory::Budget(
    vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()), this->GPUMemoryLimit,
    internals.Field.GetTextureBytes() + internals.BSpline.GetTextureBytes() +
      internals.Growth.GetTextureBytes() + internals.DigitalFolds.GetTextureBytes() +
      internals.ScalarBlockBytes + internals.ScalarGradient.GetTextureBytes());
  vtkIdType fieldBytes = 0;
  if (field)
  {
    const int exactOrder = this->PrepareFieldTransform();
    internals.Requested = vtkDeformationShaderVariant::FromProperty(internals.Property,
      internals.ScalarConnected, internals.FieldTransform != nullptr, exactOrder);
    const bool exact =
      internals.Requested.Focus == vtkDeformationShaderVariant::FocusKind::GrowthBSpline;
    internals.DerivativeDescription = DescribeDerivatives(internals.Requested, internals.Property,
      internals.FieldTransform != nullptr,
      exact ? internals.Chain->GetBSpline()->GetSplineOrder() : 0);
    fieldBytes = vtkDeformationFieldTexture::TextureBytes(field) +
      (exact ? vtkDeformationBSplineTexture::TextureBytes(internals.Chain) : 0) +
      vtkDeformationGrowthMeasure::TextureBytes(internals.Requested, field, internals.Property) +
      vtkDeformationDigitalFolds::TextureBytes(internals.Requested, field);
    field = this->FieldWithin(field, fieldBytes, budget);
    fieldBytes = field ? fieldBytes : 0;
  }
  if (!field && !internals.ScalarConnected)
  {
    return;
  }
  if (field)
  {
    fieldBytes += this->ChooseScalarGradientStorage(renderer, budget, fieldBytes);
  }
  if (!this->SplitScalarVolume(
        renderer, budget == vtkDeformationGPUMemory::Unknown ? budget : budget - fieldBytes))
  {
    return;
  }
  if (!field)
  {
    this->Superclass::GPURender(renderer, volume);
    return;
  }

  vtkRenderWindow* window = renderer->GetRenderWindow();
  if (internals.LastWindow && internals.LastWindow != window)
  {
    // VTK keeps one window's resources at a time and would release the old
    // ones inside the superclass's GPURender, after this frame's uploads:
    // release them now instead.
    this->ReleaseGraphicsResources(internals.LastWindow);
  }
  internals.LastWindow = window;
  window->MakeCurrent();

  if (!this->PrepareResources(renderer, volume, field))
  {
    if (internals.ScalarConnected)
    {
      this->Superclass::GPURender(renderer, volume);
    }
    return;
  }
  internals.Lighting.Prepare(renderer, volume);
  internals.Pass->Attach(volume);
  this->Superclass::GPURender(renderer, volume);
  internals.Pass->Detach(volume);
  internals.Unbind();
}

void vtkDeformationVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Field.ReleaseGraphicsResources();
  this->Internals->BSpline.ReleaseGraphicsResources();
  this->Internals->Growth.ReleaseGraphicsResources();
  this->Internals->DigitalFolds.ReleaseGraphicsResources();
  this->Internals->Focus.ReleaseGraphicsResources();
  this->Internals->Context.ReleaseGraphicsResources();
  this->Internals->Smear.ReleaseGraphicsResources();
  this->Internals->Skip.ReleaseGraphicsResources();
  this->Internals->ScalarGradient.ReleaseGraphicsResources();
  this->Superclass::ReleaseGraphicsResources(window);
}

int vtkDeformationVolumeMapper::GetNumberOfShaderBuilds() const
{
  return this->Internals->Pass->GetNumberOfShaderBuilds();
}

int vtkDeformationVolumeMapper::GetNumberOfCoefficientUploads() const
{
  return this->Internals->BSpline.GetNumberOfUploads();
}

const char* vtkDeformationVolumeMapper::GetDerivativeDescription() const
{
  return this->Internals->DerivativeDescription.c_str();
}

int vtkDeformationVolumeMapper::GetNumberOfFieldUploads() const
{
  return this->Internals->Field.GetNumberOfUploads();
}

int vtkDeformationVolumeMapper::GetNumberOfMeasureComputations() const
{
  return this->Internals->Growth.GetNumberOfComputations();
}

int vtkDeformationVolumeMapper::GetNumberOfScalarGradientComputations() const
{
  return this->Internals->ScalarGradient.GetNumberOfComputations();
}

double vtkDeformationVolumeMapper::GetScalarGradientComputeSeconds() const
{
  return this->Internals->ScalarGradient.GetComputeSeconds();
}

double vtkDeformationVolumeMapper::GetScalarGradientUploadSeconds() const
{
  return this->Internals->ScalarGradient.GetUploadSeconds();
}

vtkIdType vtkDeformationVolumeMapper::GetScalarGradientTextureBytes() const
{
  return this->Internals->ScalarGradient.GetTextureBytes();
}

double vtkDeformationVolumeMapper::GetMeasureComputeSeconds() const
{
  return this->Internals->Growth.GetComputeSeconds();
}

double vtkDeformationVolumeMapper::GetMeasureUploadSeconds() const
{
  return this->Internals->Growth.GetUploadSeconds();
}

int vtkDeformationVolumeMapper::GetNumberOfNoiseUploads() const
{
  return this->Internals->Smear.GetNumberOfNoiseUploads();
}

void vtkDeformationVolumeMapper::GetSkipGridCounts(int& blocks, int& visible, int& mayFold) const
{
  const vtkDeformationSkipGrid& grid = this->Internals->Skip;
  blocks = static_cast<int>(grid.GetVisible().size());
  visible = static_cast<int>(std::count(grid.GetVisible().begin(), grid.GetVisible().end(), 1));
  mayFold = static_cast<int>(std::count(grid.GetMayFold().begin(), grid.GetMayFold().end(), 1));
}

int vtkDeformationVolumeMapper::GetNumberOfTableUploads() const
{
  return this->Internals->Focus.GetNumberOfTableUploads() +
    this->Internals->Context.GetNumberOfTableUploads();
}

void vtkDeformationVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarInput: " << (this->Internals->ScalarConnected ? "connected" : "none")
     << "\n";
  os << indent
     << "FieldInput: " << (this->GetNumberOfInputConnections(FIELD_PORT) > 0 ? "connected" : "none")
     << "\n";
  os << indent
     << "AutomaticScalarContextRange: " << (this->AutomaticScalarContextRange ? "On" : "Off")
     << "\n";
  os << indent << "ScalarContextRange: " << this->ScalarContextRange[0] << ", "
     << this->ScalarContextRange[1] << "\n";
  os << indent << "ShaderVariant: " << this->Internals->Pass->GetVariant().GetName() << "\n";
  os << indent << "ShaderBuilds: " << this->GetNumberOfShaderBuilds() << "\n";
  os << indent << "FieldUploads: " << this->GetNumberOfFieldUploads() << "\n";
  os << indent << "MeasureComputations: " << this->GetNumberOfMeasureComputations() << "\n";
  os << indent << "TableUploads: " << this->GetNumberOfTableUploads() << "\n";
  os << indent << "NoiseUploads: " << this->GetNumberOfNoiseUploads() << "\n";
  os << indent << "GPUMemoryLimit: " << this->GPUMemoryLimit << "\n";
  const std::array<unsigned short, 3>& blocks = this->Internals->Partitions;
  os << indent << "ScalarBlocks: " << blocks[0] << " " << blocks[1] << " " << blocks[2] << "\n";
  os << indent << "DeformationProperty:\n";
  this->Internals->Property->PrintSelf(os, indent.GetNextIndent());
}
