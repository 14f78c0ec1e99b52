"""DeformCast from Python: the three-plane figure of a registration, written
to a PNG: the knee's anatomy with growth, the deformed grid and the folds on
its axial, coronal and sagittal planes through the centre, side by side.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 slice_figure.py knee-slices.png

The same figure as `deformcast slice --preset ... --plane all --overlay
growth --grid 8 --legend`, made from the wrapped classes:
vtkSyntheticKneeSource (the anatomy), vtkSyntheticDeformationSource (the
knee preset's field) and vtkDeformationSliceView, one per plane, each
filling one viewport. Needs an X display (xvfb-run -a) where VTK renders
only through X.
"""
import sys

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (the letters and the legend)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)

import deformcast


def knee():
    """The knee's anatomy and its field, as images."""
    anatomy = deformcast.vtkSyntheticKneeSource()
    anatomy.Update()
    field = deformcast.vtkSyntheticDeformationSource()
    field.SetPreset("knee")
    field.Update()
    return anatomy.GetOutput(), field.GetOutput()


def three_planes(scalar, field, size=(720, 240)):
    """A window with the axial, coronal and sagittal planes through the
    field's centre, the last with the legend."""
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    views = []
    for index, plane in enumerate((deformcast.vtkDeformationSliceView.AXIAL,
                                   deformcast.vtkDeformationSliceView.CORONAL,
                                   deformcast.vtkDeformationSliceView.SAGITTAL)):
        view = deformcast.vtkDeformationSliceView()
        view.SetFieldData(field)
        view.SetScalarData(scalar)
        view.SetPlane(plane)
        low_high = [0.0, 0.0]
        view.GetPositionRange(low_high)
        view.SetPosition(0.5 * (low_high[0] + low_high[1]))
        view.SetOverlay(deformcast.vtkDeformationSliceView.OVERLAY_GROWTH)
        view.SetThreshold(0.02)
        view.SetGridSpacing(8.0)
        view.SetLegend(index == 2)
        renderer = vtkRenderer()
        renderer.SetViewport(index / 3.0, 0.0, (index + 1) / 3.0, 1.0)
        window.AddRenderer(renderer)
        if not view.Populate(renderer):
            sys.exit("slice_figure.py: the %s plane could not be made"
                     % view.GetPlaneName(plane))
        views.append(view)
    window.Render()
    return window, views


def write_png(window, path):
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.ReadFrontBufferOff()
    capture.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: slice_figure.py OUT.png")
    window, views = three_planes(*knee())
    write_png(window, sys.argv[1])
    print("wrote %s: letters %s" % (sys.argv[1], " ".join(
        "".join(view.GetEdgeLetter(edge) for edge in range(4)) for view in views)))
