"""pvbatch: synthetic source -> Deformation Measures -> Deformation Volume ->
SaveScreenshot, compared with a baseline.

    pvbatch PluginRender.py OUT.png BASELINE.png THRESHOLD

The scene is fig. 2's field with its Magnitude as the scalar on the same
image: growth and shrinkage (focus) among the contours of |u| (static
context). Under mpiexec each rank renders its piece and ParaView
composites them in order.
"""
import sys

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
source, measures = fig2_measures(globals())
view = deformation_view()
display = Show(measures, view)
display.SetRepresentationType("Deformation Volume")
ColorBy(display, ("POINTS", "Magnitude"))
display.DeformationField = ["POINTS", "Displacement"]
display.ContourSharpness = 4.0
Render(view)
SaveScreenshot(sys.argv[1], view, ImageResolution=[320, 320])
compare_with_baseline(sys.argv[1], sys.argv[2], float(sys.argv[3]))
