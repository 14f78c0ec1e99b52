"""The plugin's measures equal the module's CPU reference.

    python3 CompareMeasures.py [--ranks N] [--mpiexec MPIEXEC] PVBATCH OUT_DIR

Runs PluginMeasures.py with pvbatch (under mpiexec with N ranks when N > 1;
its PYTHONPATH is the environment's PVBATCH_PYTHONPATH),
then computes the same measures of the saved field with the module's
vtkDeformationMeasures through the deformcast Python package (Debian's
python3, VTK 9.1) and compares every array point by point.
"""
import argparse
import os
import subprocess
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPImageDataReader

import deformcast

parser = argparse.ArgumentParser()
parser.add_argument("--ranks", type=int, default=1)
parser.add_argument("--mpiexec", default="mpiexec")
parser.add_argument("pvbatch")
parser.add_argument("out")
arguments = parser.parse_args()

os.makedirs(arguments.out, exist_ok=True)
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "PluginMeasures.py")
command = [arguments.pvbatch, script, arguments.out]
if arguments.ranks > 1:
    command = [arguments.mpiexec, "--allow-run-as-root", "--oversubscribe",
               "-n", str(arguments.ranks), "-x", "DISPLAY", "-x", "PYTHONPATH",
               "-x", "DEFORMCAST_PLUGIN"] + command
print(" ".join(command), flush=True)
# pvbatch takes ParaView's Python (PVBATCH_PYTHONPATH), this script VTK 9.1's.
environment = dict(os.environ, PYTHONPATH=os.environ["PVBATCH_PYTHONPATH"])
subprocess.run(command, check=True, env=environment)


def read(path, reader_class):
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


field = read(os.path.join(arguments.out, "field.pvti"), vtkXMLPImageDataReader)
failures = 0
for name, configure in (
        ("central", lambda m: (m.SetScale(2.5), m.ComputeJacobianOn())),
        ("gaussian", lambda m: (m.SetDerivativeMethodToGaussian(), m.SetSigma(1.5, 1.0, 0.5)))):
    plugin = read(os.path.join(arguments.out, name + ".pvti"), vtkXMLPImageDataReader)
    reference = deformcast.vtkDeformationMeasures()
    configure(reference)
    reference.SetInputData(field)
    reference.Update()
    expected = reference.GetOutput()
    if plugin.GetExtent() != expected.GetExtent():
        print("ERROR: %s: extent %s, the reference's %s" % (name, plugin.GetExtent(), expected.GetExtent()))
        failures += 1
        continue
    arrays = ["Magnitude", "Determinant", "Growth", "FoldMask"] + (["Jacobian"] if name == "central" else [])
    for array in arrays:
        got = vtk_to_numpy(plugin.GetPointData().GetArray(array)).astype(numpy.float64)
        want = vtk_to_numpy(expected.GetPointData().GetArray(array)).astype(numpy.float64)
        difference = numpy.max(numpy.abs(got - want))
        print("%s %s: %d points, largest difference %g" % (name, array, want.shape[0], difference))
        # The same code on the same grid: equal up to float round-off.
        if not difference <= 1e-6:
            print("ERROR: %s %s differs from the CPU reference by %g" % (name, array, difference))
            failures += 1
sys.exit(1 if failures else 0)
