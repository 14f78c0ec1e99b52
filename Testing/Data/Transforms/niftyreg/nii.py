"""Minimal NIfTI-1 reader/writer (python3 + numpy only; no nibabel).

read(path)  -> (hdr, data): hdr is a dict of the raw header fields (dim, pixdim,
               intent_*, datatype, qform/sform codes, quatern_*, qoffset_*, srow_*,
               plus 'qform' and 'sform' 4x4 matrices rebuilt exactly as
               nifti1_io's nifti_quatern_to_mat44 does), data an array indexed
               [x, y, z, t, u, ...] (NIfTI order, x fastest on disk).
write(path, data, affine, ...) writes float32 with qform == sform (rigid + pixdim).
header_text(hdr) -> a printable dump.
"""
import gzip
import struct

import numpy as np

DTYPES = {2: np.uint8, 4: np.int16, 8: np.int32, 16: np.float32, 64: np.float64,
          256: np.int8, 512: np.uint16, 768: np.uint32}
INTENT_NAMES = {0: "NIFTI_INTENT_NONE", 1007: "NIFTI_INTENT_VECTOR",
                1006: "NIFTI_INTENT_DISPVECT"}
NREG_TRANS_TYPE = ["DEF_FIELD", "DISP_FIELD", "CUB_SPLINE_GRID", "DEF_VEL_FIELD",
                   "DISP_VEL_FIELD", "SPLINE_VEL_GRID", "LIN_SPLINE_GRID"]


def _open(path, mode):
    return gzip.open(path, mode) if str(path).endswith(".gz") else open(path, mode)


def quatern_to_mat44(b, c, d, qx, qy, qz, dx, dy, dz, qfac):
    """nifti1_io.c nifti_quatern_to_mat44, in double precision."""
    b, c, d = float(b), float(c), float(d)
    a = 1.0 - (b * b + c * c + d * d)
    if a < 1.e-7:
        a = 1.0 / np.sqrt(b * b + c * c + d * d)
        b *= a; c *= a; d *= a
        a = 0.0
    else:
        a = np.sqrt(a)
    xd = dx if dx > 0 else 1.0
    yd = dy if dy > 0 else 1.0
    zd = dz if dz > 0 else 1.0
    if qfac < 0:
        zd = -zd
    R = np.eye(4)
    R[0, :3] = [(a * a + b * b - c * c - d * d) * xd, 2 * (b * c - a * d) * yd, 2 * (b * d + a * c) * zd]
    R[1, :3] = [2 * (b * c + a * d) * xd, (a * a + c * c - b * b - d * d) * yd, 2 * (c * d - a * b) * zd]
    R[2, :3] = [2 * (b * d - a * c) * xd, 2 * (c * d + a * b) * yd, (a * a + d * d - c * c - b * b) * zd]
    R[:3, 3] = [qx, qy, qz]
    return R


def rot_to_quatern(R):
    """Proper rotation (det +1) -> (b, c, d) with a >= 0 (nifti_mat44_to_quatern)."""
    a = 0.5 * np.sqrt(max(1.0 + np.trace(R), 0.0))
    if a < 0.1:
        raise ValueError("use a rotation of less than ~170 degrees")
    b = 0.25 * (R[2, 1] - R[1, 2]) / a
    c = 0.25 * (R[0, 2] - R[2, 0]) / a
    d = 0.25 * (R[1, 0] - R[0, 1]) / a
    return b, c, d


def read(path):
    with _open(path, "rb") as f:
        raw = f.read()
    if struct.unpack_from("<i", raw, 0)[0] != 348:
        raise ValueError("not a little-endian NIfTI-1 file")
    h = {}
    h["dim"] = list(struct.unpack_from("<8h", raw, 40))
    h["intent_p1"], h["intent_p2"], h["intent_p3"] = struct.unpack_from("<3f", raw, 56)
    h["intent_code"], h["datatype"], h["bitpix"] = struct.unpack_from("<3h", raw, 68)
    h["pixdim"] = list(struct.unpack_from("<8f", raw, 76))
    h["vox_offset"], h["scl_slope"], h["scl_inter"] = struct.unpack_from("<3f", raw, 108)
    h["xyzt_units"] = raw[123]
    h["cal_max"], h["cal_min"] = struct.unpack_from("<2f", raw, 124)
    h["descrip"] = raw[148:228].split(b"\0")[0].decode("latin-1")
    h["aux_file"] = raw[228:252].split(b"\0")[0].decode("latin-1")
    h["qform_code"], h["sform_code"] = struct.unpack_from("<2h", raw, 252)
    h["quatern_b"], h["quatern_c"], h["quatern_d"] = struct.unpack_from("<3f", raw, 256)
    h["qoffset_x"], h["qoffset_y"], h["qoffset_z"] = struct.unpack_from("<3f", raw, 268)
    srow = np.array(struct.unpack_from("<12f", raw, 280), dtype=np.float32).reshape(3, 4)
    h["srow"] = srow
    h["intent_name"] = raw[328:344].split(b"\0")[0].decode("latin-1")
    h["magic"] = raw[344:348]
    h["extension"] = raw[348:352] if len(raw) >= 352 else b""
    # NIfTI extensions (NiftyReg f3d2 stores affines there): list of (ecode, bytes)
    exts = []
    if len(raw) >= 352 and raw[348] != 0:
        off = 352
        while off + 8 <= int(h["vox_offset"]):
            esize, ecode = struct.unpack_from("<2i", raw, off)
            if esize < 8:
                break
            exts.append((ecode, raw[off + 8:off + esize]))
            off += esize
    h["extensions"] = exts
    S = np.eye(4)
    S[:3, :] = srow.astype(np.float64)
    h["sform"] = S
    qfac = -1.0 if h["pixdim"][0] < 0 else 1.0
    h["qform"] = quatern_to_mat44(h["quatern_b"], h["quatern_c"], h["quatern_d"],
                                  h["qoffset_x"], h["qoffset_y"], h["qoffset_z"],
                                  h["pixdim"][1], h["pixdim"][2], h["pixdim"][3], qfac)
    nd = h["dim"][0]
    shape = tuple(h["dim"][1:1 + nd])
    dt = np.dtype(DTYPES[h["datatype"]]).newbyteorder("<")
    n = int(np.prod(shape))
    data = np.frombuffer(raw, dtype=dt, count=n, offset=int(h["vox_offset"]))
    data = data.reshape(shape, order="F")
    if h["scl_slope"] not in (0.0, 1.0) or h["scl_inter"] != 0.0:
        data = data * h["scl_slope"] + h["scl_inter"]
    return h, data


