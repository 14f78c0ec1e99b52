"""pvpython: the README's slice view from ParaView's own filters
(Examples/ParaView/slice_view.py) on fig. 2's field: every node of the
warped grid is x + u(x) projected into the plane, u the field's own value
at that voxel (within 1e-4 mm), and the picture (without its legend)
matches its baseline.

    pvpython PluginSliceView.py OUT.png BASELINE.png THRESHOLD
"""
import os
import sys

sys.path[:0] = [path for path in os.environ["PYTHONPATH"].split(os.pathsep) if path]
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "Examples", "ParaView"))

from deformcast_paraview_testing import *  # noqa: E402,F401,F403
import slice_view  # noqa: E402

out, baseline, threshold = sys.argv[1], sys.argv[2], float(sys.argv[3])
load_plugin(globals())
field = SyntheticDeformation(Preset="fig2")
view = deformation_view(400, 320)
proxies = slice_view.slice_view(globals(), field, view)
# The legend's text is set by each ParaView's fonts: the baseline, shared by
# ParaView 5.11 to 6.1, holds the picture alone.
GetScalarBar(GetColorTransferFunction("Growth"), view).Visibility = 0
Render(view)
SaveScreenshot(out, view, ImageResolution=[400, 320])

source = servermanager.Fetch(field)
grid = servermanager.Fetch(proxies["grid_in_plane"])
warped = servermanager.Fetch(proxies["warped"])
displacement = source.GetPointData().GetArray("Displacement")
worst, nodes = 0.0, grid.GetNumberOfPoints()
for node in range(nodes):
    x = grid.GetPoint(node)
    voxel = source.FindPoint(x)
    u = displacement.GetTuple3(voxel)
    expected = (x[0] + u[0], x[1] + u[1], x[2])
    moved = warped.GetPoint(node)
    error = max(max(abs(moved[a] - expected[a]) for a in range(3)),
                max(abs(x[a] - source.GetPoint(voxel)[a]) for a in range(3)))
    worst = max(worst, error)
print("%d grid nodes: largest distance from x + u(x) in the plane %.3g mm" % (nodes, worst))
if nodes < 400 or not worst <= 1e-4:
    print("ERROR: the warped grid is not x + u(x) projected into the plane")
    sys.exit(1)
compare_with_baseline(out, baseline, threshold)
