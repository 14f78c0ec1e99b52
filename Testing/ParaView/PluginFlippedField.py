"""pvbatch: a field whose direction matrix flips x and y (as NIfTI's RAS
files have in LPS) draws the picture of the same field without one, at one
rank and two. Distributed, the rays are cropped to each piece, which VTK's
ray caster does in the volume's frame only without a direction matrix (a
flipped piece drew nothing): the representation undoes the flip on the
same points.

    pvbatch PluginFlippedField.py FRAME OUT_DIR BASELINE THRESHOLD SEAM_FRACTION

FRAME is axis-aligned or flipped; the field, a blob pushed outward on a 40^3 grid
of 1 mm, is written as a MetaImage and opened with DeformCast's field
reader; the image is compared with BASELINE, the axis-aligned field's at
one rank.
"""
import os
import sys

import numpy

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
frame, out, baseline, threshold, seam_fraction = sys.argv[1:6]
os.makedirs(out, exist_ok=True)
axes = {"axis-aligned": numpy.ones(3), "flipped": numpy.array([-1.0, -1.0, 1.0])}[frame]
size = 40
origin = numpy.where(axes < 0, size - 1.0, 0.0)
k, j, i = numpy.meshgrid(*(numpy.arange(size),) * 3, indexing="ij")
x, y, z = (origin[a] + axes[a] * index for a, index in enumerate((i, j, k)))
weight = 0.3 * numpy.exp(-((x - 15) ** 2 + (y - 22) ** 2 + (z - 20) ** 2) / 50.0)
displacement = numpy.stack([weight * (x - 15), weight * (y - 22), weight * (z - 20)], axis=-1)
path = os.path.join(out, "field.mha")
with open(path, "wb") as image:
    image.write(("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\nElementSpacing = 1 1 1\n"
                 "Offset = %g %g %g\n" % ((size,) * 3 + tuple(origin))).encode())
    # MetaIO's TransformMatrix lists the direction column by column.
    image.write(("TransformMatrix = %g 0 0 0 %g 0 0 0 %g\n" % tuple(axes)).encode())
    image.write(b"ElementNumberOfChannels = 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n")
    image.write(displacement.astype(numpy.float32).tobytes())

field = DeformCastFieldReader(FileName=path)
view = deformation_view(240, 240)
display = Show(field, view)
display.SetRepresentationType("Deformation Volume")
display.ColorArrayName = ["POINTS", ""]
display.DeformationField = ["POINTS", "Displacement"]
# Set after paraview.simple's first render, which resets the camera.
Render(view)
view.CameraPosition = [20.0, -80.0, 60.0]
view.CameraFocalPoint = [20.0, 20.0, 20.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
Render(view)
shot = os.path.join(out, "PluginFlippedField.png")
SaveScreenshot(shot, view, ImageResolution=[240, 240])
if not image_matches_baseline(shot, baseline, float(threshold), float(seam_fraction)):
    sys.exit(1)
