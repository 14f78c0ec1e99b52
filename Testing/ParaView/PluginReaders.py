"""pvbatch: DeformCast's files through ParaView's File > Open (OpenDataFile
picks the reader by the file's name, as the dialog does), and the
Deformation Volume drawing a transform as the transform itself.

    pvbatch PluginReaders.py ANTS_DIR ELASTIX_CHAIN OUT_DIR BASELINE THRESHOLD

- an ANTs warp (reg_1Warp.nii.gz, 5-D NIfTI) opens with DeformCast's field
  reader, its vectors in the point array Displacement;
- a MetaImage field with a rotated direction matrix, as transformix writes
  one, keeps it: the data's bounds are the rotated grid's;
- elastix's TransformParameters.1.txt (affine then B-spline) and ANTs'
  reg_Composite.h5 (affine and a dense warp) open with the transform
  reader, on the grid the files name;
- drawn, the elastix chain is exact at every sample and the composite
  exact at the measure texture's texels, as DerivativeInUse says; the
  chain's image is compared with its baseline (under mpiexec each rank
  reads the chain and draws its piece).
"""
import os
import sys

import numpy

from paraview import servermanager

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
ants, chain, out, baseline, threshold = sys.argv[1:6]
os.makedirs(out, exist_ok=True)
def offered(path):
    """The readers File > Open offers for path (it asks when more than one can)."""
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    found = factory.GetReaders(path, servermanager.ActiveConnection.Session)
    return [found.GetString(i) for i in range(1, found.GetLength(), 3)]


def opened(path, reader):
    """path through File > Open: its reader, where more than one can, the one asked for."""
    check(reader in offered(path), "File > Open offers %s for %s, not %s" % (offered(path), path, reader))
    # paraview.simple names a proxy's function after its label.
    label = {"DeformationFieldReader": "DeformCastFieldReader",
             "DeformationTransformFieldReader": "DeformCastTransformReader"}[reader]
    proxy = globals()[label](FileName=path)
    proxy.UpdatePipeline()
    return proxy


def displacement_components(proxy):
    array = proxy.GetDataInformation().GetPointDataInformation().GetArrayInformation("Displacement")
    return array.GetNumberOfComponents() if array else 0


warp = opened(os.path.join(ants, "reg_1Warp.nii.gz"), "DeformationFieldReader")
check(displacement_components(warp) == 3, "the ANTs warp has no 3-component Displacement")

# A rotated MetaImage field: 30 degrees about z.
angle = numpy.radians(30.0)
direction = numpy.array([[numpy.cos(angle), -numpy.sin(angle), 0.0],
                         [numpy.sin(angle), numpy.cos(angle), 0.0], [0.0, 0.0, 1.0]])
size, spacing, origin = numpy.array([8, 6, 5]), numpy.array([2.0, 3.0, 4.0]), numpy.array([10.0, -5.0, 3.0])
header = os.path.join(out, "rotated.mhd")
with open(header, "w") as text:
    text.write("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\n" % tuple(size))
    text.write("ElementSpacing = %g %g %g\nOffset = %g %g %g\n" % (tuple(spacing) + tuple(origin)))
    # MetaIO's TransformMatrix lists the direction column by column.
    text.write("TransformMatrix = %s\n" % " ".join("%.17g" % v for v in direction.T.ravel()))
    text.write("ElementNumberOfChannels = 3\nElementType = MET_FLOAT\n"
               "ElementDataFile = rotated.raw\n")
numpy.full(3 * size.prod(), 0.5, dtype=numpy.float32).tofile(os.path.join(out, "rotated.raw"))
rotated = opened(header, "DeformationFieldReader")
corners = numpy.array([origin + direction @ (spacing * (size - 1) * numpy.array(c))
                       for c in numpy.ndindex(2, 2, 2)])
expected = numpy.ravel(numpy.column_stack((corners.min(axis=0), corners.max(axis=0))))
bounds = numpy.array(rotated.GetDataInformation().GetBounds())
check(numpy.allclose(bounds, expected, atol=1e-6),
      "the rotated field's bounds are %s, not the rotated grid's %s" % (bounds, expected))

composite = opened(os.path.join(ants, "reg_Composite.h5"), "DeformationTransformFieldReader")
elastix = opened(chain, "DeformationTransformFieldReader")
check(displacement_components(elastix) == 3, "the elastix chain has no 3-component Displacement")

view = deformation_view()
for proxy, exact in ((composite, "exact at the measure texture's texels"), (elastix, "exact: ")):
    display = Show(proxy, view)
    display.SetRepresentationType("Deformation Volume")
    display.ColorArrayName = ["POINTS", ""]
    display.DeformationField = ["POINTS", "Displacement"]
    if proxy is elastix:
        # After paraview.simple's first render, which resets the camera.
        look_at_bounds(view, proxy.GetDataInformation().GetBounds(), [0.0, -2.8, 1.4])
    Render(view)
    display.UpdatePropertyInformation()
    used = display.GetProperty("DerivativeInUse").GetData()
    print("%s: %s" % (proxy.FileName, used))
    check(used.startswith(exact), "%s is drawn '%s', not '%s...'" % (proxy.FileName, used, exact))
    if proxy is composite:
        Hide(proxy, view)
image = os.path.join(out, "PluginReaders.png")
SaveScreenshot(image, view, ImageResolution=[320, 320])
if failures or not image_matches_baseline(image, baseline, float(threshold)):
    sys.exit(1)
