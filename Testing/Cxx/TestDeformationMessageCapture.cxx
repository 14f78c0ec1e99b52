// vtkDeformationMessageCapture collects VTK's errors and warnings as one
// undecorated line, nests, and puts the previous output window back.
#include "DeformViewTesting.h"
#include "vtkDeformationContourness.h"
#include "vtkDeformationMessageCapture.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>

int TestDeformationMessageCapture(int, char*[])
{
  vtkOutputWindow* before = vtkOutputWindow::GetInstance();
  {
    vtkDeformationMessageCapture outer;
    DV_CHECK(vtkOutputWindow::GetInstance() != before);
    DV_CHECK(!outer.HasError() && outer.GetFirstMessage().empty());

    vtkGenericWarningMacro("first warning\nover two lines");
    DV_CHECK(!outer.HasError());
    DV_CHECK(outer.GetFirstMessage() == "first warning over two lines");
    {
      vtkDeformationMessageCapture inner;
      vtkNew<vtkDeformationContourness> filter;
      vtkNew<vtkImageData> empty;
      filter->SetInputData(empty);
      filter->Update();
      DV_CHECK(inner.HasError());
      DV_CHECK(inner.GetFirstMessage() == "the input image is empty");
    }
    // The inner capture collected the error; the outer one keeps its warning.
    DV_CHECK(!outer.HasError());
    DV_CHECK(outer.GetFirstMessage() == "first warning over two lines");
  }
  DV_CHECK(vtkOutputWindow::GetInstance() == before);
  return deformview_testing::Result();
}
