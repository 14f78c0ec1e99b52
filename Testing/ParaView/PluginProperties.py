"""pvbatch, trace style: every property the plugin exposes set once, as a
trace of the GUI would, then read back from the VTK objects (PrintSelf), so
XML that names a method that does not exist, or the wrong one, fails.

    pvbatch PluginProperties.py OUT.png

DEFORMCAST_PLUGIN_XML names the plugin's XML, whose parameters must all be
set here.

Ends with one frame of the Deformation Volume on field-only data (no colour
array): every mode switched on at once must still render.
"""
import os
import re
import sys
from xml.etree import ElementTree

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())

# The source, every preset.
source = SyntheticDeformation()
for preset in ("fig6", "knee", "fig2"):
    source.Preset = preset
    source.UpdatePipeline()
source.ComputeAnalyticJacobian = 1
source.SyntheticOutputPrecision = "Double"
source.UpdatePipeline()
assert "AnalyticJacobian" in source.PointData.keys(), source.PointData.keys()
assert source.GetDataInformation().GetExtent() == (0, 63, 0, 63, 0, 63)

# The measures filter.
measures = DeformationMeasures(Input=source)
measures.DisplacementArray = ["POINTS", "Displacement"]
measures.MeasuresDerivativeMethod = "Gaussian"
measures.MeasuresScale = 2.0
measures.MeasuresSigma = [1.5, 1.0, 0.5]
measures.KernelRadiusFactor = 2.5
measures.MeasuresReverseSemantics = 1
measures.ComputeMagnitudeArray = 1
measures.ComputeDeterminantArray = 1
measures.ComputeGrowthArray = 1
measures.ComputeFoldMaskArray = 1
measures.ComputeLogDeterminantArray = 1
measures.ComputeJacobianArray = 1
measures.MeasuresOutputPrecision = "Double"
measures.MeasuresFoldCriterion = "Digital"
measures.UpdatePipeline()
for array in ("Magnitude", "Determinant", "Growth", "FoldMask", "LogDeterminant", "Jacobian",
              "NonDiffeomorphicVolume"):
    assert array in measures.PointData.keys(), (array, measures.PointData.keys())

# The contourness filter, on the growth.
contourness = DeformationContourness(Input=measures)
contourness.ContournessScalars = ["POINTS", "Growth"]
contourness.ContournessCameraPosition = [32.0, -70.0, 110.0]
contourness.ContournessViewDirection = [0.0, 1.0, -1.0]
contourness.ContournessParallelProjection = 1
contourness.ContournessSharpness = 3.0
contourness.UpdatePipeline()
assert "Contourness" in contourness.PointData.keys()

# The representation: every parameter of vtkDeformationVolumeProperty.
view = deformation_view()
display = Show(measures, view)
display.SetRepresentationType("Deformation Volume")
display.ColorArrayName = ["POINTS", ""]  # no scalar: the field alone
display.DeformationField = ["POINTS", "Displacement"]
display.FocusMeasure = "Magnitude"
display.DerivativeMethod = "Gaussian"
display.DerivativeScale = 2.5
display.DerivativeSigma = [1.25, 1.5, 1.75]
display.BSplineFiltering = 1
display.ReverseSemantics = 1
display.GrowthColor = [0.25, 0.5, 0.75]
display.ShrinkageColor = [0.75, 0.5, 0.25]
display.MagnitudeColor = [0.125, 0.25, 0.375]
display.LimbDarkening = 0.25
display.ShowFolds = 0
display.FoldColor = [0.5, 0.25, 0.125]
display.FoldOpacity = 0.375
display.FoldCriterion = "Digital"
display.GrowthOpacityFunction = CreatePiecewiseFunction(Points=[0, 0, 0.5, 0, 0.2, 0.4, 0.5, 0, 1, 0.4, 0.5, 0])
display.MagnitudeOpacityFunction = CreatePiecewiseFunction(Points=[0, 0, 0.5, 0, 1, 0.3, 0.5, 0, 3, 0.3, 0.5, 0])
display.DeformationOpacityUnitDistance = 1.5
display.StaticContext = 0
display.ContourSharpness = 5.5
display.ContourColor = [0.375, 0.125, 0.25]
display.ContourOpacityFunction = CreatePiecewiseFunction(Points=[0, 0, 0.5, 0, 0.1, 0.2, 0.5, 0, 1, 0.2, 0.5, 0])
display.ScalarTransferFunction = 1
display.Morph = 0.75
display.Overlay = 1
display.OverlayMorph = 2.5
display.OverlayColor = [0.625, 0.75, 0.875]
display.Smear = 1
display.SmearLength = 2.25
display.SmearSamples = 12
display.SmearSeed = 7
display.SmearDensity = 0.0125
display.SmearColor = [0.875, 0.75, 0.625]
display.SmearOpacity = 0.875
display.FocusInterest = [0.125, 0.375]
display.StaticContextInterest = [0.0625, 0.125]
display.DynamicContextInterest = [0.25, 1.75]
display.FocusWeight = 0.5
display.StaticContextWeight = 0.625
display.DynamicContextWeight = 0.375
display.Stripes = 1
display.StripeWidth = 3.5
display.StripeColoring = "Angle to the surface"
display.StripeColor = [0.25, 0.125, 0.5]
display.StripeMagnitudeMaximum = 4.5
display.DeformationLighting = 1
display.DeformationAmbient = 0.125
display.DeformationDiffuse = 0.625
display.DeformationSpecular = 0.5
display.DeformationSpecularPower = 12.0
display.EmptySpaceSkipping = 0
display.GrowthStorage = "Float Texture"
display.ScalarGradientStorage = "Live"
Render(view)

