#include "vtkSyntheticDeformationSource.h"

#include "DeformationGrid.h"
#include "DeformationMath.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>

vtkStandardNewMacro(vtkSyntheticDeformationSource);

namespace
{
using glm::dmat3;
using glm::dvec3;

const char* const PrimitiveTypeNames[] = { "TRANSLATION", "SOURCE", "SINK", "ROTATION",
  "LINEARIZED_ROTATION", "SADDLE", "SHEAR" };

bool NeedsAxis(int type)
{
  return type != vtkSyntheticDeformationSource::SOURCE &&
    type != vtkSyntheticDeformationSource::SINK;
}

/// [a]x, the matrix with [a]x r = a x r.
dmat3 CrossProductMatrix(const dvec3& a)
{
  return dmat3(dvec3(0.0, a.z, -a.y), dvec3(-a.z, 0.0, a.x), dvec3(a.y, -a.x, 0.0));
}

/// The frame (e1, e2) around @a axis of SADDLE and SHEAR.
struct PerpendicularFrame
{
  dvec3 E1;
  dvec3 E2;
};

/**
 * e2 is the axis crossed with the coordinate axis least aligned with it,
 * e1 = e2 x a, so that a = z gives e1 = x and e2 = y, and a = x gives e1 = y.
 */
PerpendicularFrame FrameAround(const dvec3& axis)
{
  const dvec3 magnitudes = glm::abs(axis);
  int leastAligned = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (magnitudes[i] < magnitudes[leastAligned])
    {
      leastAligned = i;
    }
  }
  dvec3 helper(0.0);
  helper[leastAligned] = 1.0;
  const dvec3 e2 = glm::normalize(glm::cross(axis, helper));
  return { glm::cross(e2, axis), e2 };
}

/// diag(1, -1, 0) in the frame (e1, e2, a): the saddle stretches along e1, squeezes along e2.
dmat3 SaddleMatrix(const dvec3& axis)
{
  const PerpendicularFrame frame = FrameAround(axis);
  return glm::outerProduct(frame.E1, frame.E1) - glm::outerProduct(frame.E2, frame.E2);
}

/// a e1^T: displacement along a in proportion to the position along e1.
dmat3 ShearMatrix(const dvec3& axis)
{
  return glm::outerProduct(axis, FrameAround(axis).E1);
}

/**
 * A primitive in the form the voxel loop evaluates: every primitive but the
 * exact rotation is u = s w (B r + t) with a constant matrix B and vector t
 * (translation: B = 0, t = a; source / sink: B = +-I; linearised rotation:
 * B = [a]x; saddle: B = P; shear: B = a e1^T), so
 * grad u = s w B + s (B r + t) grad w^T.
 * For the exact rotation B holds [a]x.
 */
struct PreparedPrimitive
{
  dvec3 Center;
  double Strength;
  double FalloffRadius;
  bool ExactRotation;
  dmat3 Linear;
  dvec3 Constant;
};

PreparedPrimitive Prepare(const vtkSyntheticDeformationSource::Primitive& primitive)
{
  const dvec3 axis(primitive.Axis[0], primitive.Axis[1], primitive.Axis[2]);
  PreparedPrimitive prepared{ dvec3(primitive.Center[0], primitive.Center[1], primitive.Center[2]),
    primitive.Strength, primitive.FalloffRadius, false, dmat3(0.0), dvec3(0.0) };
  switch (primitive.Type)
  {
    case vtkSyntheticDeformationSource::TRANSLATION:
      prepared.Constant = axis;
      break;
    case vtkSyntheticDeformationSource::SOURCE:
      prepared.Linear = dmat3(1.0);
      break;
    case vtkSyntheticDeformationSource::SINK:
      prepared.Linear = dmat3(-1.0);
      break;
    case vtkSyntheticDeformationSource::ROTATION:
      prepared.ExactRotation = true;
      prepared.Linear = CrossProductMatrix(axis);
      break;
    case vtkSyntheticDeformationSource::LINEARIZED_ROTATION:
      prepared.Linear = CrossProductMatrix(axis);
      break;
    case vtkSyntheticDeformationSource::SADDLE:
      prepared.Linear = SaddleMatrix(axis);
      break;
    default: // SHEAR
      prepared.Linear = ShearMatrix(axis);
      break;
  }
  return prepared;
}

/// u and grad u (column k = du/dx_k) at one point: the sum over primitives.
struct FieldSample
{
  dvec3 Displacement = dvec3(0.0);
  dmat3 Gradient = dmat3(0.0);
};

