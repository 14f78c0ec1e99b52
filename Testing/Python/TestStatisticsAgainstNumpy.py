"""vtkDeformationStatistics through the deformcast package against the numpy
implementation of the same definitions (deformation_statistics_numpy.py),
column by column, for the whole field, a mask and each label of a label map.

    python3 TestStatisticsAgainstNumpy.py

The field is smooth with a strong swirl and compression at its centre (so
that every column has something to count: central folds, digital folds the
central differences miss, excluded voxels) plus a +-0.6-voxel checkerboard
in one corner, on a rotated grid with anisotropic spacing and an origin.
"""
import os
import sys

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonMath import vtkMatrix3x3
from vtkmodules.vtkCommonDataModel import vtkImageData

import deformcast

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deformation_statistics_numpy as reference  # noqa: E402

shape = (22, 18, 26)  # k, j, i
spacing = numpy.array([0.8, 1.2, 2.0])
origin = (3.0, -7.0, 11.0)
angle = numpy.radians(25.0)
axis = numpy.array([1.0, 2.0, 2.0]) / 3.0
cross = numpy.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
direction = numpy.eye(3) + numpy.sin(angle) * cross + (1 - numpy.cos(angle)) * cross @ cross
index_to_physical = direction @ numpy.diag(spacing)

k, j, i = numpy.meshgrid(*(numpy.arange(n) for n in shape), indexing="ij")
x, y, z = i - 13.0, j - 9.0, k - 11.0
falloff = numpy.exp(-(x * x + y * y + z * z) / 20.0)
in_voxels = numpy.stack([-2.2 * x * falloff + 0.3 * numpy.sin(0.5 * j),
                         1.6 * z * falloff, -1.1 * y * falloff + 0.2 * numpy.cos(0.4 * i)],
                        axis=-1)
corner = (i < 6) & (j < 6) & (k < 6)
in_voxels[..., 0] += numpy.where(corner, numpy.where((i + j + k) % 2 == 1, 0.6, -0.6), 0.0)
u = in_voxels @ index_to_physical.T  # [k, j, i, component], in mm

image = vtkImageData()
image.SetDimensions(shape[2], shape[1], shape[0])
image.SetSpacing(*spacing)
image.SetOrigin(origin)
matrix = vtkMatrix3x3()
for row in range(3):
    for column in range(3):
        matrix.SetElement(row, column, direction[row, column])
image.SetDirectionMatrix(matrix)
vectors = numpy_to_vtk(u.reshape(-1, 3), deep=True)
vectors.SetName("u")
image.GetPointData().SetVectors(vectors)


def integers(values):
    result = vtkImageData()
    result.CopyStructure(image)
    array = numpy_to_vtk(values.astype(numpy.int32).ravel(), deep=True)
    result.GetPointData().SetScalars(array)
    return result


mask = (k > 1) & (k < 20)
labels = numpy.where(i < 9, 1, numpy.where(i < 17, 2, 7)) * (j > 2)

statistics = deformcast.vtkDeformationStatistics()
statistics.SetInputData(image)
statistics.SetMaskData(integers(mask))
statistics.SetLabelsData(integers(labels))
statistics.Update()
table = statistics.GetOutput()

expected_rows = [("mask", -1, mask)] + [
    ("label %d" % label, label, mask & (labels == label)) for label in (1, 2, 7)]
failures = 0
if table.GetNumberOfRows() != len(expected_rows):
    print("rows: %d, expected %d" % (table.GetNumberOfRows(), len(expected_rows)))
    failures += 1
# The filter keeps det J as the measures do, in float: 1e-5 relative.
exact = {"voxels", "folds_central", "folds_digital", "sdlogj_excluded", "nonfinite"}
for row, (name, label, region) in enumerate(expected_rows):
    truth = reference.statistics(u, index_to_physical, region)
    if table.GetValueByName(row, "region").ToString() != name or \
            table.GetValueByName(row, "label").ToInt() != label:
        print("row %d: %s, expected %s" % (row, table.GetValueByName(row, "region"), name))
        failures += 1
    for column, value in truth.items():
        got = table.GetValueByName(row, column).ToDouble()
        tolerance = 0.0 if column in exact else 1e-5 * (1.0 + abs(value))
        good = abs(got - value) <= tolerance
        if not good or row == 0:
            print("%-10s %-22s %14.8g numpy %14.8g%s" % (name, column, got, value,
                                                         "" if good else "  FAILED"))
        failures += not good

whole = reference.statistics(u, index_to_physical, mask)
if not (whole["folds_digital"] > whole["folds_central"] > 0 and whole["sdlogj_excluded"] > 0):
    print("the field does not exercise every column: %s" % whole)
    failures += 1
sys.exit(1 if failures else 0)
