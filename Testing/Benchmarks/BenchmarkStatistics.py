"""deformcast stats against a numpy implementation of the same definitions
(Testing/Python/deformation_statistics_numpy.py), on the paper's brain grid,
in one run: wall time, and peak memory against the field's own size.

    /usr/bin/python3 Testing/Benchmarks/BenchmarkStatistics.py [DEFORMCAST] [FIELD]

DEFORMCAST defaults to build/bin/deformcast. FIELD defaults to a synthetic
field on the brain's grid (181 x 217 x 181, 1 mm, float): plane waves of
2 mm, as BenchmarkMeasures has them, with a +-0.6-voxel checkerboard in a
block (digital folds that central differences miss); pass
out/brain/transformix/deformationField.mhd for the real elastix result.
Prints a table; asserts nothing. `stats` runs as its own process (reading
the file included, its peak resident memory from GNU time), the numpy
code in this one (no reading; its peak from tracemalloc, which numpy's
allocations report to). The two tables must agree: the script prints the
largest relative difference of their columns.
"""
import json
import shutil
import os
import subprocess
import sys
import tempfile
import time
import tracemalloc

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(root, "Testing", "Python"))
import deformation_statistics_numpy as reference  # noqa: E402

import deformcast  # noqa: E402

cli = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "bin", "deformcast")
scratch = tempfile.mkdtemp(prefix="deformcast-stats-")


def synthetic_field():
    shape = (181, 217, 181)  # k, j, i
    k, j, i = numpy.meshgrid(*(numpy.arange(n, dtype=numpy.float32) for n in shape),
                             indexing="ij", sparse=True)
    waves = [(0.11, 0.05, -0.07, 0.3), (-0.06, 0.12, 0.05, -0.2), (0.07, -0.05, 0.1, 1.1)]
    u = numpy.empty(shape + (3,), dtype=numpy.float32)
    for c, (wx, wy, wz, phase) in enumerate(waves):
        u[..., c] = 2.0 * numpy.sin(wx * i + wy * j + wz * k + phase)
    block = (slice(80, 100), slice(100, 120), slice(80, 100))
    kk, jj, ii = numpy.meshgrid(*(numpy.arange(s.start, s.stop) for s in block), indexing="ij")
    u[block + (0,)] += numpy.where((ii + jj + kk) % 2 == 1, 0.6, -0.6).astype(numpy.float32)
    image = vtkImageData()
    image.SetDimensions(shape[2], shape[1], shape[0])
    vectors = numpy_to_vtk(u.reshape(-1, 3), deep=False)
    vectors.SetName("u")
    image.GetPointData().SetVectors(vectors)
    path = os.path.join(scratch, "brain-grid.vti")
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.Write()
    return path


path = sys.argv[2] if len(sys.argv) > 2 else synthetic_field()
reader = deformcast.vtkDeformationFieldReader()
reader.SetFileName(path)
reader.Update()
field = reader.GetOutput()
dimensions = field.GetDimensions()
vectors = field.GetPointData().GetVectors()
u = vtk_to_numpy(vectors).reshape(dimensions[2], dimensions[1], dimensions[0], 3)
index_to_physical = numpy.array(field.GetDirectionMatrix().GetData()).reshape(3, 3) @ \
    numpy.diag(field.GetSpacing())
field_bytes = u.nbytes
print("field: %s, %d x %d x %d, %s, %.1f MB" % (path, *dimensions, u.dtype, field_bytes / 1e6))

def peak_and_run(arguments):
    """Run deformcast under GNU time: its peak resident bytes, its result.
    (The kernel's RUSAGE_CHILDREN would count this process's pages too, which
    a forked child holds until it execs.)"""
    result = subprocess.run(["/usr/bin/time", "-f", "peak_kb=%M", cli] + arguments,
                            capture_output=True, text=True)
    lines = result.stderr.strip().splitlines()
    if not lines or not lines[-1].startswith("peak_kb="):
        sys.exit("deformcast %s failed: %s" % (" ".join(arguments), result.stderr))
    result.stderr = "\n".join(lines[:-1])
    return int(lines[-1][len("peak_kb="):]) * 1024, result


if not os.path.exists("/usr/bin/time"):
    sys.exit("BenchmarkStatistics needs GNU time (apt-get install time) for the peak memory")
# What any deformcast process holds before it reads anything: its libraries.
idle_peak, _ = peak_and_run(["stats", "--help"])
start = time.perf_counter()
stats_peak, result = peak_and_run(["stats", "--field", path])
stats_seconds = time.perf_counter() - start
if result.returncode != 0:
    sys.exit("deformcast stats failed: " + result.stderr)
ours = json.loads(result.stdout)["whole"]

# The filter alone, in this process: no reading, no process start.
statistics = deformcast.vtkDeformationStatistics()
statistics.SetInputData(field)
start = time.perf_counter()
statistics.Update()
filter_seconds = time.perf_counter() - start

tracemalloc.start()
start = time.perf_counter()
theirs = reference.statistics(u, index_to_physical)
numpy_seconds = time.perf_counter() - start
numpy_peak = tracemalloc.get_traced_memory()[1]
tracemalloc.stop()

worst = max(abs(float(ours[c]) - float(v)) / (1.0 + abs(float(v))) for c, v in theirs.items())
print("\n%-40s %10s %12s %14s" % ("", "seconds", "peak MB", "x the field"))
print("%-40s %10.2f %12.0f %14.2f" % ("deformcast stats (process, reading too)", stats_seconds,
                                        stats_peak / 1e6, stats_peak / field_bytes))
print("%-40s %10s %12.0f %14.2f" % ("  less its libraries (stats --help)", "",
                                      (stats_peak - idle_peak) / 1e6,
                                      (stats_peak - idle_peak) / field_bytes))
print("%-40s %10.2f %12s %14s" % ("vtkDeformationStatistics (in process)", filter_seconds, "", ""))
print("%-40s %10.2f %12.0f %14.2f" % ("numpy, the same definitions", numpy_seconds,
                                        numpy_peak / 1e6, numpy_peak / field_bytes))
print("\nstats is %.1f x faster than numpy (process against numpy's compute alone); the filter "
      "%.1f x" % (numpy_seconds / stats_seconds, numpy_seconds / filter_seconds))
print("largest relative difference of the columns: %.2g" % worst)
print("whole: folds central %d, digital %d, NDV %.2f voxels (%.4f%%), SDlogJ %.4f, Learn2Reg "
      "%.4f" % (ours["folds_central"], ours["folds_digital"], ours["ndv"], ours["ndv_percent"],
                ours["sdlogj"], ours["sdlogj_l2r"]))
shutil.rmtree(scratch)
