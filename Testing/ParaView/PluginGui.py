"""The GUI (paraview --script, RunGui.cmake): the plugin loads, its source,
filters and representation get their panels built from the XML, one
frame of the Deformation Volume renders and the statistics' table shows in
a spreadsheet view; ParaView reports bad panel XML and
failed filters on stderr, which fails the test. (Debian's paraview plays no
Python through --test-script.)
"""
import os

from paraview.simple import *

LoadPlugin(os.environ["DEFORMCAST_PLUGIN"], remote=False, ns=globals())
field = SyntheticDeformation(Preset="knee")
Show(field)
measures = DeformationMeasures(Input=field)
contourness = DeformationContourness(Input=measures, ContournessScalars=["POINTS", "Growth"])
Show(contourness)
Hide(contourness)
SetActiveSource(measures)
display = Show(measures)
display.SetRepresentationType("Deformation Volume")
ColorBy(display, ("POINTS", "Magnitude"))
Render()
# Deformation Statistics: its panel (the field and two optional inputs) and
# its table in a spreadsheet view.
statistics = DeformationStatistics(Input=SyntheticDeformation(Preset="fig2"))
spreadsheet = CreateView("SpreadSheetView")
Show(statistics, spreadsheet)
Render(spreadsheet)
# The GUI keeps the script's output in its own window: the end is marked in
# a file the test checks.
with open(os.environ["DEFORMCAST_GUI_MARK"], "w") as mark:
    mark.write("%s %s\n" % (display.Representation, ", ".join(
        name for name in display.ListProperties() if name.startswith("Smear"))))
