// Where the contours read s and grad s (vtkDeformationVolumeProperty's
// ScalarGradientStorage): AUTOMATIC takes the texture, LIVE the seven
// fetches, and the two images agree; the texture is computed once per
// scalar and context range, not per frame; where it does not fit the GPU
// memory beside the field and the scalar, AUTOMATIC draws live; TEXTURE
// says why it cannot serve. The texels at the voxels equal the live rule's
// gradient there (deformcast::scalarGradient) of a linear scalar on a
// rotated, anisotropic grid: its exact gradient, within half precision.
#include "DeformCastKneeScene.h"
#include "DeformCastTesting.h"

#include "DeformationMath.h"
#include "vtkDeformationGPUMemory.h"
#include "vtkDeformationScalarGradient.h"

#include <vtkFloatArray.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkTestErrorObserver.h>

#include <algorithm>
#include <cmath>

namespace
{
using Property = vtkDeformationVolumeProperty;

int LargestDifference(vtkUnsignedCharArray* a, vtkUnsignedCharArray* b)
{
  int largest = 0;
  for (vtkIdType i = 0; i < std::min(a->GetNumberOfValues(), b->GetNumberOfValues()); ++i)
  {
    largest = std::max(largest, std::abs(int(a->GetValue(i)) - int(b->GetValue(i))));
  }
  return largest;
}

// s = 2 x - y + 3 z + 5 on a rotated grid of spacing (0.5, 1, 2): range
// [low, high], so grad s normalised is (2, -1, 3) / (high - low), and the
// one-sided boundary differences of a linear s are exact too.
void CheckTexelsOfLinearScalar()
{
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(7, 6, 5);
  grid->SetSpacing(0.5, 1.0, 2.0);
  grid->SetOrigin(3.0, -2.0, 1.0);
  const double c = std::cos(0.4), s = std::sin(0.4);
  grid->SetDirectionMatrix(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType id = 0; id < grid->GetNumberOfPoints(); ++id)
  {
    double x[3];
    grid->GetPoint(id, x);
    values->SetValue(id, static_cast<float>(2.0 * x[0] - x[1] + 3.0 * x[2] + 5.0));
  }
  grid->GetPointData()->SetScalars(values);
  double range[2];
  values->GetRange(range);
  const double width = static_cast<float>(range[1]) - static_cast<float>(range[0]);
  // A context range twice as wide, shifted: sampleScalar's renormalisation.
  const double renormalisation[2] = { 0.5, 0.25 };
  vtkDeformationScalarGradient gradient;
  gradient.Compute(grid, values, renormalisation);
  double largestError = 0.0, largestValueError = 0.0;
  for (vtkIdType id = 0; id < grid->GetNumberOfPoints(); ++id)
  {
    const std::array<float, 4> texel = gradient.GetTexel(id);
    const double expectedValue =
      (values->GetValue(id) - static_cast<float>(range[0])) / width * 0.5 + 0.25;
    largestValueError = std::max(largestValueError, std::abs(texel[0] - expectedValue));
    const double expected[3] = { 2.0 / width * 0.5, -1.0 / width * 0.5, 3.0 / width * 0.5 };
    for (int k = 0; k < 3; ++k)
    {
      largestError =
        std::max(largestError, std::abs(texel[1 + k] - expected[k]) / std::abs(expected[k]));
    }
  }
  std::cout << "linear scalar: largest texel error " << largestValueError
            << ", largest relative gradient error " << largestError << "\n";
  // Half precision: 2^-11 relative, with the float arithmetic before it.
  DC_CHECK(largestValueError <= 1e-3);
  DC_CHECK(largestError <= 2e-3);
}

vtkSmartPointer<vtkUnsignedCharArray> Render(DeformCastKneeScene& scene, int storage)
{
  scene.Property()->SetScalarGradientStorage(storage);
  DC_CHECK(scene.RenderErrors().empty());
  return scene.Pixels();
}
}

