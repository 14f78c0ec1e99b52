"""pvbatch: the scalar context and its deformed styles across the seam of
two ranks. Synthetic source -> Deformation Measures -> Calculator (the
context) -> Deformation Volume; one display drawn in four modes in turn,
each screenshot compared with its baseline.

    pvbatch PluginRenderContext.py OUT_PREFIX BASELINE_DIR THRESHOLD SEAM_FRACTION

The scene is fig. 2's field; the context is |u| + z / 16, whose range
differs between the pieces of a two-rank run (its minimum lies in the
lower, its maximum in the upper), so that each piece must normalise it to
the whole volume's range. The modes: "Static" (the static
context, contours of the scalar), "Morph" (the context at p + 3 u),
"Overlay" (the contours moved by 3 u beside the static ones) and "Smear"
(noise smeared along 3 u, with the morph). The modes follow one another on
one display, as a user changes them: the morph's reach grows the ghost
levels of a two-rank run after its data exists. Each image is written as
OUT_PREFIX<Mode>.png and compared with BASELINE_DIR/PluginContext<Mode>.png,
the one-rank image: VTK's thresholded difference up to THRESHOLD, and at
most SEAM_FRACTION of the pixels differing by more than 8 of 255 after a
3 x 3 mean (deformcast_paraview_testing.image_matches_baseline). Every mode
reads the scalar and its gradient from the texture each piece builds of
its ghost-padded scalar (ScalarGradientStorage automatic).
"""
import os
import re
import sys

from deformcast_paraview_testing import *  # noqa: F401,F403

out_prefix, baseline_dir, threshold, seam_fraction = sys.argv[1:5]
load_plugin(globals())
source, measures = fig2_measures(globals())
context = Calculator(Input=measures, ResultArrayName="Context",
                     Function="Magnitude+coordsZ/16")
view = deformation_view(240, 240)
display = Show(context, view)
display.SetRepresentationType("Deformation Volume")
ColorBy(display, ("POINTS", "Context"))
display.DeformationField = ["POINTS", "Displacement"]
display.ContourSharpness = 4.0
modes = [
    ("Static", {}),
    ("Morph", {"Morph": 3.0}),
    ("Overlay", {"Morph": 0.0, "Overlay": 1, "OverlayMorph": 3.0}),
    ("Smear", {"Overlay": 0, "Morph": 3.0, "Smear": 1, "SmearLength": 3.0,
               "SmearSamples": 8, "SmearDensity": 0.02}),
]
failed = False
for mode, properties in modes:
    for name, value in properties.items():
        setattr(display, name, value)
    Render(view)
    image = "%s%s.png" % (out_prefix, mode)
    SaveScreenshot(image, view, ImageResolution=[240, 240])
    # What the representation was granted and needs (its PrintSelf).
    printed = str(display.GetClientSideObject().GetActiveRepresentation())
    granted = int(re.search(r"GrantedGhostLevels: (\d+)", printed).group(1))
    needed = int(re.search(r"GhostLevelsNeeded: (\d+)", printed).group(1))
    distributed = re.search(r"Distributed: (\w+)", printed).group(1) == "yes"
    print("%s: ghost levels granted %d, needed %d" % (mode, granted, needed))
    if distributed and granted < needed:
        print("ERROR: %s was rendered with %d ghost levels, %d needed" % (mode, granted, needed))
        failed = True
    # Each piece reads s and grad s from the texture it builds of its own
    # ghost-padded scalar: the seam bounds below hold for that path.
    variant = re.search(r"ShaderVariant: (\S+)", printed).group(1)
    print("%s: %s" % (mode, variant))
    if "+scalar-gradient-texture" not in variant:
        print("ERROR: %s did not read the scalar gradient's texture (%s)" % (mode, variant))
        failed = True
    baseline = os.path.join(baseline_dir, "PluginContext%s.png" % mode)
    if not image_matches_baseline(image, baseline, float(threshold), float(seam_fraction)):
        failed = True
if failed:
    sys.exit(1)
