// deformcast slice's overlays on paper fig. 2's field, axial through its
// centre: growth (the source blue, the sink yellow, neutral hidden below
// 0.05), ln det J, det J, and |u| with isolines at 0.5 and 1 mm (the
// rotation's ring and the source's and sink's shells).
#include "DeformCastSliceScene.h"

#include <vtkRegressionTestImage.h>

int TestSliceViewFig2(int argc, char* argv[])
{
  using namespace deformcast_slice_testing;
  vtkSmartPointer<vtkImageData> field = Preset("fig2");
  const int overlays[4] = { vtkDeformationSliceView::OVERLAY_GROWTH,
    vtkDeformationSliceView::OVERLAY_LOG_DETERMINANT, vtkDeformationSliceView::OVERLAY_DETERMINANT,
    vtkDeformationSliceView::OVERLAY_MAGNITUDE };
  SliceWindow window(4);
  for (int i = 0; i < 4; ++i)
  {
    vtkNew<vtkDeformationSliceView> view;
    view->SetFieldData(field);
    view->SetPosition(view->GetCentre());
    view->SetOverlay(overlays[i]);
    view->SetThreshold(i == 3 ? 0.2 : 0.05);
    if (i == 3)
    {
      view->AddIsolineLevel(0.5);
      view->AddIsolineLevel(1.0);
    }
    view->LegendOn();
    if (!window.Add(view, i))
    {
      return 1;
    }
  }
  window.Window->Render();
  return vtkRegressionTestImage(window.Window) == vtkRegressionTester::FAILED ? 1 : 0;
}
