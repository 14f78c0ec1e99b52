"""What DeformCast's pvbatch tests share: loading the plugin, the scene, and
comparing a screenshot with its baseline.

The plugin is the file DEFORMCAST_PLUGIN names; its folder is also what
PV_PLUGIN_PATH would name.
"""
import os
import sys

import numpy
from paraview.simple import *  # noqa: F401,F403 (the scripts use paraview.simple)
from paraview import simple
from paraview.vtk.vtkIOImage import vtkPNGReader
from paraview.vtk.vtkImagingCore import vtkImageDifference
from paraview.vtk.util.numpy_support import vtk_to_numpy


failures = []


def check(condition, message):
    """Records a failed check in failures (printed as an ERROR) and goes on."""
    if not condition:
        print("ERROR: " + message)
        failures.append(message)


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


def look_at_bounds(view, bounds, direction):
    """Sets (not resets: ParaView's releases reset a camera differently) the
    camera on the centre of bounds (xmin, xmax, ...), from direction times
    their half diagonal, z up, 30 degrees."""
    bounds = numpy.asarray(bounds).reshape(3, 2)
    centre = bounds.mean(axis=1)
    radius = numpy.linalg.norm(bounds[:, 1] - bounds[:, 0]) / 2
    view.CameraFocalPoint = list(centre)
    view.CameraPosition = list(centre + radius * numpy.asarray(direction))
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0


def compare_with_baseline(image, baseline, threshold):
    """VTK's regression-test difference of two PNGs; fails the script above threshold."""
    if not image_matches_baseline(image, baseline, threshold):
        sys.exit(1)


def image_matches_baseline(image, baseline, threshold, seam_fraction=None):
    """compare_with_baseline's test, reported with how the pixels differ:
    how many at all, how many by more than 8 of 255 (in any channel), the
    largest difference, and the same after a 3 x 3 mean of each image.
    With seam_fraction, also at most that fraction of the pixels may differ
    by more than 8 after the mean: two ranks restart their samples at the
    seam, which shifts fine structure (a smear's speckle) by a sample and
    averages out, while contours missing or misplaced there do not."""
    if not os.path.exists(baseline):
        print("ERROR: no baseline %s (the image is %s)" % (baseline, image))
        return False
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
    matches = error <= threshold
    if not matches:
        print("ERROR: %s differs from %s by %g" % (image, baseline, error))
    pixels = [rgb_pixels(reader) for reader in readers]
    if pixels[0].shape != pixels[1].shape:
        return False
    for name, first, second in (("", pixels[0], pixels[1]),
                                (" after a 3 x 3 mean", box_mean(pixels[0]), box_mean(pixels[1]))):
        largest = numpy.abs(first - second).max(axis=2)
        beyond = (largest > 8).sum()
        print("pixels differing%s: %d of %d, by more than 8: %d (%.2f%%), largest difference %.0f"
              % (name, (largest > 0).sum(), largest.size, beyond, 100.0 * beyond / largest.size,
                 largest.max()))
    if seam_fraction is not None and beyond > seam_fraction * largest.size:
        print("ERROR: %s differs from %s by more than 8 in %d pixels after a 3 x 3 mean "
              "(at most %.2f%% allowed)" % (image, baseline, beyond, 100.0 * seam_fraction))
        matches = False
    return matches


def rgb_pixels(reader):
    """A PNG reader's image as rows of RGB, in float."""
    width, height, _ = reader.GetOutput().GetDimensions()
    scalars = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return scalars[:, :3].astype(float).reshape(height, width, 3)


def box_mean(pixels):
    """Each pixel the mean of its 3 x 3 neighbourhood (edges repeated)."""
    padded = numpy.pad(pixels, ((1, 1), (1, 1), (0, 0)), mode="edge")
    height, width = pixels.shape[:2]
    return sum(padded[i:i + height, j:j + width] for i in range(3) for j in range(3)) / 9.0
