// Folds are never hidden, not even behind a shell that saturates the ray:
// a slab of growth g = 2/3 (u_z with dU_z/dz = 2, 12 voxels thick, opacity
// 0.5 per unit: transmittance 0.5^11, far past VTK's 1/255 early ray
// termination) lies in front of a fold (dU_x/dx = -2: det J = -1) seen
// along -z. The ray through the fold must carry the fold colour mixed in
// by the fold opacity its samples gather, as the CPU twin of the ray
// predicts (within 0.04 per channel: a sample more or less of the fold,
// 8-bit pixels); the ray beside it the shell's colour alone. With and
// without empty-space skipping, and among (empty) contours.
#include "DeformCastTestScene.h"
#include "DeformCastTesting.h"
#include "DeformationMath.h"

#include <vtkCamera.h>

#include <algorithm>

namespace
{
constexpr int Size[3] = { 32, 32, 64 };
constexpr double SampleDistance = 0.5;
constexpr double FoldOpacity = 0.15;

double Box(double v, double low, double high)
{
  // 1 on [low, high], falling linearly to 0 one voxel outside.
  return std::clamp(std::min(v - (low - 1.0), (high + 1.0) - v), 0.0, 1.0);
}

glm::dvec3 Displacement(const glm::dvec3& p)
{
  glm::dvec3 u(0.0);
  u.z = 2.0 * (std::clamp(p.z, 44.0, 56.0) - 44.0);
  u.x = -2.0 * (std::clamp(p.x, 10.0, 22.0) - 16.0) * Box(p.y, 12.0, 20.0) * Box(p.z, 16.0, 24.0);
  return u;
}

vtkSmartPointer<vtkImageData> MakeField()
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(Size[0], Size[1], Size[2]);
  vtkNew<vtkFloatArray> vectors;
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(field->GetNumberOfPoints());
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id)
  {
    double x[3];
    field->GetPoint(id, x);
    const glm::dvec3 u = Displacement(glm::dvec3(x[0], x[1], x[2]));
    vectors->SetTuple3(id, u.x, u.y, u.z);
  }
  field->GetPointData()->SetVectors(vectors);
  return field;
}

// The fold opacity the ray down x = (16, 16) gathers: its samples every
// SampleDistance from the top, folded where det J <= 0 (the field is
// piecewise linear along z and x there, so voxel-exact differences are
// the shader's).
double PredictedFoldOpacity()
{
  double opacity = 0.0;
  const double perStep = 1.0 - std::pow(1.0 - FoldOpacity, SampleDistance);
  for (double z = Size[2] - 1.0; z >= 0.0; z -= SampleDistance)
  {
    const glm::dvec3 p(16.0, 16.0, z);
    glm::dmat3 gradient;
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 step(0.0);
      step[axis] = 1.0;
      gradient[axis] = (Displacement(p + step) - Displacement(p - step)) / 2.0;
    }
    if (deformcast::isFolded(deformcast::determinantMinusOne(gradient)))
    {
      opacity += (1.0 - opacity) * perStep;
    }
  }
  return opacity;
}
}

int TestFoldBehindShell(int, char*[])
{
  const double foldOpacity = PredictedFoldOpacity();
  // The shell alone, saturated: the growth colour.
  const double shell[3] = { 0.2, 0.4, 1.0 };
  const double fold[3] = { 1.0, 0.0, 1.0 };
  std::cout << "predicted fold opacity " << foldOpacity << "\n";
  DC_CHECK(foldOpacity > 0.5 && foldOpacity < 0.9);

  // Without skipping, with it, and among contours (a scalar rising along
  // the line of sight has none: the focus is all there is to see), where
  // only the held ray skips.
  for (int setting = 0; setting < 3; ++setting)
  {
    const bool skipping = setting == 1;
    DeformCastTestScene scene("fig2", 200);
    scene.Mapper->SetFieldInputData(MakeField());
    if (setting == 2)
    {
      vtkNew<vtkImageData> scalar;
      scalar->SetDimensions(Size[0], Size[1], Size[2]);
      vtkNew<vtkFloatArray> values;
      values->SetNumberOfTuples(scalar->GetNumberOfPoints());
      for (vtkIdType id = 0; id < scalar->GetNumberOfPoints(); ++id)
      {
        values->SetValue(id, static_cast<float>(id / (Size[0] * Size[1])));
      }
      scalar->GetPointData()->SetScalars(values);
      scene.Mapper->SetInputData(scalar);
    }
    scene.Mapper->AutoAdjustSampleDistancesOff();
    scene.Mapper->SetSampleDistance(SampleDistance);
    vtkDeformationVolumeProperty* property = scene.Property();
    property->SetLimbDarkening(0.0);
    property->SetFoldOpacity(FoldOpacity);
    property->SetEmptySpaceSkipping(skipping);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(16.0, 16.0, 32.0);
    camera->SetPosition(16.0, 16.0, 200.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(20.0);
    scene.Renderer->ResetCameraClippingRange();
    scene.Window->Render();
    DC_CHECK(scene.Mapper->GetShaderVariant().Skipping == skipping);
    DC_CHECK(scene.Mapper->GetShaderVariant().StaticContext == (setting == 2));
    // This field folds: the fold flag and its evidence are compiled in.
    DC_CHECK(scene.Mapper->GetShaderVariant().FoldFlag);

    const double behindFold[3] = { 16.0, 16.0, 60.0 };
    const double beside[3] = { 4.0, 4.0, 60.0 };
    const std::array<double, 3> atFold = scene.ColorAt(behindFold);
    const std::array<double, 3> atShell = scene.ColorAt(beside);
    const char* names[] = { "not skipping", "skipping", "among contours" };
    std::cout << names[setting] << ": fold pixel " << atFold[0] << " " << atFold[1] << " "
              << atFold[2] << ", shell pixel " << atShell[0] << " " << atShell[1] << " "
              << atShell[2] << "\n";
    for (int c = 0; c < 3; ++c)
    {
      DC_CHECK_NEAR(atShell[c], shell[c], 0.02);
      DC_CHECK_NEAR(atFold[c], shell[c] + foldOpacity * (fold[c] - shell[c]), 0.04);
    }
  }
  return deformcast_testing::Result();
}
