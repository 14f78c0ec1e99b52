"""pvbatch: the plugin's measures of fig. 2's field, saved for comparison.

    pvbatch PluginMeasures.py OUT_DIR

Writes OUT_DIR/field.pvti (the source) and, for central differences at
h = 2.5 and Gaussian derivatives at sigma = (1.5, 1, 0.5), OUT_DIR/central.pvti
and OUT_DIR/gaussian.pvti: one piece per rank, each piece the rank's share
without ghost layers, so a seam that took a clamped stencil would differ.
"""
import os
import sys

from deformcast_paraview_testing import *  # noqa: F401,F403

load_plugin(globals())
out = sys.argv[1]
source, central = fig2_measures(globals(), MeasuresScale=2.5, ComputeJacobianArray=1)
gaussian = DeformationMeasures(Input=source, MeasuresDerivativeMethod=1,
                               MeasuresSigma=[1.5, 1.0, 0.5])
SaveData(os.path.join(out, "field.pvti"), source)
SaveData(os.path.join(out, "central.pvti"), central)
SaveData(os.path.join(out, "gaussian.pvti"), gaussian)
