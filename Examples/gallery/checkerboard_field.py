"""Writes the gallery's checkerboard field: paper fig. 2's field (IN, from
`deformcast synth --preset fig2`) with a +-0.6-voxel checkerboard of u_x
(alternating with i + j + k) in the block [6, 21] x [40, 55] x [24, 39],
away from fig. 2's features. Every voxel of the block whose x-neighbours
differ in sign folds by Liu et al.'s stencils, yet central differences see
det J = 1 there: `render --fold-criterion central` shows nothing of it,
`digital` shows it in the fold colour.

    /usr/bin/python3 checkerboard_field.py IN.vti OUT.vti
"""
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

reader = vtkXMLImageDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
field = reader.GetOutput()
nx, ny, nz = field.GetDimensions()
u = vtk_to_numpy(field.GetPointData().GetVectors()).reshape(nz, ny, nx, 3)  # a view: in place
k, j, i = numpy.meshgrid(numpy.arange(24, 40), numpy.arange(40, 56), numpy.arange(6, 22),
                         indexing="ij")
u[k, j, i, 0] += numpy.where((i + j + k) % 2 == 1, 0.6, -0.6)
field.GetPointData().GetVectors().Modified()
writer = vtkXMLImageDataWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputData(field)
writer.Write()
