// Contourness evaluated by the GPU code path (static_context.glsl's
// contournessAt and the scalar texture, gradient and camera functions it
// calls, run by the GLSL harness at every voxel with VTK's ray-caster
// names set as VTK sets them) equals vtkDeformationContourness to 5e-6
// (float against double; c itself reaches about 0.3 here), for a
// perspective camera close to the volume and for a parallel one, kappa 1
// and 4, on an anisotropic, rotated, shifted grid whose boundaries matter.
// Also as a piece of a distributed volume draws it: VTK's scale and bias
// normalise to the piece's own range, and the mapper's renormalisation to
// the whole range (SetScalarContextRange) gives the whole's contourness.
#include "DeformCastTesting.h"
#include "vtkDeformationContourness.h"
#include "vtkDeformationRaycasterInterface.h"
#include "vtkDeformationShaderLibrary.h"
#include "vtkDeformationVolumeMapper.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// Two soft-edged ellipsoids of different brightness, one inside the other.
vtkSmartPointer<vtkImageData> MakeScalar()
{
  auto scalar = vtkSmartPointer<vtkImageData>::New();
  scalar->SetDimensions(22, 18, 14);
  scalar->SetSpacing(1.1, 0.8, 1.7);
  scalar->SetOrigin(-4.0, 3.0, 7.0);
  const double c = std::cos(0.4), s = std::sin(0.4), cx = std::cos(0.25), sx = std::sin(0.25);
  const double direction[9] = { c, -s * cx, s * sx, s, c * cx, -c * sx, 0.0, sx, cx };
  scalar->SetDirectionMatrix(direction);
  vtkNew<vtkFloatArray> values;
  values->SetName("anatomy");
  values->SetNumberOfTuples(scalar->GetNumberOfPoints());
  double center[3];
  scalar->TransformContinuousIndexToPhysicalPoint(10.5, 8.5, 6.5, center);
  for (vtkIdType id = 0; id < scalar->GetNumberOfPoints(); ++id)
  {
    double x[3];
    scalar->GetPoint(id, x);
    const double r[3] = { (x[0] - center[0]) / 9.0, (x[1] - center[1]) / 6.0,
      (x[2] - center[2]) / 8.0 };
    const double radius = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double outer = 1.0 / (1.0 + std::exp((radius - 1.0) / 0.08));
    const double inner = 1.0 / (1.0 + std::exp((radius - 0.5) / 0.06));
    values->SetValue(id, static_cast<float>(20.0 + 60.0 * outer + 100.0 * inner));
  }
  scalar->GetPointData()->SetScalars(values);
  return scalar;
}

std::string Quoted(const std::string& text)
{
  return "'" + text + "'";
}

std::string Number(double value)
{
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

struct Camera
{
  double Eye[3];
  double View[3];
  bool Parallel;
};

/// VTK's in_volume_scale and in_volume_bias for a volume of range @a range,
/// and the mapper's renormalisation of it.
struct Normalisation
{
  double Scale;
  double Bias;
  double Renormalisation[2];
};

bool RunHarness(char* argv[], vtkImageData* scalar, const Camera& camera, double kappa,
  const Normalisation& normalisation, std::vector<float>& results)
{
  const std::string work = argv[4];
  const std::string shaderPath = work + "/contourness.glsl";
  const std::string scalarPath = work + "/contourness-scalar.raw";
  const std::string outputPath = work + "/contourness-gpu.raw";
  // The stand-in for VTK's names, the code, and the eye position defined
  // from what the stand-in declares, as the mapper completes VTK's shader.
  std::ostringstream standIn;
  standIn << std::ifstream(argv[2]).rdbuf();
  std::string error;
  std::string shader = standIn.str() +
    vtkDeformationShaderLibrary::Compose({ "static_context.glsl", "scalar_gradient.glsl" }, &error);
  if (!error.empty() || !vtkDeformationRaycasterInterface::Complete(shader, &error))
  {
    std::cerr << argv[2] << ": " << error << "\n";
    return false;
  }
  std::ofstream(shaderPath) << shader;
  auto values = vtkFloatArray::SafeDownCast(scalar->GetPointData()->GetScalars());
  std::ofstream(scalarPath, std::ios::binary)
    .write(
      reinterpret_cast<const char*>(values->GetPointer(0)), values->GetDataSize() * sizeof(float));

  // VTK's ip_inverseTextureDataAdjusted for point data: grid point i of N
  // at texture coordinate (i + 0.5) / N.
  int dimensions[3];
  scalar->GetDimensions(dimensions);
  vtkNew<vtkMatrix4x4> toTexture;
  toTexture->DeepCopy(scalar->GetPhysicalToIndexMatrix());
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      toTexture->SetElement(row, column,
        (toTexture->GetElement(row, column) + (column == 3 ? 0.5 : 0.0)) / dimensions[row]);
    }
  }
  std::string command = Quoted(argv[1]) + " --contourness " + Quoted(shaderPath) + " " +
    Quoted(argv[3]) + " " + Quoted(scalarPath);
  for (int k = 0; k < 3; ++k)
  {
    command += " " + std::to_string(dimensions[k]);
  }
  for (int column = 0; column < 4; ++column)
  {
    for (int row = 0; row < 4; ++row)
    {
      command += " " + Number(toTexture->GetElement(row, column));
    }
  }
  command += " " + Number(normalisation.Scale) + " " + Number(normalisation.Bias) + " " +
    Number(normalisation.Renormalisation[0]) + " " + Number(normalisation.Renormalisation[1]);
  for (double value : camera.Eye)
  {
    command += " " + Number(value);
  }
  for (double value : camera.View)
  {
    command += " " + Number(value);
  }
  command +=
    std::string(camera.Parallel ? " 1 " : " 0 ") + Number(kappa) + " " + Quoted(outputPath);
  if (std::system(command.c_str()) != 0)
  {
    std::cerr << "harness failed: " << command << "\n";
    return false;
  }
  results.assign(scalar->GetNumberOfPoints(), 0.0f);
  std::ifstream(outputPath, std::ios::binary)
    .read(reinterpret_cast<char*>(results.data()), results.size() * sizeof(float));
  return true;
}