def write(path, data, affine, qform_code=1, sform_code=2, descrip="", intent_code=0,
          intent_name="", intent_p=(0.0, 0.0, 0.0)):
    """affine: 4x4 voxel -> RAS world, must be rotation*diag(spacing) + offset with
    det(rotation) = +1.  The quaternion is computed, the qform rebuilt from the stored
    float32 quaternion, and that rebuilt matrix written as sform (so they agree to
    float32 rounding)."""
    data = np.asarray(data, dtype=np.float32)
    A = np.asarray(affine, float)
    sp = np.linalg.norm(A[:3, :3], axis=0)
    R = A[:3, :3] / sp
    if np.linalg.det(R) < 0:
        raise ValueError("left-handed direction: not supported by this tiny writer")
    b, c, d = (float(np.float32(v)) for v in rot_to_quatern(R))
    sp32 = [float(np.float32(v)) for v in sp]
    off32 = [float(np.float32(v)) for v in A[:3, 3]]
    Q = quatern_to_mat44(b, c, d, *off32, *sp32, 1.0)
    shape = list(data.shape)
    dim = [len(shape)] + shape + [1] * (7 - len(shape))
    pixdim = [1.0] + sp32 + [1.0] * 4
    hdr = bytearray(352)
    struct.pack_into("<i", hdr, 0, 348)
    hdr[38] = ord("r")
    struct.pack_into("<8h", hdr, 40, *dim)
    struct.pack_into("<3f", hdr, 56, *intent_p)
    struct.pack_into("<3h", hdr, 68, intent_code, 16, 32)
    struct.pack_into("<8f", hdr, 76, *pixdim)
    struct.pack_into("<3f", hdr, 108, 352.0, 1.0, 0.0)
    hdr[123] = 2 | 8  # mm, sec
    struct.pack_into("<2f", hdr, 124, float(data.max()), float(data.min()))
    hdr[148:148 + len(descrip[:79])] = descrip[:79].encode()
    struct.pack_into("<2h", hdr, 252, qform_code, sform_code)
    struct.pack_into("<3f", hdr, 256, b, c, d)
    struct.pack_into("<3f", hdr, 268, *off32)
    struct.pack_into("<12f", hdr, 280, *Q[:3, :].ravel())
    hdr[328:328 + len(intent_name[:15])] = intent_name[:15].encode()
    hdr[344:348] = b"n+1\0"
    with gzip.GzipFile(path, "wb", mtime=0) as f:  # mtime=0: byte-reproducible
        f.write(bytes(hdr))
        f.write(data.astype("<f4").tobytes(order="F"))
    return Q


def header_text(h):
    ip1 = h["intent_p1"]
    kind = ""
    if h["intent_name"] == "NREG_TRANS" and 0 <= int(round(ip1)) < len(NREG_TRANS_TYPE):
        kind = " (" + NREG_TRANS_TYPE[int(round(ip1))] + ")"
    lines = [
        "dim        = %s" % h["dim"],
        "pixdim     = %s" % ["%g" % v for v in h["pixdim"]],
        "datatype   = %d (bitpix %d)" % (h["datatype"], h["bitpix"]),
        "intent     = code %d %s, name '%s', p1 %g%s, p2 %g, p3 %g" % (
            h["intent_code"], INTENT_NAMES.get(h["intent_code"], ""), h["intent_name"],
            ip1, kind, h["intent_p2"], h["intent_p3"]),
        "scl        = slope %g inter %g; vox_offset %g; xyzt_units %d" % (
            h["scl_slope"], h["scl_inter"], h["vox_offset"], h["xyzt_units"]),
        "descrip    = '%s'" % h["descrip"],
        "extensions = %s" % [(e, len(b)) for e, b in h["extensions"]],
        "qform_code = %d, sform_code = %d, qfac = %g" % (
            h["qform_code"], h["sform_code"], -1.0 if h["pixdim"][0] < 0 else 1.0),
        "quatern    = b %.9g c %.9g d %.9g; qoffset %.9g %.9g %.9g" % (
            h["quatern_b"], h["quatern_c"], h["quatern_d"],
            h["qoffset_x"], h["qoffset_y"], h["qoffset_z"]),
        "qform (rebuilt from quaternion):",
    ]
    lines += ["  [%12.6f %12.6f %12.6f %12.6f]" % tuple(r) for r in h["qform"][:3]]
    lines.append("sform (srow_x/y/z):")
    lines += ["  [%12.6f %12.6f %12.6f %12.6f]" % tuple(r) for r in h["sform"][:3]]
    return "\n".join(lines)
