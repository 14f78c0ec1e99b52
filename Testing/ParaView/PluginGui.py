"""The GUI (paraview --test-script): the plugin loads, its source, filters
and representation get their panels built from the XML, and one frame of
the Deformation Volume renders; ParaView reports bad panel XML as warnings,
which fail the test.
"""
import os

from paraview.simple import *

LoadPlugin(os.environ["DEFORMCAST_PLUGIN"], remote=False, ns=globals())
field = SyntheticDeformation(Preset="knee")
Show(field)
measures = DeformationMeasures(Input=field)
contourness = DeformationContourness(Input=measures)
Show(contourness)
Hide(contourness)
SetActiveSource(measures)
display = Show(measures)
display.SetRepresentationType("Deformation Volume")
ColorBy(display, ("POINTS", "Magnitude"))
Render()
