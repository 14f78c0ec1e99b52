"""DeformCast from Python: the knee scene of the paper's fig. 4, written to a PNG.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 synthetic_scene.py knee.png

The synthetic knee (vtkSyntheticKneeSource) is the scalar context, drawn as
contours; the knee preset's displacement field (vtkSyntheticDeformationSource)
is the focus: a growth blob in the muscle beside the joint and a shear
around the femur, in blue (growth) and yellow (shrinkage). Needs an X
display (xvfb-run -a on a machine without one).
"""
import sys

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)

import deformcast


def knee_scene():
    """The volume: the knee's anatomy as context, its deformation as focus."""
    anatomy = deformcast.vtkSyntheticKneeSource()
    field = deformcast.vtkSyntheticDeformationSource()
    field.SetPreset("knee")

    mapper = deformcast.vtkDeformationVolumeMapper()
    mapper.SetScalarInputConnection(anatomy.GetOutputPort())
    mapper.SetFieldInputConnection(field.GetOutputPort())
    mapper.GetDeformationProperty().SetScale(1.5)

    volume = vtkVolume()
    volume.SetMapper(mapper)
    # Contours are read through VTK's texture: linear, not VTK's nearest.
    volume.GetProperty().SetInterpolationTypeToLinear()
    return volume


def write_png(volume, path, size=(300, 300)):
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(1.0, 1.0, 1.0)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.Elevation(-70.0)
    renderer.ResetCamera()
    window.Render()

    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
    return writer.GetErrorCode() == 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: synthetic_scene.py OUT.png")
    sys.exit(0 if write_png(knee_scene(), sys.argv[1]) else 1)
