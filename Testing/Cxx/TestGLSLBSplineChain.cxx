// The exact B-spline chain evaluated by the GPU code path (bspline_chain.glsl
// with bspline_sample_nodes.glsl, and bspline_sample_filtered.glsl for the
// cubic, run by the GLSL harness at random points, BSplineKernel.comp)
// against the CPU: the chain as VTK composes it (vtkGeneralTransform of
// vtkTransform and vtkDeformationBSplineTransform, its own derivative) and
// its twin vtkDeformationBSplineChain. The coefficient grid is rotated,
// anisotropic and offset (first node at index (1, 2, 0)), the field grid
// that the shader's texture coordinates belong to is rotated otherwise and
// reaches beyond the B-spline's domain, for spline orders 1 to 3, a
// B-spline alone, elastix's affine then B-spline, ITK's B-spline then
// affine, and NiftyReg's clamped border. The uniforms are those the mapper
// composes (vtkDeformationBSplineTexture::ComposeUniforms).
#include "DeformCastGlslHarness.h"
#include "DeformCastTesting.h"
#include "vtkDeformationBSplineChain.h"
#include "vtkDeformationBSplineTexture.h"
#include "vtkDeformationBSplineTransform.h"

#include <vtkDoubleArray.h>
#include <vtkGeneralTransform.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace
{
void Rotate(vtkImageData* grid, double degrees, double x, double y, double z)
{
  vtkNew<vtkTransform> rotation;
  rotation->RotateWXYZ(degrees, x, y, z);
  double matrix[3][3];
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      matrix[row][column] = rotation->GetMatrix()->GetElement(row, column);
    }
  }
  grid->SetDirectionMatrix(&matrix[0][0]);
}

/// 9 x 10 x 8 nodes from index (1, 2, 0), 6 x 5 x 7 mm apart, rotated,
/// random coefficients within 2.5 mm.
vtkSmartPointer<vtkImageData> MakeCoefficients(vtkMinimalStandardRandomSequence* random)
{
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetExtent(1, 9, 2, 11, 0, 7);
  grid->SetSpacing(6.0, 5.0, 7.0);
  grid->SetOrigin(-20.0, -30.0, -25.0);
  Rotate(grid, 25.0, 1.0, 2.0, 2.0);
  vtkNew<vtkDoubleArray> values;
  values->SetNumberOfComponents(3);
  values->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    values->SetValue(i, random->GetNextRangeValue(-2.5, 2.5));
  }
  grid->GetPointData()->SetVectors(values);
  return grid;
}

/// The field grid whose texture coordinates the shader is given: larger
/// than the B-spline's domain, rotated about another axis.
vtkSmartPointer<vtkImageData> MakeFieldGrid()
{
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetExtent(-3, 30, 2, 35, 0, 27);
  grid->SetSpacing(1.6, 1.3, 1.9);
  grid->SetOrigin(-25.0, -20.0, -30.0);
  Rotate(grid, -15.0, 2.0, -1.0, 1.0);
  return grid;
}

vtkSmartPointer<vtkTransform> MakeAffine(double scale)
{
  auto affine = vtkSmartPointer<vtkTransform>::New();
  affine->Translate(4.0, -3.0, 2.5);
  affine->RotateWXYZ(12.0, 0.2, 1.0, 0.4);
  affine->Scale(scale, 1.0 / scale, 1.05);
  return affine;
}

struct ChainCase
{
  std::string Name;
  int Order;
  bool Clamp;
  int Affine; // 0: none, 1: before the B-spline (elastix), 2: after it (ITK)
  bool Filtered;
};

/// The chain's points: T = post(bspline(pre(x))).
vtkSmartPointer<vtkGeneralTransform> MakeChain(vtkDeformationBSplineTransform* bspline, int affine)
{
  auto chain = vtkSmartPointer<vtkGeneralTransform>::New();
  chain->PostMultiply();
  if (affine == 1)
  {
    chain->Concatenate(MakeAffine(1.15));
  }
  chain->Concatenate(bspline);
  if (affine == 2)
  {
    chain->Concatenate(MakeAffine(0.9));
  }
  chain->Update();
  return chain;
}

