#include "vtkDeformationScalarGradient.h"

#include "DeformationGrid.h"
#include "DeformationHalfFloat.h"
#include "DeformationMath.h"
#include "DeformationOpenGL.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTimerLog.h"

namespace
{
struct ScalarGradientWorker
{
  template <typename Array>
  void operator()(Array* scalars, const int dimensions[3], const glm::mat3& physicalToIndex,
    double low, double inverseWidth, const double renormalisation[2],
    std::vector<std::uint16_t>& texels) const
  {
    const auto values = vtk::DataArrayTupleRange(scalars);
    const long long strides[3] = { 1, dimensions[0],
      static_cast<long long>(dimensions[0]) * dimensions[1] };
    // sampleScalar(): VTK's normalisation to the uploaded range, then the
    // context's renormalisation.
    auto normalised = [&](long long id)
    {
      const double uploaded = (static_cast<double>(values[id][0]) - low) * inverseWidth;
      return static_cast<float>(uploaded * renormalisation[0] + renormalisation[1]);
    };
    vtkSMPTools::For(0, static_cast<vtkIdType>(values.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType id = begin; id < end; ++id)
        {
          const std::array<int, 3> index = deformcast::PointIndex(id, dimensions);
          const glm::vec3 gradient = deformcast::scalarGradient(
            normalised, id, index.data(), dimensions, strides, physicalToIndex);
          std::uint16_t* texel = texels.data() + 4 * id;
          texel[0] = deformcast::HalfFromFloat(normalised(id));
          for (int c = 0; c < 3; ++c)
          {
            texel[1 + c] = deformcast::HalfFromFloat(gradient[c]);
          }
        }
      });
  }
};
}

vtkDeformationScalarGradient::vtkDeformationScalarGradient() = default;
vtkDeformationScalarGradient::~vtkDeformationScalarGradient() = default;

std::string vtkDeformationScalarGradient::DescribeUnservable(
  vtkImageData* scalar, vtkDataArray* scalars, bool cellScalars)
{
  if (!scalar || !scalars || scalars->GetNumberOfTuples() == 0)
  {
    return "the scalar volume has no values";
  }
  if (cellScalars)
  {
    return "the scalar is cell data";
  }
  if (scalars->GetNumberOfTuples() != scalar->GetNumberOfPoints())
  {
    return "the scalar array does not cover the grid";
  }
  return "";
}

vtkIdType vtkDeformationScalarGradient::TextureBytes(
  const vtkDeformationShaderVariant& variant, vtkImageData* scalar)
{
  return variant.ScalarGradientTexture && scalar ? scalar->GetNumberOfPoints() * 4 * 2 : 0;
}

bool vtkDeformationScalarGradient::Prepare(vtkOpenGLRenderWindow* window,
  const vtkDeformationShaderVariant& variant, vtkImageData* scalar, vtkDataArray* scalars,
  const double renormalisation[2], std::string& error)
{
  if (!variant.ScalarGradientTexture)
  {
    return true;
  }
  const std::array<double, 2> wanted = { renormalisation[0], renormalisation[1] };
  const bool computed = scalars == this->ComputedScalars && scalar == this->ComputedGrid &&
    scalars->GetMTime() <= this->ComputeTime && scalar->GetMTime() <= this->ComputeTime &&
    wanted == this->ComputedRenormalisation;
  if (computed && this->Uploaded && this->Texture.IsCurrent(window))
  {
    return true;
  }
  if (!computed)
  {
    this->Compute(scalar, scalars, renormalisation);
    this->ComputedScalars = scalars;
    this->ComputedGrid = scalar;
    this->ComputedRenormalisation = wanted;
    this->ComputeTime.Modified();
    this->Uploaded = false;
  }
  // The upload's time is what a new scalar costs.
  if (!vtkDeformationTexture::CreateFinished([&]
        { return this->Texture.CreateHalf(window, this->Dimensions, 4, this->Texels.data()); },
        this->UploadSeconds))
  {
    error = "the GPU refused the scalar gradient's texture (out of memory?)";
    return false;
  }
  this->Uploaded = true;
  return true;
}

void vtkDeformationScalarGradient::Compute(
  vtkImageData* scalar, vtkDataArray* scalars, const double renormalisation[2])
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  scalar->GetDimensions(this->Dimensions);
  // The range VTK's texture normalises to, as the mapper's renormalisation
  // reads it (in float, as VTK keeps it).
  double range[2];
  scalars->GetFiniteRange(range, 0);
  const double low = static_cast<float>(range[0]);
  const double high = static_cast<float>(range[1]);
  const double inverseWidth = high > low ? 1.0 / (high - low) : 0.0;
  const glm::mat3 physicalToIndex(glm::inverse(deformcast::IndexToPhysical(scalar)));
  this->Texels.assign(4 * static_cast<size_t>(scalars->GetNumberOfTuples()), 0);
  ScalarGradientWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, this->Dimensions, physicalToIndex, low,
        inverseWidth, renormalisation, this->Texels))
  {
    worker(
      scalars, this->Dimensions, physicalToIndex, low, inverseWidth, renormalisation, this->Texels);
  }
  ++this->Computations;
  timer->StopTimer();
  this->ComputeSeconds = timer->GetElapsedTime();
}

std::array<float, 4> vtkDeformationScalarGradient::GetTexel(vtkIdType i) const
{
  const std::uint16_t* texel = this->Texels.data() + 4 * i;
  return { deformcast::FloatFromHalf(texel[0]), deformcast::FloatFromHalf(texel[1]),
    deformcast::FloatFromHalf(texel[2]), deformcast::FloatFromHalf(texel[3]) };
}

void vtkDeformationScalarGradient::Bind(
  vtkShaderProgram* program, const vtkDeformationShaderVariant& variant)
{
  if (variant.ScalarGradientTexture)
  {
    this->Texture.Bind(program, "dc_scalarGradient");
  }
}

void vtkDeformationScalarGradient::Unbind()
{
  this->Texture.Unbind();
}

void vtkDeformationScalarGradient::ReleaseGraphicsResources()
{
  this->Texture.ReleaseGraphicsResources();
  this->Uploaded = false;
}
