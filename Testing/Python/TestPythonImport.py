"""import deformcast works and mixes with vtkmodules: a synthetic field
through the measures filter, in a pipeline of VTK's own classes.

    python3 TestPythonImport.py [PREFIX]

With PREFIX, the package must be imported from there (the install tree).
"""
import os
import sys

from vtkmodules.vtkImagingCore import vtkImageShiftScale  # noqa: F401 (a VTK class beside ours)

import deformcast

if len(sys.argv) > 1 and not deformcast.__file__.startswith(sys.argv[1]):
    sys.exit("ERROR: deformcast was imported from %s, not from %s" % (deformcast.__file__, sys.argv[1]))

expected = {"vtkDeformationMeasures", "vtkDeformationContourness", "vtkDeformationFieldReader",
            "vtkDeformationVolumeMapper", "vtkDeformationVolumeProperty",
            "vtkDeformationStatistics", "vtkSyntheticDeformationSource", "vtkSyntheticKneeSource"}
missing = sorted(name for name in expected if not hasattr(deformcast, name))
if missing:
    sys.exit("ERROR: deformcast lacks " + ", ".join(missing))

# One version, from the project's VERSION file.
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "VERSION")) as file:
    version = file.read().strip()
if deformcast.__version__ != version or deformcast.vtkDeformationVersion.GetVersion() != version:
    sys.exit("ERROR: deformcast.__version__ is %r, VERSION says %r" % (deformcast.__version__, version))

source = deformcast.vtkSyntheticDeformationSource()
source.SetPreset("fig2")
measures = deformcast.vtkDeformationMeasures()
measures.SetInputConnection(source.GetOutputPort())
measures.Update()
growth = measures.GetOutput().GetPointData().GetArray("Growth").GetRange()
analytic = source.GetOutput().GetPointData().GetArray("AnalyticGrowth").GetRange()
print("growth range %s, analytic %s (from %s)" % (growth, analytic, deformcast.__file__))
if not (abs(growth[0] - analytic[0]) < 0.05 and abs(growth[1] - analytic[1]) < 0.05):
    sys.exit("ERROR: the measured growth range is not the analytic one")