void WriteRaw(const std::string& path, const float* values, size_t count)
{
  std::ofstream(path, std::ios::binary)
    .write(reinterpret_cast<const char*>(values), count * sizeof(float));
}

/// Runs one case; the largest errors of u (mm) and du/dx against VTK's chain.
bool RunCase(const std::string& harness, const std::string& kernel, const std::string& work,
  const ChainCase& c, vtkMinimalStandardRandomSequence* random, double errors[2])
{
  vtkSmartPointer<vtkImageData> coefficients = MakeCoefficients(random);
  vtkNew<vtkDeformationBSplineTransform> bspline;
  bspline->SetCoefficients(coefficients);
  bspline->SetSplineOrder(c.Order);
  bspline->SetBorderMode(
    c.Clamp ? vtkDeformationBSplineTransform::CLAMP : vtkDeformationBSplineTransform::ZERO);
  vtkSmartPointer<vtkGeneralTransform> chain = MakeChain(bspline, c.Affine);
  vtkNew<vtkDeformationBSplineChain> split;
  DC_CHECK(split->SetTransform(chain));
  vtkSmartPointer<vtkImageData> field = MakeFieldGrid();
  vtkDeformationBSplineTexture::ChainUniforms uniforms;
  vtkDeformationBSplineTexture::ComposeUniforms(split, field, uniforms);

  const std::string tag = work + "/bspline-" + c.Name;
  std::vector<float> packed;
  packed.insert(packed.end(), uniforms.FieldTextureToIndex, uniforms.FieldTextureToIndex + 16);
  packed.insert(packed.end(), uniforms.IndexPerPhysical, uniforms.IndexPerPhysical + 9);
  packed.insert(packed.end(), uniforms.PostMatrix, uniforms.PostMatrix + 9);
  packed.insert(packed.end(), uniforms.LinearGradient, uniforms.LinearGradient + 9);
  packed.insert(packed.end(), uniforms.LinearDisplacement, uniforms.LinearDisplacement + 16);
  WriteRaw(tag + "-uniforms.raw", packed.data(), packed.size());
  std::vector<float> nodes(3 * coefficients->GetNumberOfPoints());
  vtkDataArray* values = coefficients->GetPointData()->GetVectors();
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    nodes[i] = static_cast<float>(values->GetComponent(vtkIdType(i / 3), int(i % 3)));
  }
  WriteRaw(tag + "-coefficients.raw", nodes.data(), nodes.size());

  const int count = 4000;
  int dimensions[3];
  field->GetDimensions(dimensions);
  std::vector<float> points(3 * count);
  for (int i = 0; i < 3 * count; ++i)
  {
    const double n = dimensions[i % 3];
    points[i] = static_cast<float>(random->GetNextRangeValue(0.5 / n, 1.0 - 0.5 / n));
  }
  WriteRaw(tag + "-points.raw", points.data(), points.size());
  const std::string shader = tag + ".glsl";
  std::string error;
  std::ofstream(shader) << vtkDeformationShaderLibrary::Compose(
    { "bspline_chain.glsl",
      c.Filtered ? "bspline_sample_filtered.glsl" : "bspline_sample_nodes.glsl" },
    &error);
  int size[3];
  coefficients->GetDimensions(size);
  const std::string command = DeformCastQuoted(harness) + " --bspline " + DeformCastQuoted(shader) +
    " " + DeformCastQuoted(kernel) + " " + DeformCastQuoted(tag + "-coefficients.raw") + " " +
    std::to_string(size[0]) + " " + std::to_string(size[1]) + " " + std::to_string(size[2]) + " " +
    std::to_string(c.Order) + " " + (c.Clamp ? "1" : "0") + " " +
    DeformCastQuoted(tag + "-uniforms.raw") + " " + DeformCastQuoted(tag + "-points.raw") + " " +
    std::to_string(count) + " " + DeformCastQuoted(tag + "-out.raw");
  if (std::system(command.c_str()) != 0)
  {
    std::cerr << "harness failed: " << command << "\n";
    return false;
  }
  std::vector<float> results(12 * count);
  std::ifstream(tag + "-out.raw", std::ios::binary)
    .read(reinterpret_cast<char*>(results.data()), results.size() * sizeof(float));

  errors[0] = errors[1] = 0.0;
  double twinError = 0.0;
  int inside = 0;
  for (int p = 0; p < count; ++p)
  {
    // Texture coordinate f of voxel i is (i + 0.5) / N: the continuous index
    // from the first voxel, then VTK's own index-to-physical map.
    double index[3], x[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      index[axis] = points[3 * p + axis] * dimensions[axis] - 0.5 + field->GetExtent()[2 * axis];
    }
    field->TransformContinuousIndexToPhysicalPoint(index, x);
    double moved[3], jacobian[3][3], twinU[3], twinGradient[3][3];
    chain->InternalTransformDerivative(x, moved, jacobian);
    split->ChainDisplacement(x, twinU);
    split->ChainDisplacementGradient(x, twinGradient);
    double y[3];
    MakeAffine(1.15)->TransformPoint(x, y);
    inside += bspline->IsInside(c.Affine == 1 ? y : x) ? 1 : 0;
    const float* gpu = &results[12 * p];
    for (int i = 0; i < 3; ++i)
    {
      const double u = moved[i] - x[i];
      errors[0] = std::max(errors[0], std::abs(gpu[i] - u));
      twinError = std::max(twinError, std::abs(twinU[i] - u));
      for (int j = 0; j < 3; ++j)
      {
        const double du = jacobian[i][j] - (i == j ? 1.0 : 0.0);
        // Column j of du/dx, row i.
        errors[1] = std::max(errors[1], std::abs(gpu[3 + 3 * j + i] - du));
        twinError = std::max(twinError, std::abs(twinGradient[i][j] - du));
      }
    }
  }
  std::cout << c.Name << ": " << inside << " of " << count
            << " points inside the B-spline's domain; GPU error: u " << errors[0] << " mm, du/dx "
            << errors[1] << "; CPU twin " << twinError << "\n";
  DC_CHECK(twinError < 1e-12);
  DC_CHECK(c.Clamp || (inside > count / 10 && inside < count * 9 / 10));
  return true;
}
}

