// vtkDeformationMessageCapture collects VTK's errors and warnings as one
// undecorated line, nests, and puts the previous output window back.
#include "DeformCastTesting.h"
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
    DC_CHECK(vtkOutputWindow::GetInstance() != before);
    DC_CHECK(!outer.HasError() && outer.GetFirstMessage().empty());

    vtkGenericWarningMacro("first warning\nover two lines");
    DC_CHECK(!outer.HasError());
    DC_CHECK(outer.GetFirstMessage() == "first warning over two lines");
    {
      vtkDeformationMessageCapture inner;
      vtkNew<vtkDeformationContourness> filter;
      vtkNew<vtkImageData> empty;
      filter->SetInputData(empty);
      filter->Update();
      DC_CHECK(inner.HasError());
      DC_CHECK(inner.GetFirstMessage() == "the input image is empty");
    }
    // The inner capture collected the error; the outer one keeps its warning.
    DC_CHECK(!outer.HasError());
    DC_CHECK(outer.GetFirstMessage() == "first warning over two lines");
  }
  DC_CHECK(vtkOutputWindow::GetInstance() == before);
  return deformcast_testing::Result();
}
