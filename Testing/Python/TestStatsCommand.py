"""deformcast stats, measures --fold-criterion digital and probe's stencils,
end to end through files, against the numpy implementation of the
definitions (deformation_statistics_numpy.py).

    python3 TestStatsCommand.py DEFORMCAST_CLI SCRATCH_DIR

The field: a smooth swirl that folds at its centre, and a +-0.6-voxel
checkerboard in a block that central differences cannot see, on an
anisotropic grid with an origin. A label map on the same grid (labels 1, 2
and 4), a mask on a coarser grid (resampled, with a warning).
"""
import csv
import io
import json
import os
import subprocess
import sys

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deformation_statistics_numpy as reference  # noqa: E402

cli, scratch = sys.argv[1], sys.argv[2]
os.makedirs(scratch, exist_ok=True)

shape = (20, 24, 28)  # k, j, i
spacing = numpy.array([1.5, 1.0, 0.75])
origin = (-4.0, 2.0, 10.0)
index_to_physical = numpy.diag(spacing)
k, j, i = numpy.meshgrid(*(numpy.arange(n) for n in shape), indexing="ij")
x, y, z = i - 9.0, j - 12.0, k - 10.0
falloff = numpy.exp(-(x * x + y * y + z * z) / 16.0)
in_voxels = numpy.stack([-2.0 * x * falloff, 1.5 * z * falloff, -1.0 * y * falloff], axis=-1)
block = (i >= 18) & (i < 26) & (j >= 4) & (j < 12) & (k >= 6) & (k < 14)
in_voxels[..., 1] += numpy.where(block, numpy.where((i + j + k) % 2 == 1, 0.6, -0.6), 0.0)
u = in_voxels * spacing  # mm
labels = numpy.where(i < 14, 1, 2) * (k < 12) + 4 * (k >= 16)


def image_of(values, grid_shape=shape, grid_spacing=spacing, grid_origin=origin, name=None):
    image = vtkImageData()
    image.SetDimensions(grid_shape[2], grid_shape[1], grid_shape[0])
    image.SetSpacing(*grid_spacing)
    image.SetOrigin(*grid_origin)
    components = values.shape[-1] if values.ndim == 4 else 1
    array = numpy_to_vtk(values.reshape(-1, components) if components > 1 else values.ravel(),
                         deep=True)
    if name:
        array.SetName(name)
    if components == 3:
        image.GetPointData().SetVectors(array)
    else:
        image.GetPointData().SetScalars(array)
    return image


def write(image, name):
    path = os.path.join(scratch, name)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    return path


field = write(image_of(u, name="u"), "checkerboard.vti")
label_map = write(image_of(labels.astype(numpy.int16)), "labels.vti")
# A mask on a grid twice as coarse, half a field voxel higher: field voxel k
# is nearest to coarse voxel round((k - 0.5) / 2) (never a tie), so k < 16
# is in.
coarse_shape = (11, 13, 15)
coarse_k = numpy.meshgrid(*(numpy.arange(n) for n in coarse_shape), indexing="ij")[0]
coarse_origin = (origin[0], origin[1], origin[2] + 0.5 * spacing[2])
mask = write(image_of((coarse_k < 8).astype(numpy.uint8), coarse_shape, 2 * spacing,
                      coarse_origin), "coarse-mask.vti")

failures = 0


def fail(message):
    global failures
    print("FAILED: " + message)
    failures += 1


def run(*arguments):
    result = subprocess.run([cli] + list(arguments), capture_output=True, text=True)
    if result.returncode != 0:
        fail("deformcast %s: exit %d: %s" % (" ".join(arguments), result.returncode, result.stderr))
    return result


def compare(label, got, truth):
    for column, value in truth.items():
        have = got.get(column)
        have = float("nan") if have is None or have == "" else float(have)
        tolerance = 1e-5 * (1.0 + abs(value))
        if not (abs(have - value) <= tolerance or (numpy.isnan(value) and numpy.isnan(have))):
            fail("%s %s: %r, numpy %r" % (label, column, have, value))


# JSON: the whole field and each label.
result = run("stats", "--field", field, "--labels", label_map)
numbers = json.loads(result.stdout)
compare("whole", numbers["whole"], reference.statistics(u, index_to_physical))
if sorted(numbers["labels"]) != ["1", "2", "4"]:
    fail("labels: %s" % sorted(numbers["labels"]))
for label in (1, 2, 4):
    compare("label %d" % label, numbers["labels"][str(label)],
            reference.statistics(u, index_to_physical, labels == label))