int TestGLSLBSplineChain(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestGLSLBSplineChain HARNESS KERNEL WORKDIR\n";
    return 1;
  }
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(27);
  const std::vector<ChainCase> cases = {
    { "order1", 1, false, 0, false },
    { "order2", 2, false, 0, false },
    { "order3", 3, false, 0, false },
    { "elastix-affine-then-order3", 3, false, 1, false },
    { "elastix-affine-then-order2", 2, false, 1, false },
    { "itk-order3-then-affine", 3, false, 2, false },
    { "itk-order1-then-affine", 1, false, 2, false },
    { "niftyreg-clamped-order3", 3, true, 0, false },
    { "filtered-order3", 3, false, 0, true },
    { "filtered-elastix-affine-then-order3", 3, false, 1, true },
    { "filtered-niftyreg-clamped-order3", 3, true, 2, true },
  };
  for (const ChainCase& c : cases)
  {
    double errors[2];
    DC_CHECK(RunCase(argv[1], argv[2], argv[3], c, random, errors));
    // Float round-off: positions of tens of mm, coefficients of 2.5 mm.
    // Filtered reads carry the filtering unit's weights (exact on llvmpipe).
    const double tolerance = c.Filtered ? 2e-4 : 2e-5;
    DC_CHECK(errors[0] < 10.0 * tolerance);
    DC_CHECK(errors[1] < tolerance);
  }
  return deformcast_testing::Result();
}
