// Stripes and lighting evaluated by the GPU code path (Shaders/ functions,
// run by the GLSL harness at every voxel, SurfaceKernel.comp) equal their
// CPU twins in DeformationMath.h, with the normal the focus's gradient of
// |u| on an anisotropic grid: the closest axis plane exactly (away from
// ties), the stripe coverage and the angle to the surface to 2e-3, the lit
// colour to 1e-3.
#include "DeformCastTesting.h"
#include "DeformationMath.h"
#include "vtkDeformationRaycasterInterface.h"
#include "vtkDeformationShaderLibrary.h"
#include "vtkSyntheticDeformationSource.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using dvec3 = glm::dvec3;
const int Size[3] = { 24, 20, 16 };
const double Spacing[3] = { 1.2, 0.9, 2.0 };

std::string Quoted(const std::string& text)
{
  return "'" + text + "'";
}

/// |u| at voxel (i, j, k), clamped into the grid as the texture clamps.
double MagnitudeAt(vtkDataArray* u, int i, int j, int k)
{
  i = std::clamp(i, 0, Size[0] - 1);
  j = std::clamp(j, 0, Size[1] - 1);
  k = std::clamp(k, 0, Size[2] - 1);
  double value[3];
  u->GetTuple(i + Size[0] * (j + Size[1] * k), value);
  return glm::length(dvec3(value[0], value[1], value[2]));
}
}

int TestGLSLSurfaces(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestGLSLSurfaces HARNESS KERNEL WORKDIR\n";
    return 1;
  }
  vtkNew<vtkSyntheticDeformationSource> source;
  source->SetDimensions(Size[0], Size[1], Size[2]);
  source->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  const double center[3] = { 14.0, 8.5, 15.0 };
  const double axis[3] = { 0.3, 0.2, 1.0 };
  source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, center, 0.3, 6.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::ROTATION, center, 0.4, 8.0, axis);
  source->Update();
  vtkDataArray* u = source->GetOutput()->GetPointData()->GetVectors();
  vtkNew<vtkFloatArray> floats;
  floats->DeepCopy(u);

  const std::string work = argv[3];
  const std::string shaderPath = work + "/surfaces.glsl";
  const std::string fieldPath = work + "/surfaces-field.raw";
  const std::string outputPath = work + "/surfaces-out.raw";
  std::string error;
  // The harness has no ray caster: the view direction's two names stand in
  // (the eye at the origin), completed as the mapper completes VTK's shader.
  std::string shader = "uniform vec3 in_eyePosObjs[1];\n"
                       "vec3 computeRayDirection() { return vec3(0.0, 0.0, -1.0); }\n" +
    vtkDeformationShaderLibrary::Compose(
      { "fold_flag_off.glsl", "fold_criterion_central.glsl", "focus_magnitude.glsl",
        "focus_gradient.glsl", "stripes.glsl", "lighting.glsl" },
      &error);
  DC_CHECK(error.empty() && vtkDeformationRaycasterInterface::Complete(shader, &error));
  std::ofstream(shaderPath) << shader;
  std::ofstream(fieldPath, std::ios::binary)
    .write(reinterpret_cast<const char*>(floats->GetPointer(0)),
      floats->GetDataSize() * sizeof(float));
  std::ostringstream command;
  command.precision(17);
  command << Quoted(argv[1]) << " " << Quoted(shaderPath) << " " << Quoted(argv[2]) << " "
          << Quoted(fieldPath) << " " << Size[0] << " " << Size[1] << " " << Size[2] << " 1";
  // The column-major physical-to-index matrix of an axis-aligned grid.
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      command << " " << (row == column ? 1.0 / Spacing[column] : 0.0);
    }
  }
  command << " " << Quoted(outputPath);
  DC_CHECK(std::system(command.str().c_str()) == 0);
  const vtkIdType voxels = Size[0] * Size[1] * Size[2];
  std::vector<float> gpu(4 * voxels, -1.0f);
  std::ifstream(outputPath, std::ios::binary)
    .read(reinterpret_cast<char*>(gpu.data()), gpu.size() * sizeof(float));

  double worstCoverage = 0.0, worstAngle = 0.0, worstLit = 0.0, largestCoverage = 0.0;
  int compared = 0, axisMismatches = 0;
  for (int k = 0; k < Size[2]; ++k)
  {
    for (int j = 0; j < Size[1]; ++j)
    {
      for (int i = 0; i < Size[0]; ++i)
      {
        const dvec3 indexGradient(
          0.5 * (MagnitudeAt(u, i + 1, j, k) - MagnitudeAt(u, i - 1, j, k)),
          0.5 * (MagnitudeAt(u, i, j + 1, k) - MagnitudeAt(u, i, j - 1, k)),
          0.5 * (MagnitudeAt(u, i, j, k + 1) - MagnitudeAt(u, i, j, k - 1)));
        const dvec3 normal =
          indexGradient / dvec3(Spacing[0], Spacing[1], Spacing[2]);
        dvec3 sizes = glm::abs(normal);
        std::sort(&sizes[0], &sizes[0] + 3);
        if (!(sizes[2] > 1e-6) || sizes[2] - sizes[1] < 1e-3 * sizes[2])
        {
          continue; // no surface, or two axis planes equally close
        }
        const vtkIdType id = i + Size[0] * (j + Size[1] * k);
        double value[3];
        u->GetTuple(id, value);
        const dvec3 displacement(value[0], value[1], value[2]);
        const int axisPlane = deformcast::closestAxisPlane(normal);
        const double coverage = deformcast::stripeCoverage(
          deformcast::stripeAcross(displacement, axisPlane), dvec3(i, j, k), 2.5);
        const double angle = deformcast::angleToSurface(displacement, normal);
        const dvec3 lit = deformcast::phong(dvec3(0.2, 0.5, 0.9), glm::normalize(normal),
          glm::normalize(dvec3(0.48, 0.6, 0.64)), dvec3(0.0, 0.0, 1.0),
          glm::dvec4(0.3, 0.7, 0.5, 20.0), dvec3(1.0));
        const float* sample = &gpu[4 * id];
        axisMismatches += sample[0] != axisPlane;
        worstCoverage = std::max(worstCoverage, std::abs(sample[1] - coverage));
        worstAngle = std::max(worstAngle, std::abs(sample[2] - angle));
        worstLit = std::max(worstLit, std::abs(sample[3] - lit.g));
        largestCoverage = std::max(largestCoverage, coverage);
        ++compared;
      }
    }
  }
  std::cout << compared << " voxels: " << axisMismatches << " axis planes differ, max |coverage| "
            << worstCoverage << ", max |angle| " << worstAngle << ", max |lit| " << worstLit << "\n";
  DC_CHECK(compared > voxels / 2);
  DC_CHECK(axisMismatches == 0);
  DC_CHECK(worstCoverage < 2e-3);
  DC_CHECK(worstAngle < 2e-3);
  DC_CHECK(worstLit < 1e-3);
  // Stripes and gaps both occur: the comparison is not of zeros.
  DC_CHECK(largestCoverage > 0.99);
  return deformcast_testing::Result();
}
