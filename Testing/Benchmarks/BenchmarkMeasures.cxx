// Speed and accuracy of vtkDeformationMeasures on the paper's brain grid
// (181 x 217 x 181), against vtkGradientFilter + determinant and against a
// memcpy of the bytes the filter reads and writes (the bandwidth floor).
//
// The field is a sum of plane waves, u_c = A sin(w_c . x + phi_c), so the
// Jacobian, and with it the growth, is known exactly at every voxel.
//
// Usage: BenchmarkMeasures [repetitions]   (best of N, default 5)
// Prints a table; asserts nothing. Errors are over all voxels (faces
// included, where the stencils turn one-sided or replicate the edge) and
// over the interior.
#include "DeformationMath.h"
#include "vtkDeformationMeasures.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGradientFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
using Vec3d = deformcast::Vec3<double>;
using Mat3d = deformcast::Mat3<double>;

const int Size[3] = { 181, 217, 181 };
// Voxels this far from every face are "interior" for every scale below.
const int InteriorMargin = 24;

const Vec3d WaveVectors[3] = { Vec3d(0.11, 0.05, -0.07), Vec3d(-0.06, 0.12, 0.05),
  Vec3d(0.07, -0.05, 0.1) };
const double Phases[3] = { 0.3, -0.2, 1.1 };
const double Amplitude = 2.0;

Mat3d AnalyticGradient(const Vec3d& x)
{
  Mat3d gradient(0.0);
  for (int component = 0; component < 3; ++component)
  {
    const double slope =
      Amplitude * std::cos(glm::dot(WaveVectors[component], x) + Phases[component]);
    for (int axis = 0; axis < 3; ++axis)
    {
      gradient[axis][component] = slope * WaveVectors[component][axis];
    }
  }
  return gradient;
}

struct Field
{
  vtkSmartPointer<vtkImageData> Image;
  std::vector<double> Growth; // analytic, per point
};

Field MakeField()
{
  Field field;
  field.Image = vtkSmartPointer<vtkImageData>::New();
  field.Image->SetDimensions(Size[0], Size[1], Size[2]);
  vtkNew<vtkFloatArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(field.Image->GetNumberOfPoints());
  field.Growth.resize(field.Image->GetNumberOfPoints());
  float* values = displacement->GetPointer(0);
  vtkIdType point = 0;
  for (int k = 0; k < Size[2]; ++k)
  {
    for (int j = 0; j < Size[1]; ++j)
    {
      for (int i = 0; i < Size[0]; ++i, ++point)
      {
        const Vec3d x(i, j, k);
        for (int component = 0; component < 3; ++component)
        {
          values[3 * point + component] = static_cast<float>(
            Amplitude * std::sin(glm::dot(WaveVectors[component], x) + Phases[component]));
        }
        field.Growth[point] = deformcast::growth(AnalyticGradient(x));
      }
    }
  }
  field.Image->GetPointData()->SetVectors(displacement);
  return field;
}

double BestSeconds(int repetitions, const std::function<void()>& run)
{
  double best = 1e300;
  for (int repetition = 0; repetition < repetitions; ++repetition)
  {
    const auto start = std::chrono::steady_clock::now();
    run();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count());
  }
  return best;
}

struct GrowthError
{
  double Max = 0.0;
  double Mean = 0.0;
  double InteriorMax = 0.0;
};

GrowthError CompareGrowth(const Field& field, const std::function<double(vtkIdType)>& growthAt)
{
  GrowthError error;
  vtkIdType point = 0;
  for (int k = 0; k < Size[2]; ++k)
  {
    for (int j = 0; j < Size[1]; ++j)
    {
      for (int i = 0; i < Size[0]; ++i, ++point)
      {
        const double difference = std::abs(growthAt(point) - field.Growth[point]);
        error.Max = std::max(error.Max, difference);
        error.Mean += difference;
        const bool interior = std::min({ i, j, k, Size[0] - 1 - i, Size[1] - 1 - j,
                                Size[2] - 1 - k }) >= InteriorMargin;
        if (interior)
        {
          error.InteriorMax = std::max(error.InteriorMax, difference);
        }
      }
    }
  }
  error.Mean /= static_cast<double>(point);
  return error;
}

void PrintRow(const char* method, const std::string& scale, double seconds,
  const GrowthError& error, double floorSeconds)
{
  std::printf("%-28s %-10s %10.4f %9.2f %12.3e %12.3e %12.3e\n", method, scale.c_str(), seconds,
    seconds / floorSeconds, error.Max, error.Mean, error.InteriorMax);
}

std::string Format(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

double MemcpySeconds(size_t bytes, int repetitions)
{
  std::vector<char> source(bytes, 1);
  std::vector<char> destination(bytes, 0);
  return BestSeconds(repetitions, [&] { std::memcpy(destination.data(), source.data(), bytes); });
}
}

