// A transform drawn by the mapper (SetFieldTransform): an elastix-style
// affine then cubic B-spline, its Jacobian exact at every sample
// (growth_bspline.glsl), on a 64^3 grid of 1 mm.
// - The exact path is chosen by itself (ANALYTIC, GrowthBSpline), uploads
//   the coefficients once and says so in GetDerivativeDescription.
// - It matches the growth texture computed exactly at 0.5 mm texels
//   (ANALYTIC, float texture) within 3 channel steps: the texture
//   interpolates det J - 1 between texels; the dense route (the sampled
//   field's central differences) is further off.
// - The filtered reads (Sigg & Hadwiger) give the node reads' image within
//   a step on llvmpipe, whose filtering weights are float.
// - Empty-space skipping, bounded from the coefficients, changes no pixel
//   by more than a channel step (where a skip lands between samples).
// - A chain with a dense piece falls back to the texture exact at texels,
//   with one warning; a coefficient grid beyond the GPU's 3D texture size
//   or a GPU memory limit below the textures draws nothing, with an error.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationFieldTransform.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformSampler.h"

#include <vtkGeneralTransform.h>
#include <vtkMath.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRegressionTestImage.h>
#include <vtkTextureObject.h>
#include <vtkTransform.h>

#include <algorithm>
#include <string>

namespace
{
using FocusKind = vtkDeformationShaderVariant::FocusKind;
using Property = vtkDeformationVolumeProperty;

vtkSmartPointer<vtkImageData> MakeGrid(int size, double spacing)
{
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetDimensions(size, size, size);
  grid->SetSpacing(spacing, spacing, spacing);
  return grid;
}

/// Two radial bumps, one growing and one shrinking; nodes 5 mm apart over
/// (-10, 80) mm, so that the domain covers the 64 mm grid.
vtkSmartPointer<vtkDeformationBSplineTransform> MakeBSpline(int nodes = 19)
{
  auto coefficients = vtkSmartPointer<vtkImageData>::New();
  coefficients->SetDimensions(nodes, 19, 19);
  coefficients->SetSpacing(5.0, 5.0, 5.0);
  coefficients->SetOrigin(-10.0, -10.0, -10.0);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(3);
  values->SetNumberOfTuples(coefficients->GetNumberOfPoints());
  const double centers[2][3] = { { 22.0, 34.0, 30.0 }, { 42.0, 28.0, 36.0 } };
  const double amplitudes[2] = { 0.35, -0.3 };
  for (vtkIdType node = 0; node < coefficients->GetNumberOfPoints(); ++node)
  {
    double x[3], u[3] = { 0.0, 0.0, 0.0 };
    coefficients->GetPoint(node, x);
    for (int bump = 0; bump < 2; ++bump)
    {
      const double* center = centers[bump];
      const double r2 = vtkMath::Distance2BetweenPoints(x, center);
      const double weight = amplitudes[bump] * std::exp(-r2 / (2.0 * 6.0 * 6.0));
      for (int i = 0; i < 3; ++i)
      {
        u[i] += weight * (x[i] - center[i]);
      }
    }
    values->SetTuple(node, u);
  }
  coefficients->GetPointData()->SetVectors(values);
  auto bspline = vtkSmartPointer<vtkDeformationBSplineTransform>::New();
  bspline->SetCoefficients(coefficients);
  return bspline;
}

vtkSmartPointer<vtkGeneralTransform> MakeChain(vtkAbstractTransform* nonlinear)
{
  vtkNew<vtkTransform> affine;
  affine->Translate(32.0, 32.0, 32.0);
  affine->RotateWXYZ(8.0, 0.3, 1.0, 0.2);
  affine->Scale(1.01, 0.99, 1.0);
  affine->Translate(-32.0, -32.0, -32.0);
  auto chain = vtkSmartPointer<vtkGeneralTransform>::New();
  chain->PostMultiply();
  chain->Concatenate(affine);
  chain->Concatenate(nonlinear);
  return chain;
}

int LargestDifference(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b)
{
  int largest = 0;
  for (vtkIdType i = 0; i < std::min(a->GetNumberOfValues(), b->GetNumberOfValues()); ++i)
  {
    largest = std::max(largest, std::abs(int(a->GetValue(i)) - int(b->GetValue(i))));
  }
  return largest;
}

struct TransformScene : DeformCastTestScene
{
  TransformScene()
  {
    this->Mapper->SetFieldInputData(MakeGrid(64, 1.0));
    this->ResetCamera();
    this->Renderer->GetActiveCamera()->Zoom(2.0);
  }
  vtkSmartPointer<vtkUnsignedCharArray> Draw()
  {
    this->Window->Render();
    return this->Pixels();
  }
};
}

