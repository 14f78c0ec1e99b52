// The line features on fig. 2's field: the deformed grid (every 4 mm) and the
// arrows of in-plane u (every 6 mm) over growth, axial (left) and coronal
// (right, 6 mm anterior of the exact rotation's centre (46, 18, 32), where its
// turn about z moves points along x: arrows and grid lines sideways, in the
// neurological convention: L on the left, so the rotation on the left).
#include "DeformCastSliceScene.h"

#include <vtkRegressionTestImage.h>

int TestSliceViewLines(int argc, char* argv[])
{
  using namespace deformcast_slice_testing;
  vtkSmartPointer<vtkImageData> field = Preset("fig2");
  SliceWindow window(2);
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkDeformationSliceView> view;
    view->SetFieldData(field);
    view->SetPlane(i == 0 ? vtkDeformationSliceView::AXIAL : vtkDeformationSliceView::CORONAL);
    view->SetPosition(i == 0 ? view->GetCentre() : 12.0);
    view->SetConvention(
      i == 0 ? vtkDeformationSliceView::RADIOLOGICAL : vtkDeformationSliceView::NEUROLOGICAL);
    view->SetThreshold(0.05);
    view->SetGridSpacing(4.0);
    view->SetGlyphSpacing(6.0);
    view->SetLegend(i == 1);
    if (!window.Add(view, i))
    {
      return 1;
    }
  }
  window.Window->Render();
  return vtkRegressionTestImage(window.Window) == vtkRegressionTester::FAILED ? 1 : 0;
}
