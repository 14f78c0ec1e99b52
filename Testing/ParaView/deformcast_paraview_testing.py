"""What DeformCast's pvbatch tests share: loading the plugin, the scene, and
comparing a screenshot with its baseline.

The plugin is the file DEFORMCAST_PLUGIN names; its folder is also what
PV_PLUGIN_PATH would name.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (the scripts use paraview.simple)
from paraview import simple
from paraview.vtk.vtkIOImage import vtkPNGReader
from paraview.vtk.vtkImagingCore import vtkImageDifference


def load_plugin(namespace):
    simple.LoadPlugin(os.environ["DEFORMCAST_PLUGIN"], remote=False, ns=namespace)


def fig2_measures(namespace, **measures_properties):
    """The paper's fig. 2 field and its measures, as the plugin's proxies."""
    source = namespace["SyntheticDeformation"](Preset="fig2")
    measures = namespace["DeformationMeasures"](Input=source, **measures_properties)
    return source, measures


def deformation_view(width=320, height=320):
    view = simple.CreateRenderView()
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    # ParaView 5.11 otherwise takes the background from its colour palette.
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.CameraPosition = [32.0, -70.0, 110.0]
    view.CameraFocalPoint = [32.0, 32.0, 32.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    return view


def compare_with_baseline(image, baseline, threshold):
    """VTK's regression-test difference of two PNGs; fails the script above threshold."""
    if not os.path.exists(baseline):
        print("ERROR: no baseline %s (the image is %s)" % (baseline, image))
        sys.exit(1)
    readers = []
    for path in (image, baseline):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        readers.append(reader)
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    error = difference.GetThresholdedError()
    print("image difference %g (threshold %g): %s against %s" % (error, threshold, image, baseline))
    if error > threshold:
        print("ERROR: %s differs from %s by %g" % (image, baseline, error))
        sys.exit(1)