int TestFieldTransformRendering(int argc, char* argv[])
{
  TransformScene scene;
  vtkDeformationVolumeMapper* mapper = scene.Mapper;
  vtkSmartPointer<vtkGeneralTransform> chain = MakeChain(MakeBSpline());
  mapper->SetFieldTransform(chain);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(scene.Property()->GetDerivativeMethod() == vtkDeformationMeasures::ANALYTIC);
  DC_CHECK(mapper->GetShaderVariant().Focus == FocusKind::GrowthBSpline);
  DC_CHECK(std::string(mapper->GetDerivativeDescription()).rfind("exact: ", 0) == 0);
  const int regression = vtkRegressionTestImage(scene.Window);
  DC_CHECK(regression != vtkRegressionTester::FAILED);
  vtkSmartPointer<vtkUnsignedCharArray> exact = scene.Pixels();
  scene.Renderer->GetActiveCamera()->Azimuth(0.5);
  scene.Window->Render();
  scene.Renderer->GetActiveCamera()->Azimuth(-0.5);
  DC_CHECK(mapper->GetNumberOfCoefficientUploads() == 1);
  DC_CHECK(mapper->GetNumberOfFieldUploads() == 1);
  int blocks, visible, mayFold;
  mapper->GetSkipGridCounts(blocks, visible, mayFold);
  std::cout << "skip grid: " << visible << " of " << blocks << " blocks visible\n";
  DC_CHECK(visible > 0 && visible < blocks);

  scene.Property()->EmptySpaceSkippingOff();
  const int skipping = LargestDifference(exact, scene.Draw());
  scene.Property()->EmptySpaceSkippingOn();
  scene.Property()->BSplineFilteringOn();
  vtkSmartPointer<vtkUnsignedCharArray> filtered = scene.Draw();
  DC_CHECK(mapper->GetShaderVariant().BSplineFiltered);
  const int filtering = LargestDifference(exact, filtered);
  scene.Property()->BSplineFilteringOff();

  // The texture exact at its texels, on a grid of half the spacing.
  mapper->SetFieldInputData(MakeGrid(127, 0.5));
  scene.Property()->SetGrowthStorage(Property::GROWTH_FLOAT_TEXTURE);
  vtkSmartPointer<vtkUnsignedCharArray> texels = scene.Draw();
  DC_CHECK(mapper->GetShaderVariant().Focus == FocusKind::GrowthMeasureTexture);
  DC_CHECK(std::string(mapper->GetDerivativeDescription()).rfind("exact at", 0) == 0);
  const int texture = LargestDifference(exact, texels);
  scene.Property()->SetDerivativeMethod(vtkDeformationMeasures::CENTRAL_DIFFERENCES);
  mapper->SetFieldInputData(MakeGrid(64, 1.0));
  const int dense = LargestDifference(exact, scene.Draw());
  std::cout << "largest channel differences from the exact image: without skipping " << skipping
            << ", filtered reads " << filtering << ", float texture exact at 0.5 mm texels "
            << texture << ", the dense route (central differences at 1 mm) " << dense << "\n";
  DC_CHECK(skipping <= 1);
  DC_CHECK(filtering <= 1);
  DC_CHECK(texture <= 3);
  DC_CHECK(dense > texture);

  // A dense piece: sampled, exact at the texels, said once.
  vtkNew<vtkDeformationTransformSampler> sampler;
  sampler->SetInputData(MakeGrid(64, 1.0));
  sampler->SetTransform(MakeBSpline());
  sampler->Update();
  vtkNew<vtkDeformationFieldTransform> densePiece;
  densePiece->SetDisplacementField(sampler->GetOutput());
  scene.Property()->SetGrowthStorage(Property::GROWTH_AUTOMATIC);
  vtkNew<vtkTest::ErrorObserver> warnings;
  mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  mapper->SetFieldTransform(MakeChain(densePiece));
  scene.Window->Render();
  const std::string warning = warnings->GetWarningMessage();
  scene.Window->Render();
  mapper->RemoveObserver(warnings);
  DC_CHECK(warning.find("not drawn exactly") != std::string::npos);
  DC_CHECK(warning.find("vtkDeformationFieldTransform") != std::string::npos);
  DC_CHECK(warnings->GetWarningMessage() == warning);
  DC_CHECK(mapper->GetShaderVariant().Focus == FocusKind::GrowthMeasureTexture);

  // Beyond the GPU: nothing of the field is drawn.
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(
    vtkOpenGLRenderWindow::SafeDownCast(scene.Window.Get()));
  mapper->SetFieldTransform(MakeChain(MakeBSpline(largest + 1)));
  std::string error = scene.RenderErrors();
  DC_CHECK(error.find("exceeds the GPU's largest 3D texture") != std::string::npos);
  mapper->SetFieldTransform(chain);
  mapper->SetGPUMemoryLimit(1000000);
  error = scene.RenderErrors();
  DC_CHECK(error.find("the field's textures need") != std::string::npos);
  mapper->SetGPUMemoryLimit(0);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(LargestDifference(exact, scene.Pixels()) == 0);
  return deformcast_testing::Result();
}
