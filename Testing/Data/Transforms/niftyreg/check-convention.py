#!/usr/bin/env python3
"""Re-evaluate NiftyReg's cubic B-spline control point grids (reg_f3d -cpp) from the grid
file alone, as CONVENTIONS.md describes, and compare with NiftyReg's own dense outputs.

Usage: check-convention.py [folder]   (python3 + numpy; folder default: this script's)

Evaluation (double precision here; NiftyReg computes in float32):
  M   = cpp sform if sform_code > 0 else qform     (grid voxel -> world RAS mm)
  g   = M^-1 [x; 1]                                (x: world RAS point)
  p   = floor(g), t = g - p
  T(x)= sum_{a,b,c=0..3} B_a(t_x) B_b(t_y) B_c(t_z) P[p-1+(a,b,c)]
        B = uniform cubic B-spline: (1-t)^3/6, (3t^3-6t^2+4)/6, (-3t^3+3t^2+3t+1)/6, t^3/6
        P[i] = stored control point POSITION (world RAS mm) for i inside the lattice;
               for i outside: P[clamp(i)] + M33 (i - clamp(i))  ("sliding": the
               displacement of the nearest border node is extended, positions follow).
  u(x)= T(x) - x   (RAS; LPS: u_LPS = diag(-1,-1,1) u_RAS, x_LPS likewise)
  J_world = dT/dx = J_idx M33^-1 with J_idx[:, j] = dT/dg_j (analytic B-spline derivative)
  reg_jacobian -jacM stores M33^-1 J_idx = M33^-1 J_world M33 (the grid-index frame!),
  whose determinant is det J_world.
"""
import itertools
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True
sys.path.insert(0, HERE)
import nii  # noqa: E402

NIFTI_INTENT_VECTOR = 1007
DEF_FIELD, DISP_FIELD, CUB_SPLINE_GRID = 0, 1, 2


def world_matrix(h):
    return h["sform"] if h["sform_code"] > 0 else h["qform"]


def bspline(t):
    """t: (...,) -> basis (..., 4) and first derivative (..., 4)."""
    t = t[..., None]
    tt = t * t
    B = np.concatenate([(1 - t) ** 3 / 6, (3 * tt * t - 6 * tt + 4) / 6,
                        (-3 * tt * t + 3 * tt + 3 * t + 1) / 6, tt * t / 6], axis=-1)
    dB = np.concatenate([-(1 - t) ** 2 / 2, (3 * tt - 4 * t) / 2,
                         (-3 * tt + 2 * t + 1) / 2, tt / 2], axis=-1)
    return B, dB


class Grid:
    def __init__(self, path, outside="slide"):
        h, d = nii.read(path)
        self.h = h
        assert h["intent_code"] == NIFTI_INTENT_VECTOR, h["intent_code"]
        assert h["intent_name"] == "NREG_TRANS", h["intent_name"]
        assert int(round(h["intent_p1"])) == CUB_SPLINE_GRID, h["intent_p1"]
        assert h["dim"][0] == 5 and h["dim"][4] == 1 and h["dim"][5] == 3, h["dim"]
        self.P = np.asarray(d[:, :, :, 0, :], dtype=np.float64)   # (nx, ny, nz, 3)
        self.n = np.array(self.P.shape[:3])
        self.M = world_matrix(h)
        self.Minv = np.linalg.inv(self.M)
        self.outside = outside

    def node(self, idx):
        """idx: (N, 3) integer node indices -> (N, 3) positions (world RAS mm)."""
        c = np.clip(idx, 0, self.n - 1)
        pos = self.P[c[:, 0], c[:, 1], c[:, 2]]
        if self.outside == "slide":          # NiftyReg get_SlidedValues
            pos = pos + (idx - c) @ self.M[:3, :3].T
        elif self.outside == "clamp":        # alternative: clamp positions (wrong)
            pass
        elif self.outside == "identity":     # alternative: identity node outside (wrong)
            out = np.any(idx != c, axis=1)
            pos = pos.copy()
            pos[out] = idx[out] @ self.M[:3, :3].T + self.M[:3, 3]
        return pos

    def evaluate(self, x):
        """x: (N, 3) world RAS -> T(x) (N,3), J_world (N,3,3), J_gridframe (N,3,3)."""
        g = x @ self.Minv[:3, :3].T + self.Minv[:3, 3]
        pre = np.floor(g).astype(int)
        B, dB = bspline(g - pre)
        N = len(x)
        T = np.zeros((N, 3))
        Jidx = np.zeros((N, 3, 3))
        for a, b, c in itertools.product(range(4), repeat=3):
            pos = self.node(pre - 1 + np.array([a, b, c]))
            w = B[:, 0, a] * B[:, 1, b] * B[:, 2, c]
            T += w[:, None] * pos
            Jidx[:, :, 0] += (dB[:, 0, a] * B[:, 1, b] * B[:, 2, c])[:, None] * pos
            Jidx[:, :, 1] += (B[:, 0, a] * dB[:, 1, b] * B[:, 2, c])[:, None] * pos
            Jidx[:, :, 2] += (B[:, 0, a] * B[:, 1, b] * dB[:, 2, c])[:, None] * pos
        R = self.Minv[:3, :3]
        return T, Jidx @ R, R @ Jidx, g


