#!/usr/bin/env python3
"""Synthetic fixed/moving phantom pair for the ANTs test data (python3 + numpy only).

Writes fixed.nii.gz, moving.nii.gz (float32 NIfTI-1, qform and sform both set and
consistent) and phantom-truth.txt into the output folder (argv[1], default ".").

All geometry below is in ITK/ANTs physical space (LPS, mm).  NIfTI stores RAS, so
the header gets diag(-1,-1,1) * (direction * spacing) and diag(-1,-1,1) * origin;
ITK's NIfTI reader undoes that flip and sees exactly DIRECTION / ORIGIN below.

fixed(x)  = F(x), F = sum of anisotropic Gaussian blobs (analytic).
moving(y) = F(psi(y)), psi = phi^-1, phi = A o N  (fixed point -> moving point):
  A(x)     = M (x - C) + C + T       (det M ~ 1.20: the moving anatomy is bigger)
  N^-1(z)  = z - sum_k a_k (z - p_k) exp(-|z - p_k|^2 / (2 s_k^2))
               - sum_j v_j exp(-|z - q_j|^2 / (2 r_j^2))
             (a_k > 0: local bulge in the moving image, a_k < 0: local shrink;
              v_j: a smooth local shift of a few mm)
so psi(y) = N^-1(M^-1 (y - C - T) + C), evaluated analytically (no resampling).
ANTs' fixed->moving transform (what antsRegistration writes) approximates phi.
"""
import gzip
import struct
import sys
import os

import numpy as np

SIZE = (26, 28, 22)   # small on purpose: keeps the committed fields ~2 MB in all
SPACING = (2.0, 2.2, 2.5)
ORIGIN = np.array([-25.0, 12.5, -30.0])


def rotation(axis, deg):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    t = np.radians(deg)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


# Image direction: 18 degrees about the oblique axis (1, 2, 3).
DIRECTION = rotation((1.0, 2.0, 3.0), 18.0)

# Physical centre of the fixed grid.
CENTER = ORIGIN + DIRECTION @ (np.array(SPACING) * (np.array(SIZE) - 1) / 2.0)

# Known affine (fixed -> moving): rotation 8 deg about (-2, 1, 1) times an
# anisotropic scaling, about CENTER, plus a shift.
SCALE = np.diag([1.10, 1.05, 1.04])               # det 1.2012
M = rotation((-2.0, 1.0, 1.0), 8.0) @ SCALE
T = np.array([3.0, -2.0, 4.0])

# Blobs: (offset from CENTER [mm], sigmas [mm], amplitude).  Asymmetric layout
# and anisotropic sigmas so that rotation, scaling and shift are all observable.
BLOBS = [
    ((0.0, 0.0, 0.0), (9.0, 7.5, 6.5), 100.0),
    ((10.0, 4.0, -3.0), (3.5, 3.5, 3.5), 80.0),
    ((-8.0, 7.0, 5.0), (4.0, 3.0, 3.0), 60.0),
    ((3.0, -11.0, 6.0), (3.0, 4.5, 3.5), 70.0),
    ((-6.0, -6.0, -9.0), (3.0, 3.0, 3.0), 90.0),
    ((5.0, 9.0, 9.0), (2.8, 2.8, 4.0), 50.0),
]

# Local nonlinear part, defined on N^-1 (in fixed space): (centre offset, sigma, a).
BULGES = [
    ((10.0, 4.0, -3.0), 5.0, 0.18),    # around blob 1: bigger in the moving image
    ((-8.0, 7.0, 5.0), 4.5, -0.15),    # around blob 2: smaller in the moving image
]
# Local shift on N^-1: (centre offset, sigma, v [mm]); |v| max|grad w| ~ 0.25 < 1.
SHIFTS = [
    ((3.0, -8.0, 4.0), 6.0, (3.5, -2.8, 2.1)),
]


def phantom(p):
    """p: (..., 3) physical points -> intensities."""
    out = np.zeros(p.shape[:-1])
    for off, sig, amp in BLOBS:
        d = (p - (CENTER + np.array(off))) / np.array(sig)
        out += amp * np.exp(-0.5 * np.sum(d * d, axis=-1))
    return out


def n_inverse(z):
    out = z.copy()
    for off, sig, a in BULGES:
        d = z - (CENTER + np.array(off))
        w = np.exp(-np.sum(d * d, axis=-1) / (2.0 * sig * sig))
        out -= a * d * w[..., None]
    for off, sig, v in SHIFTS:
        d = z - (CENTER + np.array(off))
        w = np.exp(-np.sum(d * d, axis=-1) / (2.0 * sig * sig))
        out -= np.array(v) * w[..., None]
    return out


