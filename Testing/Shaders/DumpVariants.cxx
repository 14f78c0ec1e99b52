// deformcast-shader-variants OUTDIR [SHARD SHARDS]: renders one tiny frame
// per shader variant the mapper can produce and writes the fragment shader
// VTK compiled for it to OUTDIR/<variant>.frag, for glslangValidator. Needs
// X (Xvfb). With SHARD and SHARDS, only the variants whose index is SHARD
// modulo SHARDS: ctest runs the shards side by side.
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationShaderVariant.h"
#include "vtkDeformationVolumeMapper.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkCallbackCommand.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkVolume.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> MakeImage(int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(8, 8, 8);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(components);
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    values->SetValue(i, 0.01f * static_cast<float>(i % 17));
  }
  // u_x = -2 x folds everywhere (det J = -1), by any derivatives, and a NaN
  // is flagged by |u| too: the mapper keeps the fold variants' code, which
  // it drops where no block may fold.
  for (vtkIdType point = 0; components == 3 && point < image->GetNumberOfPoints(); ++point)
  {
    values->SetComponent(point, 0, -2.0f * static_cast<float>(point % 8));
  }
  if (components == 3)
  {
    values->SetComponent(0, 1, std::numeric_limits<float>::quiet_NaN());
  }
  if (components == 3)
  {
    image->GetPointData()->SetVectors(values);
  }
  else
  {
    image->GetPointData()->SetScalars(values);
  }
  return image;
}

/**
 * A cubic B-spline over the 8^3 grid whose coefficients alternate by 6 mm
 * along x, 2 mm apart: it folds (du_x/dx reaches -3), so the mapper keeps
 * the fold variants' code.
 */
vtkSmartPointer<vtkDeformationBSplineTransform> MakeFoldingBSpline()
{
  vtkNew<vtkImageData> nodes;
  nodes->SetDimensions(8, 8, 8);
  nodes->SetSpacing(2.0, 2.0, 2.0);
  nodes->SetOrigin(-3.0, -3.0, -3.0);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(3);
  values->SetNumberOfTuples(nodes->GetNumberOfPoints());
  values->Fill(0.0);
  for (vtkIdType node = 0; node < nodes->GetNumberOfPoints(); ++node)
  {
    values->SetComponent(node, 0, node % 2 ? 3.0 : -3.0);
  }
  nodes->GetPointData()->SetVectors(values);
  auto bspline = vtkSmartPointer<vtkDeformationBSplineTransform>::New();
  bspline->SetCoefficients(nodes);
  return bspline;
}

void Select(vtkDeformationVolumeProperty* property, const vtkDeformationShaderVariant& variant)
{
  using FocusKind = vtkDeformationShaderVariant::FocusKind;
  property->SetFocusMeasure(variant.Focus == FocusKind::Magnitude
      ? vtkDeformationVolumeProperty::MAGNITUDE
      : vtkDeformationVolumeProperty::GROWTH);
  property->SetDerivativeMethod(variant.Focus == FocusKind::GrowthMeasureTexture
      ? vtkDeformationMeasures::GAUSSIAN
      : variant.Focus == FocusKind::GrowthBSpline ? vtkDeformationMeasures::ANALYTIC
                                                  : vtkDeformationMeasures::CENTRAL_DIFFERENCES);
  property->SetBSplineFiltering(variant.BSplineFiltered);
  property->SetGrowthStorage(variant.Focus == FocusKind::GrowthCentralDifferences
      ? vtkDeformationVolumeProperty::GROWTH_LIVE
      : vtkDeformationVolumeProperty::GROWTH_AUTOMATIC);
  property->SetLimbDarkening(variant.LimbDarkening ? 0.5 : 0.0);
  property->SetShowFolds(variant.FoldFlag);
  property->SetFoldCriterion(variant.DigitalFolds ? vtkDeformationVolumeProperty::FOLD_DIGITAL
                                                  : vtkDeformationVolumeProperty::FOLD_CENTRAL);
  property->SetStaticContext(variant.StaticContext);
  property->SetOverlay(variant.Overlay);
  property->SetSmear(variant.Smear);
  property->SetScalarTransferFunction(variant.ScalarContext);
  property->SetStripes(variant.Stripes);
  property->SetLighting(variant.Lighting);
  property->SetEmptySpaceSkipping(variant.Skipping);
  property->SetScalarGradientStorage(variant.ScalarGradientTexture
      ? vtkDeformationVolumeProperty::SCALAR_GRADIENT_TEXTURE
      : vtkDeformationVolumeProperty::SCALAR_GRADIENT_LIVE);
}
}

int main(int argc, char* argv[])
{
  const int shards = argc == 4 ? std::atoi(argv[3]) : 1;
  const int shard = argc == 4 ? std::atoi(argv[2]) : 0;
  if ((argc != 2 && argc != 4) || shards < 1 || shard < 0 || shard >= shards)
  {
    std::cerr << "usage: deformcast-shader-variants OUTDIR [SHARD SHARDS]\n";
    return 2;
  }
  const std::string directory = argv[1];
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(32, 32);
  window->AddRenderer(renderer);
  int written = 0;
  const std::vector<vtkDeformationShaderVariant> variants =
    vtkDeformationShaderVariant::Enumerate();
  for (size_t index = shard; index < variants.size(); index += shards)
  {
    const vtkDeformationShaderVariant& variant = variants[index];
    vtkNew<vtkDeformationVolumeMapper> mapper;
    mapper->SetFieldInputData(MakeImage(3));
    if (variant.ScalarContext || variant.StaticContext)
    {
      mapper->SetInputData(MakeImage(1));
    }
    if (variant.Focus == vtkDeformationShaderVariant::FocusKind::GrowthBSpline)
    {
      mapper->SetFieldTransform(MakeFoldingBSpline());
    }
    Select(mapper->GetDeformationProperty(), variant);
    std::string source;
    vtkNew<vtkCallbackCommand> capture;
    capture->SetClientData(&source);
    capture->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* program)
      {
        *static_cast<std::string*>(client) =
          static_cast<vtkShaderProgram*>(program)->GetFragmentShader()->GetSource();
      });
    mapper->AddObserver(vtkCommand::UpdateShaderEvent, capture);

    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    renderer->ResetCamera();
    // VTK 9.1 announces the program only on frames that do not rebuild it.
    window->Render();
    window->Render();

    if (!(mapper->GetShaderVariant() == variant) ||
      source.find("compositeDeformationSample") == std::string::npos)
    {
      std::cerr << variant.GetName() << ": the mapper did not compile this variant\n";
      return 1;
    }
    std::ofstream(directory + "/" + variant.GetName() + ".frag") << source;
    ++written;
  }
  std::cout << written << " variants\n";
  return 0;
}