void Accumulate(const PreparedPrimitive& primitive, const dvec3& position, FieldSample& sum)
{
  const dvec3 r = position - primitive.Center;
  double falloff = 1.0;
  dvec3 falloffGradient(0.0);
  if (primitive.FalloffRadius > 0.0)
  {
    const double radiusSquared = primitive.FalloffRadius * primitive.FalloffRadius;
    falloff = std::exp(-glm::dot(r, r) / (2.0 * radiusSquared));
    falloffGradient = -falloff / radiusSquared * r;
  }
  const double s = primitive.Strength;
  if (primitive.ExactRotation)
  {
    // Rodrigues with K = [a]x: Rot - I = sin(t) K + 2 sin^2(t/2) K^2 (no
    // cos(t) - 1 to cancel), dRot/dt = cos(t) K + sin(t) K^2; the angle t
    // varies in space, hence the outer-product term.
    const double angle = s * falloff;
    const dmat3& k = primitive.Linear;
    const dmat3 kSquared = k * k;
    const double halfSine = std::sin(0.5 * angle);
    const dmat3 rotationMinusIdentity = std::sin(angle) * k + 2.0 * halfSine * halfSine * kSquared;
    const dmat3 rotationDerivative = std::cos(angle) * k + std::sin(angle) * kSquared;
    sum.Displacement += rotationMinusIdentity * r;
    sum.Gradient +=
      rotationMinusIdentity + glm::outerProduct(rotationDerivative * r, s * falloffGradient);
    return;
  }
  const dvec3 direction = primitive.Linear * r + primitive.Constant;
  sum.Displacement += s * falloff * direction;
  sum.Gradient +=
    s * falloff * primitive.Linear + glm::outerProduct(s * direction, falloffGradient);
}

template <typename ValueType>
using Array = vtkAOSDataArrayTemplate<ValueType>;

/// Evaluates the field over a range of point ids into the output arrays.
template <typename ValueType>
struct FieldWriter
{
  const std::vector<PreparedPrimitive>& Primitives;
  deformcast::AffineMap IndexToPhysical;
  std::array<int, 3> Dimensions;
  /// The output extent's first index: a piece of the grid is evaluated where it lies.
  std::array<int, 3> First;
  ValueType* Displacement;
  ValueType* Determinant;
  ValueType* Growth;
  ValueType* Jacobian; // null unless ComputeJacobian

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const vtkIdType sliceSize = static_cast<vtkIdType>(this->Dimensions[0]) * this->Dimensions[1];
    for (vtkIdType id = begin; id < end; ++id)
    {
      const dvec3 index(static_cast<double>(this->First[0] + id % this->Dimensions[0]),
        static_cast<double>(this->First[1] + (id / this->Dimensions[0]) % this->Dimensions[1]),
        static_cast<double>(this->First[2] + id / sliceSize));
      FieldSample sample;
      const dvec3 position = this->IndexToPhysical(index);
      for (const PreparedPrimitive& primitive : this->Primitives)
      {
        Accumulate(primitive, position, sample);
      }
      this->Store(id, sample);
    }
  }

  void Store(vtkIdType id, const FieldSample& sample) const
  {
    const double determinantMinusOne = deformcast::determinantMinusOne(sample.Gradient);
    for (int row = 0; row < 3; ++row)
    {
      this->Displacement[3 * id + row] = static_cast<ValueType>(sample.Displacement[row]);
    }
    this->Determinant[id] = static_cast<ValueType>(1.0 + determinantMinusOne);
    this->Growth[id] =
      static_cast<ValueType>(deformcast::growthFromDeterminantMinusOne(determinantMinusOne));
    if (!this->Jacobian)
    {
      return;
    }
    for (int row = 0; row < 3; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        this->Jacobian[9 * id + 3 * row + column] =
          static_cast<ValueType>((row == column ? 1.0 : 0.0) + sample.Gradient[column][row]);
      }
    }
  }
};

template <typename ValueType>
vtkSmartPointer<Array<ValueType>> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<Array<ValueType>>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

