// Folds: a sink strong enough to fold (det J = -0.125 at its centre) beside
// an exact rotation, in the fold colour: the folds overlay under the central
// criterion (left) and the digital one (Liu et al.'s ten stencils, right,
// which flags a wider core), the knee's magnitude with arrows for |u|'s map.
#include "DeformCastSliceScene.h"

#include "vtkDeformationMeasures.h"

#include <vtkRegressionTestImage.h>

int TestSliceViewFolds(int argc, char* argv[])
{
  using namespace deformcast_slice_testing;
  vtkSmartPointer<vtkImageData> field = FoldingSink();
  SliceWindow window(3);
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkDeformationSliceView> view;
    view->SetFieldData(field);
    view->SetPosition(view->GetCentre());
    view->SetOverlay(vtkDeformationSliceView::OVERLAY_FOLDS);
    view->SetFoldCriterion(
      i == 0 ? vtkDeformationMeasures::FOLD_CENTRAL : vtkDeformationMeasures::FOLD_DIGITAL);
    view->SetGridSpacing(3.0);
    view->LegendOn();
    if (!window.Add(view, i))
    {
      return 1;
    }
  }
  vtkNew<vtkDeformationSliceView> knee;
  knee->SetFieldData(Preset("knee"));
  knee->SetScalarData(KneeAnatomy());
  knee->SetPlane(vtkDeformationSliceView::CORONAL);
  knee->SetPosition(knee->GetCentre());
  knee->SetOverlay(vtkDeformationSliceView::OVERLAY_MAGNITUDE);
  knee->SetThreshold(0.5);
  knee->SetGlyphSpacing(10.0);
  knee->AddIsolineLevel(2.0);
  knee->LegendOn();
  if (!window.Add(knee, 2))
  {
    return 1;
  }
  window.Window->Render();
  return vtkRegressionTestImage(window.Window) == vtkRegressionTester::FAILED ? 1 : 0;
}
