// Bad input gets a clear error, never a crash: no inputs, a field without a
// 3-component array, zero spacing, an empty field, a field one voxel thick,
// NaN displacements and a folding registration (both drawn in the fold
// colour), a blend mode other than composite, NaN or infinite parameters
// (nothing drawn, the parameter named).
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkTestErrorObserver.h>
#include <vtkUnsignedCharArray.h>

#include <functional>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> Field(int nx, int ny, int nz, int components, float value)
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(nx, ny, nz);
  vtkNew<vtkFloatArray> u;
  u->SetNumberOfComponents(components);
  u->SetNumberOfTuples(field->GetNumberOfPoints());
  u->FillValue(value);
  field->GetPointData()->AddArray(u);
  return field;
}

bool RenderReports(DeformCastTestScene& scene, vtkImageData* field, const std::string& message)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, errors);
  scene.Mapper->SetFieldInputData(field);
  scene.Window->Render();
  scene.Mapper->RemoveObserver(errors);
  const std::string reported = errors->GetErrorMessage() + errors->GetWarningMessage();
  if (reported.find(message) == std::string::npos)
  {
    std::cerr << "expected a report containing '" << message << "', got '" << reported << "'\n";
    return false;
  }
  return true;
}

/// Whether every pixel of @a pixels is the scene's white background.
bool AllBackground(vtkUnsignedCharArray* pixels)
{
  for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
  {
    if (pixels->GetValue(i) != 255)
    {
      return false;
    }
  }
  return true;
}

/**
 * A NaN or infinite parameter, of the property or of the mapper, through
 * its setter (clamping ones included: NaN passes vtkSetClampMacro): the
 * frame draws nothing and the error names it; the finite value back, the
 * frame is the one before, without an error.
 */
void TestNonFiniteParameters()
{
  DeformCastTestScene scene("fig2", 64);
  scene.ResetCamera();
  vtkDeformationVolumeProperty* property = scene.Property();
  DC_CHECK(scene.RenderErrors().empty());
  vtkSmartPointer<vtkUnsignedCharArray> drawn = scene.Pixels();
  DC_CHECK(!AllBackground(drawn));

  const double nan = std::nan("");
  const double infinity = HUGE_VAL;
  vtkNew<vtkPiecewiseFunction> brokenRamp;
  brokenRamp->AddPoint(0.0, 0.0);
  brokenRamp->AddPoint(0.3, nan);
  struct Case
  {
    std::string Message;
    std::function<void()> Break;
    std::function<void()> Restore;
  };
  const std::vector<Case> cases = {
    { "the deformation property's FoldOpacity is NaN", [&] { property->SetFoldOpacity(nan); },
      [&] { property->SetFoldOpacity(0.8); } },
    { "the deformation property's Scale is NaN", [&] { property->SetScale(nan); },
      [&] { property->SetScale(1.0); } },
    { "the deformation property's Morph is NaN", [&] { property->SetMorph(nan); },
      [&] { property->SetMorph(0.0); } },
    { "the deformation property's Sigma[0] is NaN", [&] { property->SetSigma(nan, 1.0, 1.0); },
      [&] { property->SetSigma(1.0, 1.0, 1.0); } },
    { "the deformation property's Sigma[2] is infinite",
      [&] { property->SetSigma(1.0, 1.0, infinity); }, [&] { property->SetSigma(1.0, 1.0, 1.0); } },
    { "the deformation property's GrowthColor[1] is infinite",
      [&] { property->SetGrowthColor(0.2, infinity, 1.0); },
      [&] { property->SetGrowthColor(0.2, 0.4, 1.0); } },
    { "the deformation property's FocusInterest[0] is NaN",
      [&] { property->SetFocusInterest(nan, 0.3); },
      [&] { property->SetFocusInterest(0.1, 0.3); } },
    { "the deformation property's FoldColor[2] is infinite",
      [&] { property->SetFoldColor(1.0, 0.0, -infinity); },
      [&] { property->SetFoldColor(1.0, 0.0, 1.0); } },
    { "the deformation property's GrowthOpacity's node 1 is not finite",
      [&] { property->SetGrowthOpacity(brokenRamp); },
      [&] { property->SetGrowthOpacity(nullptr); } },
    { "the mapper's ScalarContextRange[1] is infinite",
      [&] { scene.Mapper->SetScalarContextRange(0.0, infinity); },
      [&] { scene.Mapper->SetScalarContextRange(0.0, 1.0); } },
    { "the mapper's SampleDistance is NaN",
      [&] { scene.Mapper->SetSampleDistance(static_cast<float>(nan)); },
      [&] { scene.Mapper->SetSampleDistance(1.0f); } },
  };
  for (const Case& parameter : cases)
  {
    parameter.Break();
    const std::string errors = scene.RenderErrors();
    const bool named = errors.find(parameter.Message) != std::string::npos;
    DC_CHECK(named);
    if (!named)
    {
      std::cerr << "  expected '" << parameter.Message << "' in '" << errors << "'\n";
    }
    DC_CHECK(AllBackground(scene.Pixels()));
    parameter.Restore();
    DC_CHECK(scene.RenderErrors().empty());
    DC_CHECK_NEAR(FractionDiffering(scene.Pixels(), drawn, 0), 0.0, 0.0);
  }
}
}

