// Bad input gets a clear error, never a crash: no inputs, a field without a
// 3-component array, zero spacing, an empty field, a field one voxel thick,
// NaN displacements and a folding registration (both drawn in the fold
// colour), a blend mode other than composite.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkTestErrorObserver.h>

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
  return deformcast_testing::Result();
}
