"""pvbatch: an anatomy and its registration's transform drawn together by
DeformCast Anatomy And Field, each on its own grid, without a resampling
step; one rank and two.

    pvbatch PluginPair.py ELASTIX_CHAIN FRAME OUT_DIR BASELINE THRESHOLD SEAM_FRACTION

- the anatomy is a MetaImage on a 2.5 mm grid whose box holds the chain's
  rotated 2 x 2.5 x 3 mm grid and reaches beyond it, axis-aligned (FRAME
  axis-aligned) or the same image flipped in x and y (FRAME flipped: a
  direction matrix, as NIfTI's RAS files have in LPS), which draws the
  same picture;
  the field is elastix's chain (affine then B-spline), opened with the
  transform reader;
- the pair shows as Deformation Volume by itself (its hints), its bounds
  are the union of the two grids' bounds, the representation takes it as
  a pair (PrintSelf: Paired), the chain is exact at every sample
  (DerivativeInUse), and under mpiexec each rank draws its slab of the
  union ("Slab r of 2"), flipped too (the representation undoes the flip
  on the same points, as VTK's ray caster crops only a volume without a
  direction matrix);
- the image is compared with its baseline, the one-rank image: under
  mpiexec as the seam allows (deformcast_paraview_testing).
"""
import os
import re
import sys

import numpy

from paraview import servermanager
from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
chain, frame, out, baseline, threshold, seam_fraction = sys.argv[1:7]
flipped = {"axis-aligned": False, "flipped": True}[frame]
os.makedirs(out, exist_ok=True)
def write_anatomy(path):
    """A head-like phantom: a bright shell, a darker inside, two bright
    blobs, on a grid around the chain's."""
    size, spacing, origin = numpy.array([47, 49, 33]), 2.5, numpy.array([-75.0, -40.0, -35.0])
    axes = numpy.array([-1.0, -1.0, 1.0]) if flipped else numpy.ones(3)
    origin = numpy.where(axes < 0, origin + spacing * (size - 1), origin)
    k, j, i = numpy.meshgrid(*(numpy.arange(n) for n in size[::-1]), indexing="ij")
    x, y, z = (origin[a] + axes[a] * spacing * index for a, index in enumerate((i, j, k)))
    radius = numpy.sqrt(((x + 18) / 42) ** 2 + ((y - 19) / 44) ** 2 + ((z - 4) / 30) ** 2)
    shell = numpy.exp(-((radius - 0.9) / 0.08) ** 2)
    inside = 0.4 * (radius < 0.85)
    blobs = sum(numpy.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / 40.0)
                for cx, cy, cz in ((-30, 10, 10), (0, 30, 0)))
    values = (100 * (shell + inside + blobs)).astype(numpy.float32)
    with open(path, "wb") as image:
        image.write(("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\n" % tuple(size)).encode())
        image.write(("ElementSpacing = %g %g %g\nOffset = %g %g %g\n"
                     % ((spacing,) * 3 + tuple(origin))).encode())
        # MetaIO's TransformMatrix lists the direction column by column.
        image.write(("TransformMatrix = %g 0 0 0 %g 0 0 0 %g\n" % tuple(axes)).encode())
        image.write(b"ElementType = MET_FLOAT\nElementDataFile = LOCAL\n")
        image.write(values.tobytes())


anatomy_path = os.path.join(out, "anatomy.mha")
write_anatomy(anatomy_path)
anatomy = DeformCastFieldReader(FileName=anatomy_path)
field = DeformCastTransformReader(FileName=chain)
pair = DeformCastAnatomyAndField(Anatomy=anatomy, Field=field)
pair.UpdatePipeline()

union = numpy.array([source.GetDataInformation().GetBounds() for source in (anatomy, field)])
expected = numpy.ravel(numpy.column_stack((union[:, ::2].min(axis=0), union[:, 1::2].max(axis=0))))
bounds = numpy.array(pair.GetDataInformation().GetBounds())
check(numpy.allclose(bounds, expected, atol=1e-6),
      "the pair's bounds are %s, not the union of its grids' %s" % (bounds, expected))

view = deformation_view()
display = Show(pair, view)
check(display.Representation == "Deformation Volume",
      "the pair shows as %s, not Deformation Volume" % display.Representation)
ColorBy(display, ("POINTS", "Scalars"))
display.DeformationField = ["POINTS", "Displacement"]
display.ContourSharpness = 3.0
transfer = GetColorTransferFunction("Scalars")
transfer.ApplyPreset("Grayscale", True)
opacity = GetOpacityTransferFunction("Scalars")
opacity.Points = [0.0, 0.0, 0.5, 0.0, 140.0, 0.05, 0.5, 0.0]
display.ScalarTransferFunction = 1
# Set after paraview.simple's first render, which resets the camera.
Render(view)
look_at_bounds(view, bounds, [0.0, -2.9, 1.45])
Render(view)

display.UpdatePropertyInformation()
used = display.GetProperty("DerivativeInUse").GetData()
print("derivatives: %s" % used)
check(used.startswith("exact: "), "the chain is drawn '%s', not exactly at every sample" % used)
printed = str(display.GetClientSideObject().GetActiveRepresentation())
paired = re.search(r"Paired: (\w+)", printed).group(1)
slab = re.search(r"Slab: (\d+) of (\d+)", printed).groups()
print("paired: %s, slab %s of %s" % (paired, slab[0], slab[1]))
check(paired == "yes", "the representation did not take the pair")
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
check(int(slab[1]) == ranks, "%s slabs for %d ranks" % (slab[1], ranks))

image = os.path.join(out, "PluginPair.png")
SaveScreenshot(image, view, ImageResolution=[320, 320])
if failures or not image_matches_baseline(image, baseline, float(threshold), float(seam_fraction)):
    sys.exit(1)
