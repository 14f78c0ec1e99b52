#!/usr/bin/env python3
"""Synthetic reference/floating phantom pair for the NiftyReg test data (python3 + numpy).

Writes ref.nii.gz, flo.nii.gz (float32 NIfTI-1, qform_code 1 and sform_code 2 holding
the same matrix) and phantom-truth.txt into the output folder (argv[1], default ".").

All geometry here is NIfTI world space (RAS, mm), which is what NiftyReg works in.
(ITK/LPS = diag(-1,-1,1) * RAS.)

ref(x) = P(x), P = sum of anisotropic Gaussian blobs (analytic) + a wide background.
flo(y) = P(psi(y)), evaluated analytically (no resampling), with
  psi(y) = N(B(y)),  B(y) = M (y - C) + C + t           (small affine, det M ~ 0.95)
  N(z)   = z + sum_k a_k (z - p_k) exp(-|z - p_k|^2 / (2 s_k^2))
so the floating anatomy is a copy of P seen through psi; NiftyReg's transformation
T (reference point -> floating point) approximates psi^-1:
  a_k > 0  -> the blob is smaller in flo -> det J(T) < 1 near p_k,
  a_k < 0  -> the blob is bigger in flo  -> det J(T) > 1 near p_k.
Both images share one grid (32 x 36 x 28, 2.0 x 2.3 x 2.6 mm, rotated 18 deg about the
oblique axis (2, -1, 3), non-zero origin).

Also writes probe.nii.gz: a coarse 13 x 13 x 12 grid (6.5 x 7.0 x 7.5 mm) turned a further
25 deg about (1, 1, 0), centred on the reference but larger than it, so that some of its
voxels fall outside NiftyReg's control point lattice.  NiftyReg's reg_transform and
reg_jacobian evaluated on it test the world -> grid mapping for arbitrary points
(not the reference lattice) and what happens beyond the lattice.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nii  # noqa: E402

SIZE = (32, 36, 28)
SPACING = (2.0, 2.3, 2.6)
ORIGIN = np.array([-30.5, 14.25, -38.0])


def rotation(axis, deg):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    t = np.radians(deg)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


DIRECTION = rotation((2.0, -1.0, 3.0), 18.0)
AFFINE = np.eye(4)
AFFINE[:3, :3] = DIRECTION @ np.diag(SPACING)
AFFINE[:3, 3] = ORIGIN
CENTER = ORIGIN + DIRECTION @ (np.array(SPACING) * (np.array(SIZE) - 1) / 2.0)

PROBE_SIZE = (13, 13, 12)
PROBE_SPACING = (6.5, 7.0, 7.5)
PROBE_DIRECTION = rotation((1.0, 1.0, 0.0), 25.0) @ DIRECTION
PROBE_AFFINE = np.eye(4)
PROBE_AFFINE[:3, :3] = PROBE_DIRECTION @ np.diag(PROBE_SPACING)
PROBE_AFFINE[:3, 3] = CENTER - PROBE_DIRECTION @ (
    np.array(PROBE_SPACING) * (np.array(PROBE_SIZE) - 1) / 2.0)

# Small affine part of psi (floating -> phantom), about CENTER.
M = rotation((0.0, 1.0, 1.0), 4.0) @ np.diag([0.98, 0.985, 0.985])
T = np.array([1.5, -1.0, 2.0])

# Blobs: (offset from CENTER in the image's own axes [mm], sigmas [mm], amplitude).
BLOBS = [
    ((0.0, 0.0, 0.0), (10.0, 8.0, 7.0), 100.0),
    ((13.0, 6.0, -5.0), (4.0, 4.0, 4.0), 80.0),
    ((-11.0, 9.0, 7.0), (4.5, 3.5, 3.5), 70.0),
    ((4.0, -14.0, 8.0), (3.5, 5.0, 4.0), 75.0),
    ((-8.0, -8.0, -12.0), (3.5, 3.5, 3.5), 90.0),
    ((7.0, 12.0, 12.0), (3.0, 3.0, 4.5), 55.0),
    ((-15.0, -3.0, -2.0), (3.0, 4.0, 3.0), 65.0),
]
BACKGROUND = 20.0  # wide Gaussian (sigma 22 mm) so that the whole field of view has signal
# Local nonlinear part N: (centre offset, sigma [mm], a).
BULGES = [
    ((13.0, 6.0, -5.0), 6.0, 0.16),
    ((-11.0, 9.0, 7.0), 6.0, -0.13),
    ((4.0, -14.0, 8.0), 7.0, 0.10),
]


def world(off):
    return CENTER + DIRECTION @ np.asarray(off, float)


def phantom(p):
    out = BACKGROUND * np.exp(-0.5 * np.sum(((p - CENTER) / 22.0) ** 2, axis=-1))
    for off, sig, amp in BLOBS:
        d = ((p - world(off)) @ DIRECTION) / np.array(sig)   # blob axes = image axes
        out += amp * np.exp(-0.5 * np.sum(d * d, axis=-1))
    return out


def psi(y):
    z = (y - CENTER) @ M.T + CENTER + T
    out = z.copy()
    for off, s, a in BULGES:
        d = z - world(off)
        out += a * d * np.exp(-0.5 * np.sum(d * d, axis=-1) / s ** 2)[..., None]
    return out


def grid_points(size=SIZE, affine=AFFINE):
    i, j, k = np.meshgrid(*[np.arange(n, dtype=float) for n in size], indexing="ij")
    v = np.stack([i, j, k, np.ones_like(i)], axis=-1)
    return (v @ affine.T)[..., :3]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    p = grid_points()
    Q = nii.write(os.path.join(out, "ref.nii.gz"), phantom(p), AFFINE,
                  descrip="DeformCast NiftyReg phantom: reference")
    nii.write(os.path.join(out, "flo.nii.gz"), phantom(psi(p)), AFFINE,
              descrip="DeformCast NiftyReg phantom: floating = P(psi(y))")
    nii.write(os.path.join(out, "probe.nii.gz"),
              phantom(grid_points(PROBE_SIZE, PROBE_AFFINE)), PROBE_AFFINE,
              descrip="DeformCast NiftyReg probe grid (oblique, beyond the lattice)")
    # det J of psi on the grid (finite differences in world space), for the record
    h = 1e-3
    J = np.empty(p.shape + (3,))
    for c in range(3):
        e = np.zeros(3); e[c] = h
        J[..., c] = (psi(p + e) - psi(p - e)) / (2 * h)
    dpsi = np.linalg.det(J)
    with open(os.path.join(out, "phantom-truth.txt"), "w") as f:
        f.write("# make-phantom.py: NIfTI world (RAS, mm)\n")
        f.write("size %d %d %d\nspacing %g %g %g\n" % (SIZE + SPACING))
        f.write("voxel_to_ras (written as qform and sform)\n")
        for r in Q:
            f.write("  %.9f %.9f %.9f %.9f\n" % tuple(r))
        f.write("center %.6f %.6f %.6f\n" % tuple(CENTER))
        f.write("psi affine M (about center)\n")
        for r in M:
            f.write("  %.9f %.9f %.9f\n" % tuple(r))
        f.write("psi affine t %g %g %g ; det M %.6f\n" % (tuple(T) + (np.linalg.det(M),)))
        f.write("det J(psi) on the grid: min %.4f max %.4f; "
                "expected det J(T) ~ 1/det J(psi): %.4f .. %.4f\n"
                % (dpsi.min(), dpsi.max(), 1 / dpsi.max(), 1 / dpsi.min()))
    print(open(os.path.join(out, "phantom-truth.txt")).read())


if __name__ == "__main__":
    main()
