"""deformcast render's focus threshold on a field whose growth is a few per
cent, as a year's atrophy gives: a radial source whose det J - 1 peaks at
(1 + a)^3 - 1 = 0.045 at its centre, below the fixed default of 0.1.

    python3 TestFocusThreshold.py DEFORMCAST_CLI SCRATCH_DIR

Without --threshold the focus starts at half the field's largest |g| and
shows, saying so; --threshold 0.1 hides it and warns, naming the largest
|g| and a threshold to try; a field with growth above 0.2 keeps 0.1.
"""
import os
import re
import subprocess
import sys

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

cli, scratch = sys.argv[1], sys.argv[2]
os.makedirs(scratch, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


PEAK = 0.045
a = (1.0 + PEAK) ** (1.0 / 3.0) - 1.0
n, sigma = 48, 6.0
k, j, i = numpy.meshgrid(*(numpy.arange(n) - (n - 1) / 2.0 for _ in range(3)), indexing="ij")
falloff = numpy.exp(-(i * i + j * j + k * k) / (2.0 * sigma * sigma))
u = a * numpy.stack([i, j, k], axis=-1) * falloff[..., None]
image = vtkImageData()
image.SetDimensions(n, n, n)
vectors = numpy_to_vtk(numpy.ascontiguousarray(u.reshape(-1, 3)), deep=1)
vectors.SetName("Displacement")
image.GetPointData().SetVectors(vectors)
field = os.path.join(scratch, "atrophy.vti")
writer = vtkXMLImageDataWriter()
writer.SetInputData(image)
writer.SetFileName(field)
writer.Write()


def render(name, *options):
    out = os.path.join(scratch, name + ".png")
    run = subprocess.run([cli, "render", "--field", field, "--size", "96,96", *options, "-o", out],
                         capture_output=True, text=True)
    check(run.returncode == 0, f"{name}: exit {run.returncode}: {run.stderr}")
    reader = vtkPNGReader()
    reader.SetFileName(out)
    reader.Update()
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(int)
    return run.stderr, rgb


def coloured(rgb):
    """Pixels off the white background."""
    return int(numpy.count_nonzero(rgb[:, :3].min(axis=1) < 230))


said, rgb = render("automatic")
found = re.search(r"largest \|g\| is ([0-9.e-]+) over the field: the focus starts at \|g\| "
                  r"([0-9.e-]+)", said)
check(found is not None, f"automatic: no word of the field's largest |g|: {said!r}")
if found:
    largest, start = float(found.group(1)), float(found.group(2))
    # Central differences at h = 1 round the peak down by a few per cent.
    check(abs(largest - PEAK) <= 0.005, f"largest |g| {largest}, the field's is {PEAK}")
    check(abs(start - largest / 2.0) <= 0.002, f"the focus starts at {start}, not {largest / 2}")
check(coloured(rgb) > 50, f"automatic: {coloured(rgb)} coloured pixels: the focus does not show")

said, rgb = render("hidden", "--threshold", "0.1")
warned = re.search(r"warning: --threshold 0\.1 hides the whole focus: the field's largest \|g\| is "
                   r"([0-9.]+) over the field; try --threshold ([0-9.]+)", said)
check(warned is not None and abs(float(warned.group(1)) - PEAK) <= 0.005
      and abs(float(warned.group(2)) - float(warned.group(1)) / 3.0) <= 0.002,
      f"--threshold 0.1: no warning with the largest |g| and a threshold to try: {said!r}")
check(coloured(rgb) == 0, f"--threshold 0.1: {coloured(rgb)} coloured pixels, none expected")

fig2 = subprocess.run([cli, "render", "--preset", "fig2", "--size", "64,64", "-o",
                       os.path.join(scratch, "fig2.png")], capture_output=True, text=True)
check(fig2.returncode == 0 and "largest |g|" not in fig2.stderr,
      f"fig2 keeps the default threshold, silently: {fig2.stderr!r}")

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
