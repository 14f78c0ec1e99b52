"""pvpython: the plugin loads with LoadPlugin, and its source and measures
filter run, giving the growth the source's analytic Jacobian gives.

    pvpython PluginPvpython.py

Debian's pvpython puts /lib/python3/dist-packages (where python3-vtk9's
vtkmodules live) before PYTHONPATH on sys.path, and ParaView's own modules
must win: PYTHONPATH goes first before anything of ParaView is imported.
"""
import os
import sys

sys.path[:0] = [path for path in os.environ["PYTHONPATH"].split(os.pathsep) if path]

from deformcast_paraview_testing import *  # noqa: E402,F401,F403

load_plugin(globals())
source, measures = fig2_measures(globals())
measures.UpdatePipeline()
growth = measures.PointData["Growth"].GetRange()
analytic = source.PointData["AnalyticGrowth"].GetRange()
print("growth %s, analytic %s" % (growth, analytic))
# Central differences at h = 1 on fig. 2's smooth blobs: within 0.05 of the
# analytic extremes (the module's own tests bound the error voxel by voxel).
if not all(abs(g - a) < 0.05 for g, a in zip(growth, analytic)):
    print("ERROR: the plugin's growth range is not the analytic one")
    sys.exit(1)
