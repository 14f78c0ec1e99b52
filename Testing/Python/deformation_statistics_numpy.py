"""The evaluation numbers of vtkDeformationStatistics, written again in numpy
from their definitions: the truth TestStatisticsAgainstNumpy holds the filter
to, and what BenchmarkStatistics times it against.

    statistics(u, index_to_physical, region) -> {column: value}

u is the displacement in physical units as numpy arrays are indexed from a
vtkImageData, [k, j, i, component] (x fastest in memory); index_to_physical
is the 3 x 3 matrix whose column a is the physical step along index axis a;
region is a boolean [k, j, i] array or None for the whole field.

Definitions (the README's "Evaluation numbers"):
- det J by the measures' central differences: numpy.gradient along each
  index axis (central inside, one-sided at the faces), in physical units.
- The ten stencils of Liu et al. (IJCV 2024) on phi = index + A u (A the
  physical-to-index map), the displacement replicated beyond the faces.
- Learn2Reg's SDlogJ: central differences [-1/2, 0, 1/2] of A u, zero
  beyond the faces, det J over the voxels at least 2 from every face, the
  standard deviation of log(clip(det J + 3, 1e-9, 1e9)).
"""
import numpy


def _index_frame(u, index_to_physical):
    """The displacement in voxel units, indexed [i, j, k, component]."""
    to_index = numpy.linalg.inv(index_to_physical)
    return numpy.einsum("ab,kjib->ijka", to_index, u)


def central_determinant(u, index_to_physical):
    """det J by central differences (one-sided at the faces), [k, j, i]."""
    v = _index_frame(u, index_to_physical)
    gradient = numpy.stack([numpy.gradient(v, axis=axis) for axis in range(3)], axis=-1)
    jacobian = numpy.eye(3) + gradient  # in index units: same determinant
    return numpy.linalg.det(jacobian).transpose(2, 1, 0)


def digital_determinants(u, index_to_physical):
    """The ten stencils' determinants, [10, k, j, i]."""
    v = _index_frame(u, index_to_physical)
    n = v.shape[:3]
    padded = numpy.pad(v, ((1, 1), (1, 1), (1, 1), (0, 0)), mode="edge")
    grid = numpy.stack(numpy.meshgrid(*[numpy.arange(-1, size + 1) for size in n], indexing="ij"),
                       axis=-1)
    phi = padded + grid

    def at(di, dj, dk):
        return phi[1 + di:1 + di + n[0], 1 + dj:1 + dj + n[1], 1 + dk:1 + dk + n[2]]

    centre = at(0, 0, 0)
    forward = [at(1, 0, 0) - centre, at(0, 1, 0) - centre, at(0, 0, 1) - centre]
    backward = [centre - at(-1, 0, 0), centre - at(0, -1, 0), centre - at(0, 0, -1)]
    def determinant(columns):
        return numpy.linalg.det(numpy.stack(columns, axis=-1)).transpose(2, 1, 0)

    # One stencil's matrices at a time: ten at once would take 720 bytes a voxel.
    determinants = [determinant([backward[a] if s & (4 >> a) else forward[a] for a in range(3)])
                    for s in range(8)]
    determinants.append(determinant([at(-1, -1, 0) - centre, at(-1, 0, -1) - centre,
                                     at(0, -1, -1) - centre]))
    determinants.append(determinant([at(1, 1, 0) - centre, at(0, 1, 1) - centre,
                                     at(1, 0, 1) - centre]))
    return numpy.stack(determinants)


def learn2reg_log_determinant(u, index_to_physical):
    """log(clip(det J + 3)) over the voxels 2 or more from every face, and
    where they are: ([k, j, i] values, [k, j, i] boolean)."""
    v = _index_frame(u, index_to_physical)
    padded = numpy.pad(v, ((1, 1), (1, 1), (1, 1), (0, 0)))
    n = v.shape[:3]
    columns = []
    for axis in range(3):
        plus = [slice(1, 1 + size) for size in n]
        minus = [slice(1, 1 + size) for size in n]
        plus[axis] = slice(2, 2 + n[axis])
        minus[axis] = slice(0, n[axis])
        columns.append(0.5 * (padded[tuple(plus)] - padded[tuple(minus)]))
    jacobian = numpy.eye(3) + numpy.stack(columns, axis=-1)
    values = numpy.log(numpy.clip(numpy.linalg.det(jacobian) + 3.0, 1e-9, 1e9))
    interior = numpy.zeros(n, dtype=bool)
    interior[2:-2, 2:-2, 2:-2] = True
    return values.transpose(2, 1, 0), interior.transpose(2, 1, 0)


def statistics(u, index_to_physical, region=None):
    """Every column of vtkDeformationStatistics for one region."""
    if region is None:
        region = numpy.ones(u.shape[:3], dtype=bool)
    voxel_volume = abs(numpy.linalg.det(index_to_physical))
    voxels = int(region.sum())
    det = central_determinant(u, index_to_physical)[region]
    finite = det[numpy.isfinite(det)]
    digital = digital_determinants(u, index_to_physical)[:, region]
    folded_digital = ((digital <= 0) | ~numpy.isfinite(digital)).any(axis=0)
    ndv = (-numpy.minimum(numpy.where(numpy.isfinite(digital), digital, 0.0), 0.0) / 12.0).sum()
    logarithm, interior = learn2reg_log_determinant(u, index_to_physical)
    positive = finite[finite > 0]
    change = (finite - 1.0).sum()
    return {
        "voxels": voxels,
        "volume_mm3": voxels * voxel_volume,
        "det_min": finite.min(),
        "det_max": finite.max(),
        "det_mean": finite.mean(),
        "det_std": finite.std(),
        "det_p01": numpy.percentile(finite, 1),
        "det_p50": numpy.percentile(finite, 50),
        "det_p99": numpy.percentile(finite, 99),
        "folds_central": int((det <= 0).sum() + (~numpy.isfinite(det)).sum()),
        "folds_central_percent": 100.0 * ((det <= 0).sum() + (~numpy.isfinite(det)).sum()) / voxels,
        "folds_digital": int(folded_digital.sum()),
        "folds_digital_percent": 100.0 * folded_digital.sum() / voxels,
        "ndv": ndv,
        "ndv_mm3": ndv * voxel_volume,
        "ndv_percent": 100.0 * ndv / voxels,
        "sdlogj": numpy.log(positive).std(),
        "sdlogj_excluded": voxels - positive.size,
        "sdlogj_l2r": logarithm[region & interior].std(),
        "volume_change_mm3": change * voxel_volume,
        "volume_change_percent": 100.0 * change / finite.size,
        "nonfinite": voxels - finite.size,
    }
