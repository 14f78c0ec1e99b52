"""An example of Examples/Python (synthetic_scene.py, slice_figure.py) runs
and draws its picture: its PNG against a baseline (VTK's image difference).

    python3 TestPythonExample.py EXAMPLE OUT.png BASELINE.png
"""
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkImagingCore import vtkImageDifference

example, image, baseline = sys.argv[1:4]
subprocess.run([sys.executable, example, image], check=True)
readers = []
for path in (image, baseline):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    readers.append(reader)
difference = vtkImageDifference()
difference.SetInputConnection(readers[0].GetOutputPort())
difference.SetImageConnection(readers[1].GetOutputPort())
difference.Update()
error = difference.GetThresholdedError()
print("image difference %g: %s against %s" % (error, image, baseline))
sys.exit(0 if error <= 10 else 1)
