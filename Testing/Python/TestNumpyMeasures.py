"""A numpy field through the deformcast package: its measures equal the C++
filter's (deformcast measures on the same field) and the analytic ones.

    python3 TestNumpyMeasures.py DEFORMCAST_CLI SCRATCH_DIR

The field is u(x) = A x + a sin(x_1 / 5) e_0 on a 20 x 24 x 28 grid with
anisotropic spacing and an origin: det J is det(I + A + derivative of the
sine) everywhere, known in closed form. The numpy arrays are indexed
[z, y, x] (VTK's x-fastest order); Magnitude comes back at the indices it
went in at.
"""
import os
import subprocess
import sys

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

import deformcast

cli, scratch = sys.argv[1], sys.argv[2]
os.makedirs(scratch, exist_ok=True)

shape = (28, 24, 20)  # z, y, x
spacing = (1.5, 1.0, 0.75)
origin = (-4.0, 2.0, 10.0)
A = numpy.array([[0.02, 0.01, 0.0], [-0.01, 0.03, 0.005], [0.0, 0.004, -0.015]])
amplitude = 0.4
k, j, i = numpy.meshgrid(*(numpy.arange(n) for n in shape), indexing="ij")
points = numpy.stack([origin[0] + i * spacing[0], origin[1] + j * spacing[1],
                      origin[2] + k * spacing[2]], axis=-1)
u = points @ A.T
u[..., 0] += amplitude * numpy.sin(points[..., 1] / 5.0)

image = vtkImageData()
image.SetDimensions(shape[2], shape[1], shape[0])
image.SetSpacing(spacing)
image.SetOrigin(origin)
vectors = numpy_to_vtk(u.reshape(-1, 3), deep=True)
vectors.SetName("u")
image.GetPointData().SetVectors(vectors)

measures = deformcast.vtkDeformationMeasures()
measures.SetInputData(image)
measures.Update()
result = measures.GetOutput().GetPointData()


def array(point_data, name):
    return vtk_to_numpy(point_data.GetArray(name)).reshape(shape)


failures = 0


def check(label, difference, tolerance):
    global failures
    print("%s: largest difference %g (tolerance %g)" % (label, difference, tolerance))
    if not difference <= tolerance:
        print("ERROR: " + label)
        failures += 1


# Round trip: |u| comes back where u went in (in float: to its round-off).
check("Magnitude vs numpy", numpy.max(numpy.abs(array(result, "Magnitude") - numpy.linalg.norm(u, axis=-1))), 1e-6)

# Analytic: J = I + A + (a/5) cos(y/5) e_0 e_1^T; central differences of the
# sine are exact up to (h^2/6) u''' ~ 1e-4 here, and at the one-sided faces
# first order, so the interior only.
J = numpy.eye(3) + A
cosine = numpy.cos(points[..., 1] / 5.0)
full = numpy.broadcast_to(J, shape + (3, 3)).copy()
full[..., 0, 1] += amplitude / 5.0 * cosine
analytic = numpy.linalg.det(full)
interior = (slice(1, -1),) * 3
check("Determinant vs analytic (interior)",
      numpy.max(numpy.abs(array(result, "Determinant")[interior] - analytic[interior])), 2e-4)

# The C++ filter on the same field, through the command line.
field_path = os.path.join(scratch, "numpy_field.vti")
writer = vtkXMLImageDataWriter()
writer.SetFileName(field_path)
writer.SetInputData(image)
writer.Write()
measures_path = os.path.join(scratch, "numpy_measures.vti")
subprocess.run([cli, "measures", "--field", field_path, "-o", measures_path], check=True)
reader = vtkXMLImageDataReader()
reader.SetFileName(measures_path)
reader.Update()
command_line = reader.GetOutput().GetPointData()
for name in ("Magnitude", "Determinant", "Growth", "FoldMask"):
    # The same filter on the same float input, in float: the same bits.
    check("%s vs deformcast measures" % name,
          numpy.max(numpy.abs(array(result, name) - array(command_line, name))), 0.0)
sys.exit(1 if failures else 0)
