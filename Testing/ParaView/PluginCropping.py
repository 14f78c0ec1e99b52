"""pvbatch: the Deformation Volume cropped as ParaView's cropping properties
say, on one rank and on two.

    pvbatch PluginCropping.py OUT_PREFIX

fig. 2's field is stretched onto a grid of spacing 2 whose origin is not 0
(its vectors doubled with it: the same Jacobian, the same picture, twice
as large), so that its data bounds and its whole extent differ: ParaView 5.11 places
the cropping planes at CroppingOrigin + DataBounds * CroppingScale, 5.13
and later at CroppingOrigin + WholeExtent * CroppingScale (ParaView commit
c82b939a, which fixed the planes of distributed data). The properties are
set as each release reads them to keep x <= CROP_X. Seen along z in
parallel projection, the image's columns left of CROP_X are then those of
the uncropped image, and those right of it background; the uncropped image
has growth there, so the test can fail. Writes OUT_PREFIX.png (uncropped)
and OUT_PREFIXCropped.png.
"""
import re
import sys

import numpy
from paraview import servermanager

from deformcast_paraview_testing import *  # noqa: F401,F403

CROP_X = 50.0
SIZE = 320
# Only spacing and origin change: the pieces and ghost levels that two ranks
# ask for pass through as they are.
STRETCH = """
from vtkmodules.vtkCommonDataModel import vtkDataObject
info = self.GetOutputInformation(0)
info.Set(vtkDataObject.SPACING(), 2.0, 2.0, 2.0)
info.Set(vtkDataObject.ORIGIN(), -20.0, 0.0, 0.0)
"""
STRETCH_DATA = """
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
stretched = self.GetOutputDataObject(0)
stretched.ShallowCopy(self.GetInputDataObject(0, 0))
stretched.SetSpacing(2.0, 2.0, 2.0)
stretched.SetOrigin(-20.0, 0.0, 0.0)
doubled = numpy_to_vtk(2.0 * vtk_to_numpy(stretched.GetPointData().GetArray("Displacement")), deep=1)
doubled.SetName("Displacement")
stretched.GetPointData().AddArray(doubled)
"""

out_prefix = sys.argv[1]
load_plugin(globals())
source = SyntheticDeformation(Preset="fig2")
grid = ProgrammableFilter(Input=source, RequestInformationScript=STRETCH, Script=STRETCH_DATA)
grid.UpdatePipeline()
info = grid.GetDataInformation()
bounds, extent = info.GetBounds(), info.GetExtent()

view = deformation_view(SIZE, SIZE)
display = Show(grid, view)
display.SetRepresentationType("Deformation Volume")
display.ColorArrayName = ["POINTS", ""]
display.DeformationField = ["POINTS", "Displacement"]
# After the first render, which resets the camera.
Render(view)
center = [0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]) for axis in range(3)]
half_height = 0.5 * (bounds[3] - bounds[2]) + 4.0
view.CameraParallelProjection = 1
view.CameraPosition = [center[0], center[1], center[2] + 200.0]
view.CameraFocalPoint = center
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = half_height


def pixels(path):
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[SIZE, SIZE])
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return rgb_pixels(reader)


uncropped = pixels(out_prefix + ".png")
# Two ranks draw a piece each, which the representation crops to itself.
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
printed = str(display.GetClientSideObject().GetActiveRepresentation())
distributed = re.search(r"Distributed: (\w+)", printed).group(1) == "yes"
print("%d ranks, distributed: %s" % (ranks, distributed))

# What ParaView's box widget sets for the box [bounds[0], CROP_X] x the
# whole of y and z: each release's reference (data bounds or whole extent)
# mapped onto the box.
version = (servermanager.vtkSMProxyManager.GetVersionMajor(),
           servermanager.vtkSMProxyManager.GetVersionMinor())
reference = bounds if version < (5, 13) else extent
box = [bounds[0], CROP_X] + list(bounds[2:])
scale = [(box[2 * a + 1] - box[2 * a]) / (reference[2 * a + 1] - reference[2 * a]) for a in range(3)]
origin = [box[2 * a] - reference[2 * a] * scale[a] for a in range(3)]
display.CroppingOrigin = origin
display.CroppingScale = scale
display.UseCropping = 1
cropped = pixels(out_prefix + "Cropped.png")
printed = str(display.GetClientSideObject().GetActiveRepresentation())
planes = [float(value) for value in
          re.search(r"CroppingRegionPlanes: ([-0-9.e ]+)\n", printed).group(1).split()]
print("cropping planes %s, the box %s" % (planes, box))

# The column of x = CROP_X, and a margin of two pixels for the rays' steps.
column = int(round((CROP_X - (center[0] - half_height)) / (2.0 * half_height) * SIZE))
background = numpy.array([255.0, 255.0, 255.0])
kept = numpy.abs(cropped[:, :column - 2] - uncropped[:, :column - 2]).max(axis=2)
removed = numpy.abs(cropped[:, column + 2:] - background).max(axis=2)
content = numpy.abs(uncropped[:, column + 2:] - background).max(axis=2)
print("ParaView %d.%d, reference %s, CroppingOrigin %s, CroppingScale %s" % (
    version + (list(reference), origin, scale)))
print("x <= %g kept: %d of %d pixels differ by more than 8 from the uncropped image" % (
    CROP_X, (kept > 8).sum(), kept.size))
print("x > %g: %d of %d pixels not background (uncropped: %d)" % (
    CROP_X, (removed > 8).sum(), removed.size, (content > 8).sum()))
failed = False
# One rank crops to the box; two crop each piece to its share of it.
outside = [planes[2 * a] < box[2 * a] - 1e-6 or planes[2 * a + 1] > box[2 * a + 1] + 1e-6
           for a in range(3)]
if any(outside) or (ranks == 1 and numpy.abs(numpy.subtract(planes, box)).max() > 1e-6):
    print("ERROR: the cropping planes %s are not those of the box %s" % (planes, box))
    failed = True
if distributed != (ranks > 1):
    print("ERROR: %d ranks, but the representation is%s distributed" % (
        ranks, "" if distributed else " not"))
    failed = True
if (content > 8).sum() < 200:
    print("ERROR: the uncropped image has no growth beyond x = %g: the test could not fail" % CROP_X)
    failed = True
if (removed > 8).sum() > 0:
    print("ERROR: the cropped image shows the volume beyond x = %g" % CROP_X)
    failed = True
if (kept > 8).sum() > 0.002 * kept.size:
    print("ERROR: cropping changed the image where x <= %g" % CROP_X)
    failed = True
if failed:
    sys.exit(1)