# Read back: the Deformation Volume's VTK object prints its
# vtkDeformationVolumeProperty.
failures = 0
printed = str(display.GetClientSideObject().GetActiveRepresentation())
field_array = re.search(r"^\s*FieldArray: (.*)$", printed, re.MULTILINE).group(1)
printed = printed[printed.index("DeformationProperty:"):]
expected = {
    "FocusMeasure": "MAGNITUDE", "DerivativeMethod": "GAUSSIAN", "Scale": "2.5",
    "Sigma": "1.25 1.5 1.75", "BSplineFiltering": "On", "ReverseSemantics": "On", "GrowthColor": "0.25 0.5 0.75",
    "ShrinkageColor": "0.75 0.5 0.25", "MagnitudeColor": "0.125 0.25 0.375",
    "LimbDarkening": "0.25", "ShowFolds": "Off", "FoldColor": "0.5 0.25 0.125",
    "FoldOpacity": "0.375", "FoldCriterion": "digital", "OpacityUnitDistance": "1.5", "StaticContext": "Off",
    "ContourSharpness": "5.5", "ContourColor": "0.375 0.125 0.25",
    "ScalarTransferFunction": "On", "Morph": "0.75", "Overlay": "On", "OverlayMorph": "2.5",
    "OverlayColor": "0.625 0.75 0.875", "Smear": "On", "SmearLength": "2.25",
    "SmearSamples": "12", "SmearSeed": "7", "SmearDensity": "0.0125",
    "SmearColor": "0.875 0.75 0.625", "SmearOpacity": "0.875", "FocusInterest": "0.125 0.375",
    "StaticContextInterest": "0.0625 0.125", "DynamicContextInterest": "0.25 1.75",
    "FocusWeight": "0.5", "StaticContextWeight": "0.625", "DynamicContextWeight": "0.375",
    "Stripes": "On", "StripeWidth": "3.5", "StripeColoring": "STRIPE_ANGLE",
    "StripeColor": "0.25 0.125 0.5", "StripeMagnitudeMaximum": "4.5", "Lighting": "On",
    "Ambient": "0.125", "Diffuse": "0.625", "Specular": "0.5", "SpecularPower": "12",
    "EmptySpaceSkipping": "Off", "GrowthStorage": "FLOAT_TEXTURE in use FLOAT_TEXTURE",
    "ScalarGradientStorage": "LIVE",
}
if field_array != "Displacement":
    print("ERROR: FieldArray is %s" % field_array)
    failures += 1
for key, value in expected.items():
    match = re.search(r"^\s*%s: (.*)$" % key, printed, re.MULTILINE)
    got = re.sub(r"[,()]", " ", match.group(1)).split() if match else None
    if got != value.split():
        print("ERROR: %s is %s, not %s" % (key, got, value))
        failures += 1
for key in ("GrowthOpacity", "MagnitudeOpacity", "ContourOpacity"):
    function = getattr(display, key + "Function").GetClientSideObject()
    address = re.search(r"\((0x[0-9a-f]+)\)", str(function)).group(1)
    match = re.search(r"^\s*%s: (0x[0-9a-f]+)" % key, printed, re.MULTILINE)
    if not match or int(match.group(1), 16) != int(address, 16):
        print("ERROR: %s is not the function set" % key)
        failures += 1

# Every parameter the XML exposes was set above.
xml = ElementTree.parse(os.environ["DEFORMCAST_PLUGIN_XML"])
parameters = xml.find(".//Proxy[@name='DeformationVolumeProperty']")
exposed = [element.get("name") for element in parameters if element.get("name")]
unset = sorted(name for name in exposed if display.SMProxy.GetProperty(name).IsValueDefault())
if unset:
    print("ERROR: exposed but not set: %s" % ", ".join(unset))
    failures += 1
print("%d parameters set and read back" % len(exposed))

SaveScreenshot(sys.argv[1], view, ImageResolution=[320, 320])
# Only a failure exits: pvbatch's own ending closes its windows in order.
if failures:
    sys.exit(1)
