"""The GUI (paraview --script, RunGui.cmake): the plugin loads, its source,
filters and representation get their panels built from the XML, one
frame of the Deformation Volume renders, the statistics' table shows in
a spreadsheet view and DeformCast Anatomy And Field shows as Deformation
Volume; ParaView reports bad panel XML and
failed filters on stderr, which fails the test. (Debian's paraview plays no
Python through --test-script.)
"""
import os

from paraview.simple import *

LoadPlugin(os.environ["DEFORMCAST_PLUGIN"], remote=False, ns=globals())
render_view = GetActiveViewOrCreate("RenderView")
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
# DeformCast Anatomy And Field: its panel (two inputs) and its display,
# drawn as Deformation Volume by its hints, with the derivative it used.
pair = DeformCastAnatomyAndField(Anatomy=measures, Field=field)
SetActiveSource(pair)
pair_display = Show(pair, render_view)
ColorBy(pair_display, ("POINTS", "Magnitude"))
pair_display.DeformationField = ["POINTS", "Displacement"]
Render(render_view)
pair_display.UpdatePropertyInformation()
# The GUI keeps the script's output in its own window: the end is marked in
# a file the test checks.
with open(os.environ["DEFORMCAST_GUI_MARK"], "w") as mark:
    mark.write("%s %s\n" % (display.Representation, ", ".join(
        name for name in display.ListProperties() if name.startswith("Smear"))))
    mark.write("pair: %s, %s\n" % (pair_display.Representation,
                                    pair_display.GetProperty("DerivativeInUse").GetData()))
