// The knee (paper fig. 4's data): anatomy in grey with automatic window and
// level, growth over it (the blob in the muscle beside the joint), the
// deformed grid every 8 mm, in the three planes through the growth blob.
#include "DeformCastSliceScene.h"

#include <vtkRegressionTestImage.h>

int TestSliceViewKnee(int argc, char* argv[])
{
  using namespace deformcast_slice_testing;
  vtkSmartPointer<vtkImageData> field = Preset("knee");
  vtkSmartPointer<vtkImageData> anatomy = KneeAnatomy();
  SliceWindow window(3);
  for (int plane = 0; plane < 3; ++plane)
  {
    vtkNew<vtkDeformationSliceView> view;
    view->SetFieldData(field);
    view->SetScalarData(anatomy);
    view->SetPlane(plane);
    view->SetPosition(view->GetCentre());
    view->SetThreshold(0.03);
    view->SetGridSpacing(8.0);
    view->SetLegend(plane == 2);
    if (!window.Add(view, plane))
    {
      return 1;
    }
  }
  window.Window->Render();
  return vtkRegressionTestImage(window.Window) == vtkRegressionTester::FAILED ? 1 : 0;
}
