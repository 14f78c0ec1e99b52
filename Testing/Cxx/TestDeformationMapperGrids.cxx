// Each volume on its own grid: the same analytic field sampled on an
// axis-aligned grid and on a rotated, anisotropic, shifted one renders the
// same picture, because every sample reads the field at its physical point;
// adding a transparent scalar volume on a third grid (whose rays and sample
// distance then drive the ray caster) changes nothing either.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"

#include <vtkFloatArray.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkVolumeProperty.h>

namespace
{
void AddFeatures(vtkSyntheticDeformationSource* source, double shift = 0.0)
{
  source->RemoveAllPrimitives();
  const double grow[3] = { 22.0, 24.0, 24.0 }, shrink[3] = { 34.0 + shift, 26.0, 22.0 };
  source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, grow, 0.25, 6.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::SINK, shrink, 0.25, 5.0, nullptr);
}

vtkSmartPointer<vtkImageData> Transparent(
  const int dimensions[3], const double spacing[3], const double origin[3])
{
  auto scalar = vtkSmartPointer<vtkImageData>::New();
  scalar->SetDimensions(dimensions[0], dimensions[1], dimensions[2]);
  scalar->SetSpacing(spacing[0], spacing[1], spacing[2]);
  scalar->SetOrigin(origin[0], origin[1], origin[2]);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(scalar->GetNumberOfPoints());
  values->FillValue(1.0f);
  scalar->GetPointData()->SetScalars(values);
  return scalar;
}
}

int TestDeformationMapperGrids(int, char*[])
{
  DeformCastTestScene aligned("fig2", 120);
  aligned.Source->SetDimensions(48, 48, 48);
  AddFeatures(aligned.Source);
  aligned.Renderer->ResetCamera(0.0, 47.0, 0.0, 47.0, 0.0, 47.0);
  aligned.Renderer->GetActiveCamera()->Zoom(2.5);
  aligned.Window->Render();
  vtkSmartPointer<vtkUnsignedCharArray> reference = aligned.Pixels();

  // The comparison is sensitive: moving one feature by two voxels shows.
  AddFeatures(aligned.Source, 2.0);
  aligned.Window->Render();
  const double shiftedDifference = FractionDiffering(aligned.Pixels(), reference, 24);
  std::cout << "shifted feature: " << shiftedDifference << " of channels differ by > 24\n";
  DC_CHECK(shiftedDifference > 0.01);

  DeformCastTestScene rotated("fig2", 120);
  rotated.Source->SetDimensions(60, 44, 70);
  rotated.Source->SetSpacing(0.9, 1.3, 0.75);
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double direction[9] = { c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0 };
  rotated.Source->SetDirectionMatrix(direction);
  rotated.Source->SetOrigin(20.0, -6.0, -2.0);
  AddFeatures(rotated.Source);
  rotated.Renderer->SetActiveCamera(aligned.Renderer->GetActiveCamera());
  rotated.Window->Render();
  const double rotatedDifference = FractionDiffering(rotated.Pixels(), reference, 24);
  std::cout << "rotated grid: " << rotatedDifference << " of channels differ by > 24\n";
  DC_CHECK(rotatedDifference < 0.01);

  const int dimensions[3] = { 40, 40, 40 };
  const double spacing[3] = { 1.5, 1.5, 1.5 }, origin[3] = { -4.0, -6.0, -5.0 };
  rotated.Mapper->SetInputData(Transparent(dimensions, spacing, origin));
  vtkNew<vtkPiecewiseFunction> none;
  none->AddPoint(0.0, 0.0);
  none->AddPoint(2.0, 0.0);
  rotated.Volume->GetProperty()->SetScalarOpacity(none);
  rotated.Window->Render();
  const double contextDifference = FractionDiffering(rotated.Pixels(), reference, 24);
  std::cout << "with a scalar grid: " << contextDifference << " of channels differ by > 24\n";
  DC_CHECK(contextDifference < 0.01);
  DC_CHECK(rotated.Mapper->GetShaderVariant().StaticContext);

  // And the picture is not empty.
  vtkSmartPointer<vtkUnsignedCharArray> white = aligned.Pixels();
  white->FillValue(255);
  DC_CHECK(FractionDiffering(reference, white, 24) > 0.1);
  return deformcast_testing::Result();
}
