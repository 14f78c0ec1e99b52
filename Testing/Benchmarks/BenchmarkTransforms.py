"""det J of an elastix chain on the brain grid: DeformCast's exact evaluation
against transformix's, timed as whole processes, with peak memory and error.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Testing/Benchmarks/BenchmarkTransforms.py [--runs N] [--deformcast build/bin/deformcast]

elastix registers a phantom pair (40 x 36 x 24, a rotated, anisotropic
grid: an affine, then a B-spline with nodes 12 mm apart); the chain's fixed
grid is then made 181 x 217 x 181 over the same box (the brain grid of the
paper's fig. 7; transformix evaluates a transform wherever it is asked).
Rows, each the median of N runs of a fresh process:
  transformix -jac all            det J, analytic (the reference)
  deformcast measures --transform det J, analytic (--array Determinant)
  transformix -def all            the dense field
  deformcast measures --field     det J by central differences of that field
and the memory of the chain against the dense field it replaces. Prints a
table; asserts nothing (timings on a shared machine are not assertions).
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import deformcast

SIZE = (181, 217, 181)


def write_mha(path, data, spacing, origin, direction):
    """A float MetaImage; TransformMatrix lists the direction's columns, as ITK writes it."""
    nz, ny, nx = data.shape
    header = ("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
              "TransformMatrix = %s\nOffset = %s\nElementSpacing = %s\nDimSize = %d %d %d\n"
              "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n") % (
        " ".join("%.17g" % v for v in direction.T.ravel()), " ".join("%.17g" % v for v in origin),
        " ".join("%.17g" % v for v in spacing), nx, ny, nz)
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(data.astype("<f4").tobytes())


def phantom_pair(folder):
    """Fixed and moving phantoms on a grid rotated 20 degrees about z."""
    angle = np.radians(20)
    direction = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0],
                          [0, 0, 1]])
    spacing, origin = np.array([2.0, 2.5, 3.0]), np.array([-40.0, -35.0, -30.0])
    k, j, i = np.meshgrid(np.arange(24), np.arange(36), np.arange(40), indexing="ij")
    x = origin + (np.stack([i, j, k], -1) * spacing) @ direction.T

    def blobs(p):
        centres = np.array([[0, 0, 0], [15, 5, 0], [-10, 10, 5], [5, -12, -8]])
        return 100 * sum(w * np.exp(-np.sum((p - c) ** 2, -1) / (2 * r * r))
                         for c, r, w in zip(centres, (14, 7, 6, 8), (1, 0.6, 0.8, 0.5)))
    rotation = np.array([[np.cos(.05), -np.sin(.05), 0], [np.sin(.05), np.cos(.05), 0], [0, 0, 1]])
    bulge = np.array([15, 5, 0])
    y = x @ rotation.T + 1.0 + 3.0 * np.exp(-np.sum((x - bulge) ** 2, -1)[..., None] / 80) * \
        (x - bulge) / 8
    write_mha(os.path.join(folder, "fixed.mha"), blobs(x), spacing, origin, direction)
    write_mha(os.path.join(folder, "moving.mha"), blobs(y), spacing, origin, direction)
    return spacing


PARAMETERS = """(FixedInternalImagePixelType "float")\n(MovingInternalImagePixelType "float")
(Registration "MultiResolutionRegistration")\n(Interpolator "BSplineInterpolator")
(ResampleInterpolator "FinalBSplineInterpolator")\n(Resampler "DefaultResampler")
(FixedImagePyramid "FixedSmoothingImagePyramid")\n(MovingImagePyramid "MovingSmoothingImagePyramid")
(Optimizer "AdaptiveStochasticGradientDescent")\n(Transform "%s")\n(Metric "AdvancedMeanSquares")
%s\n(NumberOfResolutions 1)\n(MaximumNumberOfIterations 100)\n(NumberOfSpatialSamples 2000)
(NewSamplesEveryIteration "true")\n(ImageSampler "Random")\n(BSplineInterpolationOrder 1)
(FinalBSplineInterpolationOrder 3)\n(WriteResultImage "false")\n(ResultImageFormat "mha")
(RandomSeed 12345)\n"""


