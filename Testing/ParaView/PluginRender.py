"""pvbatch: synthetic source -> Deformation Measures -> Deformation Volume ->
SaveScreenshot, compared with a baseline.

    pvbatch PluginRender.py context|focus OUT.png BASELINE.png THRESHOLD

The scene is fig. 2's field: with "context" its Magnitude is the scalar on
the same image, growth and shrinkage (focus) among the contours of |u|
(static context); with "focus" the field is drawn alone (fig. 2b). Under
mpiexec each rank renders its piece and ParaView composites them in order.
"""
import sys

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
source, measures = fig2_measures(globals())
view = deformation_view()
display = Show(measures, view)
display.SetRepresentationType("Deformation Volume")
mode, image, baseline, threshold = sys.argv[1:5]
if mode == "context":
    ColorBy(display, ("POINTS", "Magnitude"))
else:
    display.ColorArrayName = ["POINTS", ""]
display.DeformationField = ["POINTS", "Displacement"]
display.ContourSharpness = 4.0
Render(view)
SaveScreenshot(image, view, ImageResolution=[320, 320])
compare_with_baseline(image, baseline, float(threshold))