int TestScalarGradientStorage(int, char*[])
{
  CheckTexelsOfLinearScalar();

  DeformCastKneeScene scene(200);
  scene.SideView();
  vtkDeformationVolumeMapper* mapper = scene.Mapper;
  Property* property = scene.Property();
  property->SetOverlay(true);
  property->SetLighting(true);
  property->SetMorph(0.5);

  const vtkSmartPointer<vtkUnsignedCharArray> texture =
    Render(scene, Property::SCALAR_GRADIENT_AUTOMATIC);
  DC_CHECK(mapper->GetShaderVariant().ScalarGradientTexture);
  DC_CHECK(mapper->GetNumberOfScalarGradientComputations() == 1);
  const vtkIdType voxels = scene.Knee->GetOutput()->GetNumberOfPoints();
  DC_CHECK(mapper->GetScalarGradientTextureBytes() == 8 * voxels);
  std::cout << "scalar gradient: " << 1e3 * mapper->GetScalarGradientComputeSeconds()
            << " ms to compute, " << 1e3 * mapper->GetScalarGradientUploadSeconds()
            << " ms to upload, " << mapper->GetScalarGradientTextureBytes() << " bytes\n";

  // A camera turn and a morph change compute nothing; a new context range
  // and a new scalar once each.
  scene.Renderer->GetActiveCamera()->Azimuth(10.0);
  property->SetMorph(0.4);
  DC_CHECK(scene.RenderErrors().empty());
  scene.Renderer->GetActiveCamera()->Azimuth(-10.0);
  property->SetMorph(0.5);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(mapper->GetNumberOfScalarGradientComputations() == 1);
  mapper->AutomaticScalarContextRangeOff();
  mapper->SetScalarContextRange(0.0, 2000.0);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(mapper->GetNumberOfScalarGradientComputations() == 2);
  mapper->AutomaticScalarContextRangeOn();
  scene.Knee->SetDimensions(128, 128, 40);
  scene.Knee->Modified();
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(mapper->GetNumberOfScalarGradientComputations() == 3);

  // Live: the same picture. The texture interpolates grad s between voxels,
  // the live path differentiates the interpolated s; half rounds s and
  // grad s by 2^-11.
  const vtkSmartPointer<vtkUnsignedCharArray> live = Render(scene, Property::SCALAR_GRADIENT_LIVE);
  DC_CHECK(!mapper->GetShaderVariant().ScalarGradientTexture);
  const vtkSmartPointer<vtkUnsignedCharArray> again =
    Render(scene, Property::SCALAR_GRADIENT_AUTOMATIC);
  const double differing = FractionDiffering(texture, live, 8);
  std::cout << "texture against live: " << differing
            << " of the channels differ by more than 8, largest difference "
            << LargestDifference(texture, live) << "\n";
  DC_CHECK(differing < 0.01);
  DC_CHECK(LargestDifference(texture, again) == 0);
  vtkNew<vtkUnsignedCharArray> white;
  white->SetNumberOfValues(live->GetNumberOfValues());
  white->Fill(255);
  DC_CHECK(FractionDiffering(live, white, 8) > 0.05);

  // One byte short of the three: AUTOMATIC draws live, as LIVE does;
  // TEXTURE too, and says why.
  vtkImageData* field = mapper->GetFieldInput();
  // Float xyz (stored as RGBA), and the lit focus's RGBA half measure texture.
  const vtkIdType fieldBytes = field->GetNumberOfPoints() * (16 + 8);
  const vtkIdType scalarBytes = voxels *
    vtkDeformationGPUMemory::TexelBytes(scene.Knee->GetOutput()->GetPointData()->GetScalars());
  mapper->SetGPUMemoryLimit(fieldBytes + scalarBytes + 8 * voxels - 1);
  const vtkSmartPointer<vtkUnsignedCharArray> short_ =
    Render(scene, Property::SCALAR_GRADIENT_AUTOMATIC);
  DC_CHECK(!mapper->GetShaderVariant().ScalarGradientTexture);
  DC_CHECK(LargestDifference(short_, live) == 0);
  property->SetScalarGradientStorage(Property::SCALAR_GRADIENT_TEXTURE);
  vtkNew<vtkTest::ErrorObserver> warnings;
  mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  scene.Window->Render();
  mapper->RemoveObserver(warnings);
  const std::string warning = warnings->GetWarningMessage();
  std::cout << warning << "\n";
  DC_CHECK(warning.find("ScalarGradientStorage TEXTURE cannot serve: it does not fit the GPU "
                        "memory") != std::string::npos);
  DC_CHECK(!mapper->GetShaderVariant().ScalarGradientTexture);
  mapper->SetGPUMemoryLimit(fieldBytes + scalarBytes + 8 * voxels);
  DC_CHECK(scene.RenderErrors().empty());
  DC_CHECK(mapper->GetShaderVariant().ScalarGradientTexture);
  return deformcast_testing::Result();
}
