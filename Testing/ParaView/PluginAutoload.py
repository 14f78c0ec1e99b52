"""pvbatch with PV_PLUGIN_PATH naming the installed plugin's folder: the
plugin loads without LoadPlugin and its source runs (the knee preset's
49 x 49 x 40 grid).
"""
import sys

import paraview.simple
from paraview.simple import *  # noqa: F401,F403

if not hasattr(paraview.simple, "SyntheticDeformation"):
    print("ERROR: PV_PLUGIN_PATH did not load the plugin")
    sys.exit(1)
source = SyntheticDeformation(Preset="knee")
source.UpdatePipeline()
points = source.GetDataInformation().GetNumberOfPoints()
print("knee preset: %d points" % points)
if points != 49 * 49 * 40:
    print("ERROR: the knee preset has %d points" % points)
    sys.exit(1)