def psi(y):
    """moving-space point -> fixed-space point (inverse of phi = A o N)."""
    Minv = np.linalg.inv(M)
    z = (y - CENTER - T) @ Minv.T + CENTER
    return n_inverse(z)


def grid_points():
    idx = np.stack(np.meshgrid(*[np.arange(n) for n in SIZE], indexing="ij"), axis=-1)
    return ORIGIN + (idx * np.array(SPACING)) @ DIRECTION.T   # (nx, ny, nz, 3)


def quaternion(R):
    """Proper rotation -> NIfTI (b, c, d) with a >= 0."""
    w = np.sqrt(max(0.0, 1.0 + np.trace(R))) / 2.0
    if w > 1e-6:
        b = (R[2, 1] - R[1, 2]) / (4 * w)
        c = (R[0, 2] - R[2, 0]) / (4 * w)
        d = (R[1, 0] - R[0, 1]) / (4 * w)
    else:
        raise ValueError("rotation too close to 180 degrees for this simple code")
    return b, c, d


def write_nifti(path, data):
    flip = np.diag([-1.0, -1.0, 1.0])            # LPS -> RAS
    R = flip @ DIRECTION
    o = flip @ ORIGIN
    A = R @ np.diag(SPACING)
    assert np.linalg.det(R) > 0
    b, c, d = quaternion(R)
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, *SIZE, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 16, 32)        # datatype FLOAT32, bitpix
    struct.pack_into("<8f", h, 76, 1.0, *SPACING, 0, 0, 0, 0)   # pixdim[0] = qfac
    struct.pack_into("<f", h, 108, 352.0)         # vox_offset
    struct.pack_into("<ff", h, 112, 1.0, 0.0)     # scl_slope, scl_inter
    h[123] = 2 | 8                                # xyzt_units: mm, s
    struct.pack_into("<ff", h, 124, float(data.max()), float(data.min()))
    h[148:148 + 28] = b"DeformCast synthetic phantom"
    struct.pack_into("<hh", h, 252, 1, 1)         # qform_code, sform_code = SCANNER
    struct.pack_into("<6f", h, 256, b, c, d, *o)
    for r in range(3):
        struct.pack_into("<4f", h, 280 + 16 * r, *A[r], o[r])
    h[344:348] = b"n+1\0"
    raw = bytes(h) + b"\0\0\0\0" + np.asarray(data, "<f4").tobytes(order="F")
    with gzip.GzipFile(path, "wb", mtime=0) as f:   # mtime=0: reproducible bytes
        f.write(raw)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    pts = grid_points()
    fixed = phantom(pts).astype(np.float32)
    moving = phantom(psi(pts)).astype(np.float32)
    write_nifti(os.path.join(out, "fixed.nii.gz"), fixed)
    write_nifti(os.path.join(out, "moving.nii.gz"), moving)
    np.set_printoptions(precision=10, suppress=True)
    with open(os.path.join(out, "phantom-truth.txt"), "w") as f:
        f.write("# Ground truth of make-phantom.py (ITK/LPS physical space, mm)\n")
        f.write("size %s\nspacing %s\norigin %s\n" % (SIZE, SPACING, ORIGIN.tolist()))
        f.write("direction (rows) %s\n" % DIRECTION.tolist())
        f.write("center C %s\n" % CENTER.tolist())
        f.write("affine phi_A(x) = M (x - C) + C + T\nM (rows) %s\nT %s\ndet M %.10f\n"
                % (M.tolist(), T.tolist(), np.linalg.det(M)))
        f.write("N^-1(z) = z - sum a (z-p) exp(-|z-p|^2/(2 s^2)); (p, s, a):\n")
        for off, sig, a in BULGES:
            f.write("  %s %s %s\n" % ((CENTER + np.array(off)).tolist(), sig, a))
        f.write("  - sum v exp(-|z-q|^2/(2 r^2)); (q, r, v):\n")
        for off, sig, v in SHIFTS:
            f.write("  %s %s %s\n" % ((CENTER + np.array(off)).tolist(), sig, list(v)))
        f.write("fixed range %g %g, moving range %g %g\n"
                % (fixed.min(), fixed.max(), moving.min(), moving.max()))


if __name__ == "__main__":
    main()