whole = numbers["whole"]
print("whole: folds central %d, digital %d, NDV %.4f voxels, SDlogJ %.4f, Learn2Reg %.4f"
      % (whole["folds_central"], whole["folds_digital"], whole["ndv"], whole["sdlogj"],
         whole["sdlogj_l2r"]))
if not whole["folds_digital"] > whole["folds_central"] + 400:
    fail("the checkerboard's digital folds are missing")

# CSV, with the coarse mask: one warning naming it, the mask's row and the labels'.
result = run("stats", "--field", field, "--mask", mask, "--labels", label_map, "--format", "csv")
if result.stderr.count("warning") != 1 or "coarse-mask.vti" not in result.stderr or \
        "resampled nearest-neighbour" not in result.stderr:
    fail("the resampling warning: %r" % result.stderr)
rows = list(csv.DictReader(io.StringIO(result.stdout)))
in_mask = k < 16
if [row["region"] for row in rows] != ["mask", "label 1", "label 2", "label 4"]:
    fail("CSV rows: %s" % [row["region"] for row in rows])
else:
    compare("mask", rows[0], reference.statistics(u, index_to_physical, in_mask))
    compare("mask label 2", rows[2], reference.statistics(u, index_to_physical,
                                                          in_mask & (labels == 2)))
    # Label 4 (k >= 16) lies outside the mask: no voxels, empty cells.
    if rows[3]["voxels"] != "0" or rows[3]["det_mean"] != "" or rows[3]["sdlogj"] != "":
        fail("label 4 outside the mask: %s" % rows[3])

# -o writes the same JSON to a file.
out = os.path.join(scratch, "stats.json")
run("stats", "--field", field, "-o", out)
with open(out) as written:
    if json.load(written)["whole"] != numbers["whole"]:
        fail("-o wrote other numbers than standard output")

# measures --fold-criterion digital: FoldMask and NonDiffeomorphicVolume.
digital = reference.digital_determinants(u, index_to_physical)
truth_folds = ((digital <= 0) | ~numpy.isfinite(digital)).any(axis=0)
truth_ndv = (-numpy.minimum(digital, 0.0) / 12.0).sum(axis=0)
for criterion, truth in (("digital", truth_folds),
                         ("central", reference.central_determinant(u, index_to_physical) <= 0)):
    measured = os.path.join(scratch, "measures-%s.vti" % criterion)
    run("measures", "--field", field, "--fold-criterion", criterion, "-o", measured)
    reader = vtkXMLImageDataReader()
    reader.SetFileName(measured)
    reader.Update()
    point_data = reader.GetOutput().GetPointData()
    folds = vtk_to_numpy(point_data.GetArray("FoldMask")).reshape(shape).astype(bool)
    wrong = int((folds != truth).sum())
    print("measures --fold-criterion %s: %d folded voxels, %d differ from numpy"
          % (criterion, folds.sum(), wrong))
    if wrong:
        fail("FoldMask under %s" % criterion)
    has_ndv = point_data.GetArray("NonDiffeomorphicVolume") is not None
    if has_ndv != (criterion == "digital"):
        fail("NonDiffeomorphicVolume under %s: %s" % (criterion, has_ndv))
    if has_ndv:
        ndv = vtk_to_numpy(point_data.GetArray("NonDiffeomorphicVolume")).reshape(shape)
        if not numpy.allclose(ndv, truth_ndv, rtol=1e-5, atol=1e-6):
            fail("NonDiffeomorphicVolume: largest difference %g" % abs(ndv - truth_ndv).max())

# probe: the ten stencils at a voxel of the checkerboard.
voxel = (20, 7, 9)  # i, j, k
point = [origin[axis] + spacing[axis] * voxel[axis] for axis in range(3)]
result = run("probe", "--field", field, "--point", ",".join("%g" % c for c in point))
line = [text for text in result.stdout.splitlines() if text.startswith("digital_det_J: ")]
printed = [float(entry.split()[1]) for entry in line[0][len("digital_det_J: "):].split(", ")] \
    if line else []
expected = digital[:, voxel[2], voxel[1], voxel[0]]
print("probe at %s: %s" % (voxel, line[0] if line else "nothing"))
if len(printed) != 10 or not numpy.allclose(printed, expected, rtol=1e-7, atol=1e-9):
    fail("probe's stencils %s, numpy %s" % (printed, expected))
if ("digital_fold: 1" in result.stdout) != bool((expected <= 0).any()):
    fail("probe's digital fold flag")
sys.exit(1 if failures else 0)