template <typename ValueType>
void Generate(
  const std::vector<PreparedPrimitive>& primitives, bool computeJacobian, vtkImageData* output)
{
  const vtkIdType points = output->GetNumberOfPoints();
  auto displacement =
    NewArray<ValueType>(vtkSyntheticDeformationSource::DisplacementArrayName(), 3, points);
  auto determinant =
    NewArray<ValueType>(vtkSyntheticDeformationSource::DeterminantArrayName(), 1, points);
  auto growth = NewArray<ValueType>(vtkSyntheticDeformationSource::GrowthArrayName(), 1, points);
  vtkSmartPointer<Array<ValueType>> jacobian = computeJacobian
    ? NewArray<ValueType>(vtkSyntheticDeformationSource::JacobianArrayName(), 9, points)
    : nullptr;

  int dimensions[3];
  output->GetDimensions(dimensions);
  const int* extent = output->GetExtent();
  const FieldWriter<ValueType> writer{ primitives,
    deformcast::AffineMapFromRowMajor(output->GetIndexToPhysicalMatrix()->GetData()),
    { dimensions[0], dimensions[1], dimensions[2] }, { extent[0], extent[2], extent[4] },
    displacement->GetPointer(0),
    determinant->GetPointer(0), growth->GetPointer(0),
    jacobian ? jacobian->GetPointer(0) : nullptr };
  vtkSMPTools::For(0, points, writer);

  vtkPointData* pointData = output->GetPointData();
  pointData->SetVectors(displacement);
  pointData->AddArray(determinant);
  pointData->AddArray(growth);
  if (jacobian)
  {
    pointData->AddArray(jacobian);
  }
}

/// The paper's synthetic scenes; strengths and radii are in physical units
/// (voxels where the spacing is 1).
struct Preset
{
  const char* Name;
  int Dimensions[3];
  double Spacing[3];
  double Origin[3];
  std::vector<vtkSyntheticDeformationSource::Primitive> Primitives;
};

const std::vector<Preset>& Presets()
{
  using Source = vtkSyntheticDeformationSource;
  // fig2 (paper fig. 2): four features 28 voxels apart in the plane z = 32
  // (3.5 falloff radii and more), so that magnitude and growth renderings
  // both separate them. Source and sink reach det (1 +- 0.25)^3 at their
  // centres (g = 0.49 and -0.58) and move up to 1.2 voxels; the rotation
  // moves up to 1.9 voxels at det 1; the broad, weak translation moves 1.2
  // voxels with |g| <= 0.08, below the paper's growth thresholds (0.09,
  // 0.14): magnitude without growth.
  // fig6 (paper fig. 6): a saddle at the centre of 128^3 (growth lobes of
  // +-0.25 along its axes) with an exact rotation about the saddle's axis,
  // the rotational component that the stripes reveal.
  // knee (paper fig. 4): on vtkSyntheticKneeSource's box (points 0.6 to
  // 153 mm across, 2 to 158 mm along z; 3.175 x 3.175 x 4 mm), a growth blob
  // (det 1.3^3 at its centre) in the muscle beside the joint, and a shear:
  // a 4 mm translation along x with a Gaussian falloff around the femur.
  static const std::vector<Preset> presets = {
    { "fig2", { 64, 64, 64 }, { 1, 1, 1 }, { 0, 0, 0 },
      { { Source::SOURCE, { 18, 18, 32 }, 0.25, 8.0, { 0, 0, 0 } },
        { Source::SINK, { 46, 46, 32 }, 0.25, 8.0, { 0, 0, 0 } },
        { Source::ROTATION, { 46, 18, 32 }, 0.45, 7.0, { 0, 0, 1 } },
        { Source::TRANSLATION, { 18, 46, 32 }, 1.2, 9.0, { 1, 1, 0 } } } },
    { "fig6", { 128, 128, 128 }, { 1, 1, 1 }, { 0, 0, 0 },
      { { Source::SADDLE, { 63.5, 63.5, 63.5 }, 0.4, 24.0, { 0, 0, 1 } },
        { Source::ROTATION, { 63.5, 63.5, 63.5 }, 0.3, 30.0, { 0, 0, 1 } } } },
    { "knee", { 49, 49, 40 }, { 3.175, 3.175, 4.0 }, { 0.6, 0.6, 2.0 },
      { { Source::SOURCE, { 118.0, 76.8, 76.0 }, 0.3, 7.0, { 0, 0, 0 } },
        { Source::TRANSLATION, { 76.8, 76.8, 115.0 }, 4.0, 18.0, { 1, 0, 0 } } } },
  };
  return presets;
}
}

