"""Examples/Python/transform_measures.py on an elastix chain: its det J
statistics equal those of transformix's own -jac all on the same grid
(within float's rounding of transformix's file), and the chain's affine
shows in the mean det J, which the nonlinear part alone lacks.

    TestTransformExample.py EXAMPLE TRANSFORM_FILE TRANSFORMIX_JACOBIAN.mha
"""
import re
import subprocess
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy

import deformcast

example, chain, jacobian = sys.argv[1:4]
output = subprocess.run([sys.executable, example, chain], check=True, capture_output=True,
                        text=True).stdout
print(output)
reader = deformcast.vtkDeformationFieldReader()
reader.SetFileName(jacobian)
reader.Update()
truth = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray(0)).astype(float)
pattern = r"%s: det J ([-0-9.]+) to ([-0-9.]+), mean ([-0-9.]+)"
whole = [float(v) for v in re.search(pattern % "whole chain", output).groups()]
for value, expected in zip(whole, (truth.min(), truth.max(), truth.mean())):
    assert abs(value - expected) <= 1e-5 * abs(expected) + 1e-6, (value, expected)
assert "piece: elastix AffineTransform" in output and "piece: elastix BSplineTransform" in output
alone = [float(v) for v in re.search(pattern % "nonlinear only", output).groups()]
assert abs(alone[2] - whole[2]) > 1e-3, (alone, whole)
print("the example's det J matches transformix's:", whole)
