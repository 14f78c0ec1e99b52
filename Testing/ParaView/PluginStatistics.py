"""pvbatch: the plugin's Deformation Statistics, one rank or several, against
the numpy implementation of the definitions, and in a spreadsheet view.

    pvbatch PluginStatistics.py OUT_DIR

Writes a field known in numpy (the one TestStatisticsAgainstNumpy holds the
module's filter to: a swirl and compression with central folds, digital
folds the central differences miss and excluded voxels, on a rotated,
anisotropic grid with an origin), a mask and a label map to OUT_DIR as
.vti, reads them with ParaView's reader (distributed, each rank its piece)
and applies the filter without inputs besides the field, with the label
map, with the mask and the label map, and with a label map on a coarser
grid. Each table, fetched to the
client, must have one row per region, each column equal to numpy's over
the WHOLE field (a rank's piece would give other numbers), and no row
twice: the spreadsheet view and the data information count the rows of
every rank's table.
"""
import os
import sys

import numpy
from paraview import servermanager
from paraview.vtk.util.numpy_support import numpy_to_vtk
from paraview.vtk.vtkCommonDataModel import vtkImageData
from paraview.vtk.vtkIOXML import vtkXMLImageDataWriter

from deformcast_paraview_testing import *  # noqa: F401,F403

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import deformation_statistics_numpy as reference  # noqa: E402

load_plugin(globals())
out = sys.argv[1]
os.makedirs(out, exist_ok=True)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("ranks: %d" % ranks)

# The field of Testing/Python/TestStatisticsAgainstNumpy.py.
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
mask = (k > 1) & (k < 20)
labels = numpy.where(i < 9, 1, numpy.where(i < 17, 2, 7)) * (j > 2)


# A label map on a grid 3 times coarser, over the same box and beyond: the
# filter resamples it nearest-neighbour (field voxel i takes coarse voxel
# round(i / 3), never half-way) and asks for its own whole extent.
coarse_shape = tuple((n - 1) // 3 + 2 for n in shape)
ck, cj, ci = numpy.meshgrid(*(numpy.arange(n) for n in coarse_shape), indexing="ij")
coarse_labels = (ci + 2 * cj + ck) % 4
coarse_on_field = coarse_labels[numpy.rint(k / 3.0).astype(int), numpy.rint(j / 3.0).astype(int),
                                numpy.rint(i / 3.0).astype(int)]


def write(name, values, vectors=False, step=1):
    image = vtkImageData()
    image.SetDimensions(values.shape[2], values.shape[1], values.shape[0])
    image.SetSpacing(*(step * spacing))
    image.SetOrigin(origin)
    image.SetDirectionMatrix(*direction.ravel())
    array = numpy_to_vtk(values.reshape(-1, 3) if vectors else values.ravel(), deep=True)
    array.SetName(name)
    if vectors:
        image.GetPointData().SetVectors(array)
    else:
        image.GetPointData().SetScalars(array)
    path = os.path.join(out, name + ".vti")
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    if not writer.Write():
        print("ERROR: cannot write %s" % path)
        sys.exit(1)
    return XMLImageDataReader(FileName=[path])


field = write("u", u, vectors=True)
mask_image = write("mask", mask.astype(numpy.int32))
labels_image = write("labels", labels.astype(numpy.int32))
coarse_image = write("coarse_labels", coarse_labels.astype(numpy.int32), step=3)

cases = [
    ("field alone", {}, [("whole", -1, numpy.ones(shape, dtype=bool))]),
    ("labels", {"Labels": labels_image},
     [("whole", -1, numpy.ones(shape, dtype=bool))] +
     [("label %d" % n, n, labels == n) for n in (1, 2, 7)]),
    ("mask and labels", {"Mask": mask_image, "Labels": labels_image},
     [("mask", -1, mask)] + [("label %d" % n, n, mask & (labels == n)) for n in (1, 2, 7)]),
    ("coarser labels", {"Labels": coarse_image},
     [("whole", -1, numpy.ones(shape, dtype=bool))] +
     [("label %d" % n, n, coarse_on_field == n) for n in (1, 2, 3)]),
]
# det J is kept in float, as the measures keep it: 1e-5 relative, and the
# volume change, a sum of det J - 1 over the region, to 1e-7 of its volume
# besides (float rounding, 6e-8 of each det J, at worst).
exact = {"voxels", "folds_central", "folds_digital", "sdlogj_excluded", "nonfinite"}
failures = 0
for case, inputs, rows in cases:
    statistics = DeformationStatistics(Input=field, **inputs)
    statistics.UpdatePipeline()
    table = servermanager.Fetch(statistics)
    print("%s: %s with %d rows, %d columns" % (case, table.GetClassName(), table.GetNumberOfRows(),
                                               table.GetNumberOfColumns()))
    if not table.IsA("vtkTable") or table.GetNumberOfRows() != len(rows):
        print("ERROR: %s: %d rows, expected %d" % (case, table.GetNumberOfRows(), len(rows)))
        failures += 1
        continue
    for row, (name, label, region) in enumerate(rows):
        if table.GetValueByName(row, "region").ToString() != name or \
                table.GetValueByName(row, "label").ToInt() != label:
            print("ERROR: %s: row %d is %s (label %s), expected %s (label %d)"
                  % (case, row, table.GetValueByName(row, "region").ToString(),
                     table.GetValueByName(row, "label").ToString(), name, label))
            failures += 1
        truth = reference.statistics(u, index_to_physical, region)
        largest = 0.0
        for column, value in truth.items():
            got = table.GetValueByName(row, column).ToDouble()
            tolerance = 0.0 if column in exact else 1e-5 * (1.0 + abs(value))
            if column == "volume_change_mm3":
                tolerance += 1e-7 * truth["volume_mm3"]
            largest = max(largest, abs(got - value) / (1.0 + abs(value)))
            if not abs(got - value) <= tolerance:
                print("ERROR: %s, %s: %s %.10g, numpy %.10g" % (case, name, column, got, value))
                failures += 1
            elif row == 0 and case == "field alone":
                print("  %-22s %.10g (numpy %.10g)" % (column, got, value))
        print("  %s: %d voxels, largest difference from numpy %.3g (relative to 1 + |value|)"
              % (name, truth["voxels"], largest))

    # Every rank's rows, as ParaView counts and shows them.
    information = statistics.GetDataInformation().GetNumberOfRows()
    view = CreateView("SpreadSheetView")
    view.ViewSize = [800, 300]
    display = Show(statistics, view)
    Render(view)
    shown = view.GetClientSideObject().GetNumberOfRows()
    print("  data information: %d rows; the spreadsheet view shows %d (%s)"
          % (information, shown, display.GetXMLName()))
    if information != len(rows) or shown != len(rows):
        print("ERROR: %s: ParaView counts %d rows, the spreadsheet shows %d, expected %d"
              % (case, information, shown, len(rows)))
        failures += 1
    else:
        for row, (name, _, region) in enumerate(rows):
            value = view.GetClientSideObject().GetValueByName(row, "voxels").ToDouble()
            if value != region.sum():
                print("ERROR: %s: the spreadsheet's row %d has %g voxels, expected %d"
                      % (case, row, value, region.sum()))
                failures += 1
    Delete(display)
    Delete(view)
    Delete(statistics)
# Only a failure exits: under mpiexec, rank 0 leaving by sys.exit(0) would
# take the other ranks down with it.
if failures:
    sys.exit(1)