Normalisation VolumeNormalisation(vtkImageData* volume)
{
  double range[2];
  volume->GetPointData()->GetScalars()->GetRange(range);
  Normalisation normalisation;
  normalisation.Scale = 1.0 / (range[1] - range[0]);
  normalisation.Bias = -range[0] * normalisation.Scale;
  normalisation.Renormalisation[0] = 1.0;
  normalisation.Renormalisation[1] = 0.0;
  return normalisation;
}

/// A piece's (the inner ellipsoid's box, whose range is narrower than the
/// whole's), renormalised by the mapper to the whole's range.
Normalisation PieceNormalisation(vtkImageData* scalar)
{
  vtkNew<vtkImageData> piece;
  piece->DeepCopy(scalar);
  const int inner[6] = { 8, 13, 6, 11, 4, 9 };
  piece->Crop(inner);
  Normalisation normalisation = VolumeNormalisation(piece);
  double whole[2];
  scalar->GetPointData()->GetScalars()->GetRange(whole);
  vtkNew<vtkDeformationVolumeMapper> mapper;
  mapper->SetInputData(piece);
  mapper->GetInputAlgorithm()->Update();
  mapper->AutomaticScalarContextRangeOff();
  mapper->SetScalarContextRange(whole);
  mapper->GetScalarContextRenormalisation(normalisation.Renormalisation);
  return normalisation;
}
}

int TestGLSLContourness(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::cerr << "usage: TestGLSLContourness HARNESS INTERFACE KERNEL WORKDIR\n";
    return 1;
  }
  vtkSmartPointer<vtkImageData> scalar = MakeScalar();
  const Camera cameras[2] = { { { 40.0, -25.0, 30.0 }, { 0.0, 0.0, 0.0 }, false },
    { { 0.0, 0.0, 0.0 }, { -0.3, 0.5, -0.8 }, true } };
  const Normalisation whole = VolumeNormalisation(scalar);
  const Normalisation piece = PieceNormalisation(scalar);
  std::cout << "piece: renormalisation " << piece.Renormalisation[0] << ", "
            << piece.Renormalisation[1] << "\n";
  DC_CHECK(std::abs(piece.Renormalisation[0] - 1.0) > 0.1);
  for (const Camera& camera : cameras)
  {
    for (double kappa : { 1.0, 4.0 })
    {
      for (const Normalisation* normalisation : { &whole, &piece })
      {
        std::vector<float> gpu;
        DC_CHECK(RunHarness(argv, scalar, camera, kappa, *normalisation, gpu));
        vtkNew<vtkDeformationContourness> cpu;
        cpu->SetInputData(scalar);
        cpu->SetSharpness(kappa);
        cpu->SetParallelProjection(camera.Parallel);
        cpu->SetCameraPosition(camera.Eye[0], camera.Eye[1], camera.Eye[2]);
        cpu->SetViewDirection(camera.View[0], camera.View[1], camera.View[2]);
        cpu->Update();
        vtkDataArray* expected = cpu->GetOutput()->GetPointData()->GetArray(
          vtkDeformationContourness::ContournessArrayName());
        double worst = 0.0, largest = 0.0;
        for (vtkIdType i = 0; i < scalar->GetNumberOfPoints(); ++i)
        {
          worst = std::max(worst, std::abs(gpu[i] - expected->GetComponent(i, 0)));
          largest = std::max(largest, expected->GetComponent(i, 0));
        }
        std::cout << (camera.Parallel ? "parallel" : "perspective") << ", kappa " << kappa
                  << (normalisation == &piece ? ", piece" : ", whole")
                  << ": max |c_gpu - c_cpu| = " << worst << ", max c = " << largest << "\n";
        DC_CHECK_NEAR(worst, 0.0, 5e-6);
        // The scalar must exercise contourness, not agree on zeros.
        DC_CHECK(largest > 0.05);
      }
    }
  }
  return deformcast_testing::Result();
}