int main(int argc, char* argv[])
{
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const Field field = MakeField();
  const vtkIdType points = field.Image->GetNumberOfPoints();

  // The filter reads 3 floats per voxel and writes Magnitude, Determinant,
  // Growth (float) and FoldMask (1 byte).
  const size_t bytes = static_cast<size_t>(points) * (3 * sizeof(float) + 3 * sizeof(float) + 1);
  const double floorSeconds = MemcpySeconds(bytes, repetitions);

  std::printf(
    "grid %d x %d x %d (%lld voxels), float input, float output, %d threads (%s), best of %d\n",
    Size[0], Size[1], Size[2], static_cast<long long>(points),
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), repetitions);
  std::printf(
    "growth error against the analytic growth; interior = voxels >= %d from every face\n\n",
    InteriorMargin);
  std::printf("%-28s %-10s %10s %9s %12s %12s %12s\n", "method", "scale", "seconds", "x memcpy",
    "max |err|", "mean |err|", "interior max");
  PrintRow("memcpy (in + out bytes)", Format(bytes / 1e6) + " MB", floorSeconds, GrowthError(),
    floorSeconds);

  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field.Image);
  const auto runMeasures = [&](const char* method, const std::string& scale)
  {
    const double seconds = BestSeconds(repetitions,
      [&]
      {
        measures->Modified();
        measures->Update();
      });
    vtkDataArray* growth =
      measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::GrowthArrayName());
    PrintRow(method, scale, seconds,
      CompareGrowth(field, [growth](vtkIdType point) { return growth->GetComponent(point, 0); }),
      floorSeconds);
    return seconds;
  };

  measures->SetDerivativeMethodToCentralDifferences();
  double centralUnitSeconds = 0.0;
  for (double h : { 1.0, 1.5, 2.0, 4.0 })
  {
    measures->SetScale(h);
    const double seconds = runMeasures("central differences", "h=" + Format(h));
    centralUnitSeconds = h == 1.0 ? seconds : centralUnitSeconds;
  }
  // Each row re-executes one filter, which writes into the arrays of its
  // last execution, as the memcpy writes into a buffer it has touched. A
  // filter's first execution allocates them: fresh pages, which the kernel
  // faults in and zeroes, at a cost that depends on whether it has 2 MiB
  // pages to hand out.
  double firstExecution[2] = { 1e300, 0.0 }; // best, worst
  for (int repetition = 0; repetition < repetitions; ++repetition)
  {
    vtkNew<vtkDeformationMeasures> fresh;
    fresh->SetInputData(field.Image);
    const double seconds = BestSeconds(1, [&] { fresh->Update(); });
    firstExecution[0] = std::min(firstExecution[0], seconds);
    firstExecution[1] = std::max(firstExecution[1], seconds);
  }

  measures->SetDerivativeMethodToGaussian();
  std::vector<double> gaussianSeconds;
  for (double sigma : { 1.0, 2.0, 4.0, 8.0 })
  {
    measures->SetSigma(sigma, sigma, sigma);
    gaussianSeconds.push_back(runMeasures("gaussian", "sigma=" + Format(sigma)));
  }

  // vtkGradientFilter's gradient tuple is row-major: entry 3 c + a = du_c/dx_a.
  vtkNew<vtkGradientFilter> gradientFilter;
  gradientFilter->SetInputData(field.Image);
  gradientFilter->SetInputScalars(vtkDataObject::FIELD_ASSOCIATION_POINTS, "Displacement");
  gradientFilter->SetResultArrayName("Gradient");
  std::vector<double> gradientDeterminant(points);
  const double gradientSeconds = BestSeconds(repetitions,
    [&]
    {
      gradientFilter->Modified();
      gradientFilter->Update();
      vtkDataArray* gradient = gradientFilter->GetOutput()->GetPointData()->GetArray("Gradient");
      for (vtkIdType point = 0; point < points; ++point)
      {
        double g[9];
        gradient->GetTuple(point, g);
        g[0] += 1.0;
        g[4] += 1.0;
        g[8] += 1.0;
        gradientDeterminant[point] = g[0] * (g[4] * g[8] - g[5] * g[7]) -
          g[1] * (g[3] * g[8] - g[5] * g[6]) + g[2] * (g[3] * g[7] - g[4] * g[6]);
      }
    });
  PrintRow("vtkGradientFilter + det", "h=1", gradientSeconds,
    CompareGrowth(field,
      [&](vtkIdType point)
      { return deformcast::growthFromDeterminantMinusOne(gradientDeterminant[point] - 1.0); }),
    floorSeconds);

  std::printf("\nratios\n");
  std::printf("  vtkGradientFilter + det / central h=1 : %7.2f  (target >= 10)\n",
    gradientSeconds / centralUnitSeconds);
  std::printf("  central h=1 / memcpy floor            : %7.2f  (target <= 3)\n",
    centralUnitSeconds / floorSeconds);
  std::printf("  central h=1, a fresh filter's first execution / memcpy floor: best %.2f, worst "
              "%.2f of %d\n",
    firstExecution[0] / floorSeconds, firstExecution[1] / floorSeconds, repetitions);
  const double sigmas[4] = { 1.0, 2.0, 4.0, 8.0 };
  for (int index = 1; index < 4; ++index)
  {
    const double taps = 2.0 * std::ceil(3.0 * sigmas[index]) + 1.0;
    std::printf(
      "  gaussian sigma=%g / sigma=1            : %7.2f  (taps ratio %.2f; cubic would be %.0f)\n",
      sigmas[index], gaussianSeconds[index] / gaussianSeconds[0], taps / 7.0,
      std::pow(taps / 7.0, 3.0));
  }
  return EXIT_SUCCESS;
}
