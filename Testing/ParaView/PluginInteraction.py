"""pvbatch: the Deformation Volume's property is Interacting during
ParaView's interactive renders and not during still ones, so that automatic
growth storage renders live while the camera moves and from the texture
once it rests.

    pvbatch PluginInteraction.py

Read back from the representation's PrintSelf (its DeformationProperty).
"""
import re
import sys

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
source, measures = fig2_measures(globals())
view = deformation_view(120, 120)
display = Show(measures, view)
display.SetRepresentationType("Deformation Volume")
display.ColorArrayName = ["POINTS", ""]
display.DeformationField = ["POINTS", "Displacement"]


def interacting():
    printed = str(display.GetClientSideObject().GetActiveRepresentation())
    return re.search(r"Interacting: (\w+)", printed).group(1)


# The server manager's renders, as the GUI's render view calls them.
failed = False
for render, expected in (("StillRender", "Off"), ("InteractiveRender", "On"),
                         ("StillRender", "Off")):
    getattr(view.SMProxy, render)()
    state = interacting()
    print("%s: Interacting %s" % (render, state))
    if state != expected:
        print("ERROR: Interacting is %s after %s, not %s" % (state, render, expected))
        failed = True
if failed:
    sys.exit(1)