int TestDeformationMapperBadInput(int, char*[])
{
  DeformCastTestScene scene("fig2", 64);
  // Without inputs the volume has no bounds and VTK does not ask the
  // mapper to render: nothing happens, and nothing breaks.
  scene.Mapper->SetFieldInputData(nullptr);
  scene.Window->Render();

  DC_CHECK(RenderReports(scene, Field(8, 8, 8, 1, 0.0f), "no 3-component point array"));
  DC_CHECK(RenderReports(scene, Field(8, 8, 8, 4, 0.0f), "no 3-component point array"));
  vtkSmartPointer<vtkImageData> flat = Field(8, 8, 8, 3, 0.0f);
  flat->SetSpacing(1.0, 0.0, 1.0);
  DC_CHECK(RenderReports(scene, flat, "spacing along y is 0"));
  DC_CHECK(RenderReports(scene, Field(0, 0, 0, 3, 0.0f), "empty"));

  // One voxel thick: nothing to see, nothing to report, no crash.
  scene.Mapper->SetFieldInputData(Field(16, 16, 1, 3, 0.5f));
  scene.Window->Render();

  // NaN displacements are flagged in the fold colour, magenta.
  vtkSmartPointer<vtkImageData> broken = Field(16, 16, 16, 3, 0.0f);
  vtkDataArray* u = broken->GetPointData()->GetArray(0);
  for (int k = 6; k < 10; ++k)
  {
    for (int j = 6; j < 10; ++j)
    {
      for (int i = 6; i < 10; ++i)
      {
        u->SetComponent(i + 16 * (j + 16 * k), 0, std::nan(""));
      }
    }
  }
  scene.Mapper->SetFieldInputData(broken);
  scene.Renderer->ResetCamera();
  scene.Window->Render();
  const double center[3] = { 7.5, 7.5, 7.5 };
  const std::array<double, 3> fold = scene.ColorAt(center);
  DC_CHECK(fold[0] > 0.5 && fold[2] > 0.5 && fold[1] < 0.3);

  // A sink stronger than 1 turns space inside out (det J < 0 at its centre):
  // flagged, not shown as shrinkage.
  vtkNew<vtkSyntheticDeformationSource> folding;
  folding->SetDimensions(24, 24, 24);
  const double middle[3] = { 11.5, 11.5, 11.5 };
  folding->AddPrimitive(vtkSyntheticDeformationSource::SINK, middle, 1.5, 3.0, nullptr);
  scene.Mapper->SetFieldInputConnection(folding->GetOutputPort());
  scene.Renderer->ResetCamera(0.0, 23.0, 0.0, 23.0, 0.0, 23.0);
  scene.Window->Render();
  const std::array<double, 3> folded = scene.ColorAt(middle);
  DC_CHECK(folded[0] > 0.5 && folded[2] > 0.5 && folded[1] < 0.3);
  scene.Property()->ShowFoldsOff();
  scene.Window->Render();
  const std::array<double, 3> unflagged = scene.ColorAt(middle);
  DC_CHECK(!(unflagged[0] > 0.5 && unflagged[2] > 0.5 && unflagged[1] < 0.3));
  scene.Property()->ShowFoldsOn();

  scene.Mapper->SetBlendModeToMaximumIntensity();
  DC_CHECK(RenderReports(scene, broken, "COMPOSITE_BLEND"));

  TestNonFiniteParameters();
  return deformcast_testing::Result();
}