//------------------------------------------------------------------------------
vtkSyntheticDeformationSource::vtkSyntheticDeformationSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkSyntheticDeformationSource::SetDirectionMatrix(const double direction[9])
{
  if (std::equal(direction, direction + 9, this->Direction))
  {
    return;
  }
  std::copy(direction, direction + 9, this->Direction);
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkSyntheticDeformationSource::AddPrimitive(
  int type, const double center[3], double strength, double falloffRadius, const double axis[3])
{
  if (type < TRANSLATION || type > SHEAR)
  {
    vtkErrorMacro("AddPrimitive: unknown primitive type " << type);
    return -1;
  }
  Primitive primitive{ type, { center[0], center[1], center[2] }, strength, falloffRadius,
    { 0.0, 0.0, 0.0 } };
  const bool finite = std::all_of(center, center + 3, [](double v) { return std::isfinite(v); }) &&
    std::isfinite(strength) && std::isfinite(falloffRadius);
  if (!finite)
  {
    vtkErrorMacro("AddPrimitive: " << PrimitiveTypeNames[type] << " with a non-finite parameter");
    return -1;
  }
  if (NeedsAxis(type))
  {
    const dvec3 direction = axis ? dvec3(axis[0], axis[1], axis[2]) : dvec3(0.0);
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      vtkErrorMacro(
        "AddPrimitive: " << PrimitiveTypeNames[type] << " needs a nonzero, finite axis");
      return -1;
    }
    for (int i = 0; i < 3; ++i)
    {
      primitive.Axis[i] = direction[i] / length;
    }
  }
  this->Primitives.push_back(primitive);
  this->Modified();
  return static_cast<int>(this->Primitives.size()) - 1;
}

//------------------------------------------------------------------------------
void vtkSyntheticDeformationSource::RemoveAllPrimitives()
{
  if (!this->Primitives.empty())
  {
    this->Primitives.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkSyntheticDeformationSource::ApplyPreset(const std::string& name)
{
  const std::vector<Preset>& presets = Presets();
  const auto preset = std::find_if(presets.begin(), presets.end(),
    [&name](const Preset& candidate) { return name == candidate.Name; });
  if (preset == presets.end())
  {
    return false;
  }
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  this->SetDimensions(preset->Dimensions[0], preset->Dimensions[1], preset->Dimensions[2]);
  this->SetSpacing(preset->Spacing[0], preset->Spacing[1], preset->Spacing[2]);
  this->SetOrigin(preset->Origin[0], preset->Origin[1], preset->Origin[2]);
  this->SetDirectionMatrix(identity);
  this->RemoveAllPrimitives();
  for (const Primitive& primitive : preset->Primitives)
  {
    this->AddPrimitive(primitive.Type, primitive.Center, primitive.Strength,
      primitive.FalloffRadius, primitive.Axis);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSyntheticDeformationSource::SetPreset(const char* name)
{
  if (!name || !this->ApplyPreset(name))
  {
    std::string known;
    for (const std::string& preset : GetPresetNames())
    {
      known += (known.empty() ? "" : ", ") + preset;
    }
    vtkErrorMacro("SetPreset: no preset named '" << (name ? name : "") << "' (presets: " << known
                                                 << ")");
  }
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkSyntheticDeformationSource::GetPresetNames()
{
  std::vector<std::string> names;
  for (const Preset& preset : Presets())
  {
    names.emplace_back(preset.Name);
  }
  return names;
}

//------------------------------------------------------------------------------
int vtkSyntheticDeformationSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (std::any_of(this->Dimensions, this->Dimensions + 3, [](int n) { return n < 1; }))
  {
    vtkErrorMacro("Dimensions must be at least 1, not "
      << this->Dimensions[0] << " x " << this->Dimensions[1] << " x " << this->Dimensions[2]);
    return 0;
  }
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Direction, 9);
  // Pieces (ParaView's ranks) each evaluate only their part of the grid.
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSyntheticDeformationSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->SetExtent(outputVector->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()));
  output->SetSpacing(this->Spacing);
  output->SetOrigin(this->Origin);
  output->SetDirectionMatrix(this->Direction);

  std::vector<PreparedPrimitive> prepared;
  std::transform(
    this->Primitives.begin(), this->Primitives.end(), std::back_inserter(prepared), Prepare);
  if (this->OutputPrecision == DOUBLE_PRECISION)
  {
    Generate<double>(prepared, this->ComputeJacobian, output);
  }
  else
  {
    Generate<float>(prepared, this->ComputeJacobian, output);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSyntheticDeformationSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "DirectionMatrix:";
  for (double value : this->Direction)
  {
    os << " " << value;
  }
  os << "\n";
  os << indent << "Primitives: " << this->Primitives.size() << "\n";
  for (const Primitive& primitive : this->Primitives)
  {
    os << indent.GetNextIndent() << PrimitiveTypeNames[primitive.Type] << " center ("
       << primitive.Center[0] << ", " << primitive.Center[1] << ", " << primitive.Center[2]
       << ") strength " << primitive.Strength << " falloff radius " << primitive.FalloffRadius
       << " axis (" << primitive.Axis[0] << ", " << primitive.Axis[1] << ", " << primitive.Axis[2]
       << ")\n";
  }
  os << indent << "ComputeJacobian: " << (this->ComputeJacobian ? "On" : "Off") << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
}
