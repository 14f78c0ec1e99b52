// vtkSyntheticAnatomySource: the knee's tissues lie where its description
// puts them (probed at physical points of the preset's grid), a coarser grid
// over the same box samples the same anatomy, and bad grids are refused.
#include "DeformCastTesting.h"
#include "vtkDeformationMessageCapture.h"
#include "vtkSyntheticAnatomySource.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
/// The value at the grid point nearest to physical (x, y, z).
double ValueAt(vtkImageData* image, double x, double y, double z)
{
  double point[3] = { x, y, z };
  return image->GetPointData()->GetScalars()->GetTuple1(image->FindPoint(point));
}

void TestKneeTissues()
{
  vtkNew<vtkSyntheticAnatomySource> source;
  DC_CHECK(source->ApplyPreset("knee"));
  source->Update();
  vtkImageData* knee = source->GetOutput();
  int dimensions[3];
  knee->GetDimensions(dimensions);
  DC_CHECK(dimensions[0] == 512 && dimensions[1] == 512 && dimensions[2] == 80);
  DC_CHECK(knee->GetSpacing()[0] == 0.3 && knee->GetSpacing()[2] == 2.0);
  DC_CHECK(knee->GetPointData()->GetScalars() ==
    knee->GetPointData()->GetArray(vtkSyntheticAnatomySource::AnatomyArrayName()));
  // Joint line y = 76, leg axis (x, z) = (72, 79); z = 78 is a grid plane.
  DC_CHECK(ValueAt(knee, 1.0, 76.0, 78.0) == 0.0);              // air outside the skin
  DC_CHECK(ValueAt(knee, 21.0, 130.0, 78.0) == 1000.0);         // fat under the skin (x = 18)
  DC_CHECK_NEAR(ValueAt(knee, 40.0, 130.0, 78.0), 320.0, 14.0); // muscle, textured
  DC_CHECK(ValueAt(knee, 72.0, 130.0, 78.0) == 850.0);          // femoral marrow
  DC_CHECK(ValueAt(knee, 72.0 + 13.0, 130.0, 78.0) == 80.0);    // femoral cortex (radius 14)
  DC_CHECK(ValueAt(knee, 72.0, 30.0, 78.0) == 850.0);           // tibial marrow
  // The plateau's bone ends at y = 73.5 (cortex 71.5 to 73.5), its cartilage
  // at 75.5; a condyle's bone starts at 78.5, its cartilage at 76.5.
  DC_CHECK(ValueAt(knee, 70.0, 72.6, 78.0) == 80.0);   // tibial cortex
  DC_CHECK(ValueAt(knee, 70.0, 74.4, 78.0) == 450.0);  // tibial cartilage
  DC_CHECK(ValueAt(knee, 70.0, 76.8, 78.0) == 180.0);  // joint fluid between the condyles
  DC_CHECK(ValueAt(knee, 70.0, 77.4, 98.0) == 450.0);  // condylar cartilage
  DC_CHECK(ValueAt(knee, 70.0, 79.5, 98.0) == 80.0);   // condylar cortex
  DC_CHECK(ValueAt(knee, 102.0, 98.0, 78.0) == 850.0); // patellar marrow
}

/// The anatomy is defined in millimetres: points the coarse and the fine grid share agree exactly.
void TestCoarserGridSamplesTheSameAnatomy()
{
  vtkNew<vtkSyntheticAnatomySource> fine;
  fine->SetDimensionsOverBox(103, 103, 80); // spacing 1.503 x 1.503 x 2
  fine->Update();
  vtkNew<vtkSyntheticAnatomySource> coarse;
  coarse->SetDimensionsOverBox(52, 52, 80); // every other fine point in x and y
  coarse->Update();
  DC_CHECK_NEAR(fine->GetOutput()->GetSpacing()[0], 153.3 / 102.0, 1e-12);
  DC_CHECK_NEAR(coarse->GetOutput()->GetSpacing()[0], 153.3 / 51.0, 1e-12);
  DC_CHECK_NEAR(coarse->GetOutput()->GetSpacing()[2], 2.0, 1e-12);
  vtkDataArray* fineValues = fine->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* coarseValues = coarse->GetOutput()->GetPointData()->GetScalars();
  int compared = 0;
  double largest = 0.0;
  for (int k = 0; k < 80; k += 7)
  {
    for (int j = 0; j < 52; j += 3)
    {
      for (int i = 0; i < 52; i += 3)
      {
        int coarseIndex[3] = { i, j, k };
        int fineIndex[3] = { 2 * i, 2 * j, k };
        // The grids' points agree to round-off, and so do the values.
        largest = std::max(largest,
          std::abs(coarseValues->GetTuple1(coarse->GetOutput()->ComputePointId(coarseIndex)) -
            fineValues->GetTuple1(fine->GetOutput()->ComputePointId(fineIndex))));
        ++compared;
      }
    }
  }
  DC_CHECK_NEAR(largest, 0.0, 1e-3);
  DC_CHECK(compared == 12 * 18 * 18);
}

void TestRefusals()
{
  vtkNew<vtkSyntheticAnatomySource> source;
  DC_CHECK(!source->ApplyPreset("elbow"));
  const std::vector<std::string> names = vtkSyntheticAnatomySource::GetPresetNames();
  DC_CHECK(std::find(names.begin(), names.end(), "knee") != names.end());
  source->SetSpacing(0.3, 0.0, 2.0);
  vtkDeformationMessageCapture capture;
  source->Update();
  DC_CHECK(capture.HasError() && capture.GetFirstMessage().find("spacing") != std::string::npos);
}
}

int TestSyntheticAnatomySource(int, char*[])
{
  TestKneeTissues();
  TestCoarserGridSamplesTheSameAnatomy();
  TestRefusals();
  return deformcast_testing::Result();
}