def lattice_points(path):
    h, d = nii.read(path)
    M = world_matrix(h)
    n = h["dim"][1:4]
    i, j, k = np.meshgrid(*[np.arange(v, dtype=float) for v in n], indexing="ij")
    v = np.stack([i, j, k], axis=-1).reshape(-1, 3, order="F")   # x fastest
    return v @ M[:3, :3].T + M[:3, 3], tuple(n)


def field(path, expect_p1):
    h, d = nii.read(path)
    assert h["intent_name"] == "NREG_TRANS" and int(round(h["intent_p1"])) == expect_p1
    return np.asarray(d[:, :, :, 0, :], np.float64).reshape(-1, 3, order="F")


def scalar(path):
    return np.asarray(nii.read(path)[1], np.float64).reshape(-1, order="F")


def report(title, err, unit=""):
    print("  %-58s max %.3g%s" % (title, np.max(err), unit))
    return float(np.max(err))


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else HERE
    f = lambda name: os.path.join(folder, name)  # noqa: E731
    worst = {}

    # ---- geometry of the grid against the reference --------------------------------
    href, _ = nii.read(f("ref.nii.gz"))
    grid = Grid(f("cpp.nii.gz"))
    hc = grid.h
    s = np.array(hc["pixdim"][1:4], float)
    dref = np.array(href["pixdim"][1:4], float)
    nref = np.array(href["dim"][1:4])
    Mref = world_matrix(href)
    print("Grid geometry (cpp.nii.gz vs ref.nii.gz)")
    print("  spacing %s mm, dims %s; ceil(n*d/s+3) = %s" % (
        s, grid.n, np.ceil(nref * dref / s + 3).astype(int)))
    expect = Mref[:3, :3] * (s / dref)
    print("  sform 3x3 == ref sform 3x3 * spacing/ref_pixdim:  max diff %.2g" %
          np.abs(grid.M[:3, :3] - expect).max())
    o = grid.M @ np.array([1.0, 1.0, 1.0, 1.0])
    print("  grid node (1,1,1) - ref voxel (0,0,0) [mm]:         %s" %
          np.array2string(o[:3] - Mref[:3, 3], precision=6))
    print("  cpp qform vs sform:                                  max diff %.2g" %
          np.abs(hc["qform"] - hc["sform"]).max())
    ident = (np.stack(np.meshgrid(*[np.arange(v) for v in grid.n], indexing="ij"), -1)
             @ grid.M[:3, :3].T + grid.M[:3, 3])
    print("  stored vectors minus node world positions (= displacement): |u| max %.3f mm,"
          " |stored| max %.1f mm" % (np.linalg.norm(grid.P - ident, axis=-1).max(),
                                      np.abs(grid.P).max()))

    # ---- reference lattice ------------------------------------------------------------
    x, n = lattice_points(f("ref.nii.gz"))
    T, Jw, Jg, g = grid.evaluate(x)
    print("\ncpp.nii.gz on the reference lattice %s (%d points, grid coords %.2f..%.2f)" % (
        n, len(x), g.min(), g.max()))
    worst["def"] = report("|T(x) - def.nii.gz| (positions)",
                          np.linalg.norm(T - field(f("def.nii.gz"), DEF_FIELD), axis=1), " mm")
    worst["disp"] = report("|T(x) - x - disp.nii.gz| (displacements)",
                           np.linalg.norm(T - x - field(f("disp.nii.gz"), DISP_FIELD), axis=1),
                           " mm")
    jac = scalar(f("jac.nii.gz"))
    dj = np.linalg.det(Jw)
    worst["jac"] = report("|det J - jac.nii.gz| / jac.nii.gz", np.abs(dj - jac) / np.abs(jac))
    print("  det J range: NiftyReg %.4f .. %.4f, here %.4f .. %.4f" % (
        jac.min(), jac.max(), dj.min(), dj.max()))
    print("  |u| range %.3f .. %.3f mm" % tuple(np.percentile(np.linalg.norm(T - x, axis=1), [0, 100])))

    # ---- probe lattice: arbitrary points, some beyond the control point lattice --------
    if os.path.exists(f("probe.nii.gz")):
        x, n = lattice_points(f("probe.nii.gz"))
        T, Jw, Jg, g = grid.evaluate(x)
        inner = np.all((g >= 1) & (g <= grid.n - 2), axis=1)   # full 4^3 support inside
        print("\ncpp.nii.gz on the probe lattice %s: %d points, %d need nodes outside the "
              "lattice (grid coords %.2f..%.2f)" % (n, len(x), (~inner).sum(), g.min(), g.max()))
        disp = field(f("probe_disp.nii.gz"), DISP_FIELD)
        worst["probe_disp"] = report("|T(x) - x - probe_disp.nii.gz| (all points)",
                                     np.linalg.norm(T - x - disp, axis=1), " mm")
        jac = scalar(f("probe_jac.nii.gz"))
        worst["probe_jac"] = report("|det J - probe_jac| / probe_jac",
                                    np.abs(np.linalg.det(Jw) - jac) / np.abs(jac))
        jm = np.asarray(nii.read(f("probe_jacmat.nii.gz"))[1], np.float64)
        jm = jm.reshape(-1, 9, order="F").reshape(-1, 3, 3)     # xx xy xz yx ... row-major
        worst["probe_jacmat"] = report("|M33^-1 J_world M33 - probe_jacmat| (grid frame)",
                                       np.abs(Jg - jm).max(axis=(1, 2)))
        report("  (for contrast) |J_world - probe_jacmat|", np.abs(Jw - jm).max(axis=(1, 2)))
        for alt in ("clamp", "identity"):
            Ta = Grid(f("cpp.nii.gz"), outside=alt).evaluate(x)[0]
            report("  (alternative outside=%s) |T - x - probe_disp|" % alt,
                   np.linalg.norm(Ta - x - disp, axis=1), " mm")
        far = np.any((g < -1) | (g >= grid.n), axis=1)
        print("  %d probe points have every node of their support, along some axis, beyond the "
              "lattice:\n  there NiftyReg's displacement is constant along that axis (border "
              "nodes' displacement)" % far.sum())

    # ---- affine-initialised grid ------------------------------------------------------
    if os.path.exists(f("cpp_aff.nii.gz")):
        ga = Grid(f("cpp_aff.nii.gz"))
        x, n = lattice_points(f("ref.nii.gz"))
        T, Jw, Jg, g = ga.evaluate(x)
        print("\ncpp_aff.nii.gz (reg_f3d -aff aff.txt) on the reference lattice; "
              "extensions in header: %d" % len(ga.h["extensions"]))
        worst["disp_aff"] = report("|T(x) - x - disp_aff.nii.gz| (from the grid alone)",
                                   np.linalg.norm(T - x - field(f("disp_aff.nii.gz"), DISP_FIELD),
                                                  axis=1), " mm")
        if os.path.exists(f("jac_aff.nii.gz")):
            jac = scalar(f("jac_aff.nii.gz"))
            worst["jac_aff"] = report("|det J - jac_aff.nii.gz| / jac_aff.nii.gz",
                                      np.abs(np.linalg.det(Jw) - jac) / np.abs(jac))
        A = np.loadtxt(f("aff.txt"))
        ident = (np.stack(np.meshgrid(*[np.arange(v) for v in ga.n], indexing="ij"), -1)
                 @ ga.M[:3, :3].T + ga.M[:3, 3])
        Aid = ident @ A[:3, :3].T + A[:3, 3]
        print("  node positions - node world positions: rms %.3f mm; "
              "node positions - aff.txt * node world positions: rms %.3f mm" % (
                  np.sqrt(np.mean(np.sum((ga.P - ident) ** 2, -1))),
                  np.sqrt(np.mean(np.sum((ga.P - Aid) ** 2, -1)))))
        print("  det(aff.txt 3x3) = %.5f; cpp_aff carries no affine elsewhere (no extension),"
              " so the affine is baked into the node positions" % np.linalg.det(A[:3, :3]))

    tol = {"def": 1e-4, "disp": 1e-4, "jac": 1e-4, "probe_disp": 1e-4, "probe_jac": 1e-4,
           "probe_jacmat": 1e-4, "disp_aff": 1e-4, "jac_aff": 1e-4}
    bad = [k for k, v in worst.items() if v > tol[k]]
    print("\nRESULT: %s" % ("all agree to float32 precision" if not bad else "MISMATCH " + str(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
