"""DeformCast from Python: what a registration did, from the files it wrote.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 transform_measures.py \
        TransformParameters.1.txt [MORE_FILES...]

Reads the transform files as one chain (vtkDeformationTransformReader: elastix
parameter files, ITK .tfm/.h5/.mat, ANTs warps; several files chain as
antsApplyTransforms chains its -t list), measures it exactly on the grid the
files name (vtkDeformationMeasures with the transform: u = T(x) - x and det J
from the transform itself, no finite differences) and prints the chain's
pieces, the grid, det J's range and mean, the volume change and the folds,
with and without the chain's linear pieces.
"""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy

import deformcast


def read_chain(files, nonlinear_only=False):
    """The chain of @files, or an error naming the file."""
    reader = deformcast.vtkDeformationTransformReader()
    for name in files:
        reader.AddFileName(name)
    reader.SetNonlinearOnly(nonlinear_only)
    if not reader.Update():
        sys.exit(reader.GetErrorMessage())
    return reader


def measure(reader):
    """det J of the chain at every point of its reference grid, as numpy."""
    measures = deformcast.vtkDeformationMeasures()
    measures.SetInputData(reader.GetReferenceGrid())
    measures.SetTransform(reader.GetTransform())  # the derivatives are the transform's own
    measures.SetOutputPrecision(measures.DOUBLE_PRECISION)
    measures.Update()
    return vtk_to_numpy(measures.GetOutput().GetPointData().GetArray("Determinant"))


def main(files):
    reader = read_chain(files)
    for piece in range(reader.GetNumberOfPieces()):
        print("piece:", reader.GetPieceDescription(piece))
    print("grid:", reader.GetReferenceGridDescription())
    print("memory: %.0f bytes (the dense field would take %d)" % (
        reader.GetMemorySize(), 12 * reader.GetReferenceGrid().GetNumberOfPoints()))
    for label, chain in (("whole chain", reader), ("nonlinear only", read_chain(files, True))):
        det = measure(chain)
        print("%s: det J %.6f to %.6f, mean %.6f, volume change %+.3f %%, folds %d" % (
            label, det.min(), det.max(), det.mean(), 100 * (det.mean() - 1), (det <= 0).sum()))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
