// The measure texture of Gaussian-derivative growth: built on the CPU by
// vtkDeformationMeasures (what the mapper does) or on the GPU by compute
// shaders (deformcast-gaussian-gpu, headless OSMesa or EGL), on the 181 x 217 x 181 grid,
// in one run, with the largest difference between the two.
//   BenchmarkGaussianMeasures build/bin/deformcast-gaussian-gpu WORKDIR
#include "vtkDeformationMeasures.h"
#include "vtkDeformationShaderLibrary.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTimerLog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: BenchmarkGaussianMeasures GPU_PROGRAM WORKDIR\n");
    return 2;
  }
  const std::string gpuProgram = argv[1], work = argv[2];
  vtkNew<vtkSyntheticDeformationSource> source;
  source->SetDimensions(181, 217, 181);
  const double grow[3] = { 70, 90, 90 }, shrink[3] = { 110, 120, 90 }, twist[3] = { 90, 150, 90 };
  const double axis[3] = { 0, 0, 1 };
  source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, grow, 0.2, 15.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::SINK, shrink, 0.2, 12.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::ROTATION, twist, 0.4, 20.0, axis);
  source->Update();
  vtkImageData* field = source->GetOutput();
  auto u = vtkAOSDataArrayTemplate<float>::FastDownCast(field->GetPointData()->GetVectors());
  const std::string growthPath = work + "/gaussian-growth.glsl";
  std::string error;
  std::ofstream(growthPath) << vtkDeformationShaderLibrary::Compose({ "growth.glsl" }, &error);
  const std::string fieldPath = work + "/gaussian-field.raw";
  const std::string resultPath = work + "/gaussian-growth.raw";
  std::ofstream(fieldPath, std::ios::binary)
    .write(reinterpret_cast<const char*>(u->GetPointer(0)), u->GetDataSize() * sizeof(float));

  std::printf("Gaussian-derivative growth, 181 x 217 x 181, truncation 3 sigma\n");
  std::printf("%-8s %12s %12s %12s %12s %18s\n", "sigma", "CPU s", "GPU upload", "GPU compute",
    "GPU readback", "max |g_cpu-g_gpu|");
  for (double sigma : { 1.0, 2.0, 4.0 })
  {
    vtkNew<vtkDeformationMeasures> measures;
    measures->SetInputData(field);
    measures->SetDerivativeMethodToGaussian();
    measures->SetSigma(sigma, sigma, sigma);
    double cpu = 1e30;
    for (int repeat = 0; repeat < 2; ++repeat)
    {
      measures->Modified();
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      measures->Update();
      timer->StopTimer();
      cpu = std::min(cpu, timer->GetElapsedTime());
    }

    const std::string reportPath = work + "/gaussian-gpu.txt";
    char command[4096];
    std::snprintf(command, sizeof(command),
      "'%s' '%s' '%s' 181 217 181 %g %g %g 3 1 0 0 0 1 0 0 0 1 '%s' > '%s'", gpuProgram.c_str(),
      growthPath.c_str(), fieldPath.c_str(), sigma, sigma, sigma, resultPath.c_str(),
      reportPath.c_str());
    if (std::system(command) != 0)
    {
      std::fprintf(stderr, "the GPU program failed: %s\n", command);
      return 1;
    }
    double upload = 0, compute = 0, readback = 0;
    std::ifstream report(reportPath);
    std::string line;
    std::getline(report, line);
    std::sscanf(line.c_str(), "upload_seconds=%lf compute_seconds=%lf readback_seconds=%lf",
      &upload, &compute, &readback);

    std::vector<float> gpu(field->GetNumberOfPoints());
    std::ifstream(resultPath, std::ios::binary)
      .read(reinterpret_cast<char*>(gpu.data()), gpu.size() * sizeof(float));
    vtkDataArray* growth =
      measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::GrowthArrayName());
    double worst = 0.0;
    for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
    {
      worst = std::max(worst, std::abs(gpu[i] - growth->GetComponent(i, 0)));
    }
    std::printf(
      "%-8g %12.3f %12.3f %12.3f %12.3f %18.2e\n", sigma, cpu, upload, compute, readback, worst);
  }
  return 0;
}