def register(folder):
    """elastix's affine + B-spline chain, its fixed grid made the brain grid."""
    phantom_spacing = phantom_pair(folder)
    for name, transform, extra in (("affine", "AffineTransform", '(AutomaticScalesEstimation "true")'),
                                   ("bspline", "BSplineTransform", "(FinalGridSpacingInPhysicalUnits 12)")):
        with open(os.path.join(folder, name + ".txt"), "w") as f:
            f.write(PARAMETERS % (transform, extra))
    subprocess.run(["elastix", "-f", "fixed.mha", "-m", "moving.mha", "-p", "affine.txt", "-p",
                    "bspline.txt", "-out", "."], cwd=folder, check=True, capture_output=True)
    spacing = [s * (n - 1) / (m - 1) for s, n, m in zip(phantom_spacing, (40, 36, 24), SIZE)]
    for index in (0, 1):
        path = os.path.join(folder, "TransformParameters.%d.txt" % index)
        lines = open(path).read().splitlines()
        with open(path, "w") as f:
            for line in lines:
                if line.startswith("(Size "):
                    line = "(Size %d %d %d)" % SIZE
                elif line.startswith("(Spacing "):
                    line = "(Spacing %.10f %.10f %.10f)" % tuple(spacing)
                f.write(line + "\n")
    return os.path.join(folder, "TransformParameters.1.txt")


def run(command, folder):
    """Wall seconds and peak resident MiB of one process."""
    start = time.perf_counter()
    process = subprocess.Popen(command, cwd=folder, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    if status:
        sys.exit("failed: " + " ".join(command))
    return time.perf_counter() - start, usage.ru_maxrss / 1024.0


def timed(command, folder, runs):
    samples = [run(command, folder) for _ in range(runs)]
    return statistics.median(s[0] for s in samples), max(s[1] for s in samples)


def read(path):
    reader = deformcast.vtkDeformationFieldReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetArray(0)).astype(float)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--deformcast", default=shutil.which("deformcast") or "build/bin/deformcast")
    options = parser.parse_args()
    tool = os.path.abspath(options.deformcast)
    folder = tempfile.mkdtemp(prefix="deformcast-transforms-")
    chain = register(folder)
    rows = [
        ("transformix -jac all", ["transformix", "-tp", chain, "-jac", "all", "-out", "jac"]),
        ("deformcast measures --transform", [tool, "measures", "--transform", chain, "--array",
                                             "Determinant", "-o", "det.mha"]),
        ("transformix -def all", ["transformix", "-tp", chain, "-def", "all", "-out", "def"]),
        ("deformcast measures --field", [tool, "measures", "--field", "def/deformationField.mha",
                                         "--array", "Determinant", "-o", "dense-det.mha"]),
    ]
    for sub in ("jac", "def"):
        os.makedirs(os.path.join(folder, sub), exist_ok=True)
    results = [(label, *timed(command, folder, options.runs)) for label, command in rows]
    truth = read(os.path.join(folder, "jac", "spatialJacobian.mha"))
    errors = {"deformcast measures --transform": read(os.path.join(folder, "det.mha")),
              "deformcast measures --field": read(os.path.join(folder, "dense-det.mha"))}
    print("det J on %d x %d x %d (%d points), elastix affine + B-spline, median of %d runs" % (
        *SIZE, np.prod(SIZE), options.runs))
    print("| process | wall s | peak MiB | largest det J error vs transformix -jac |")
    print("|---|---|---|---|")
    for label, wall, peak in results:
        error = errors.get(label)
        print("| %s | %.2f | %.0f | %s |" % (label, wall, peak,
              "%.2g" % np.abs(error - truth).max() if error is not None else ""))
    print("transformix -jac all / deformcast measures --transform: %.1f x" % (
        results[0][1] / results[1][1]))
    reader = deformcast.vtkDeformationTransformReader()
    reader.AddFileName(chain)
    reader.Update()
    print("the chain holds %.0f bytes; the dense field it replaces %d (float, 3 components)" % (
        reader.GetMemorySize(), 12 * np.prod(SIZE)))
    shutil.rmtree(folder)


if __name__ == "__main__":
    main()
