#!/bin/sh
# make-ants-data.sh - regenerate the ANTs test data in this folder.
#
# Made with ANTs 2.6.5 (Debian forky package ants 2.6.5+dfsg-1; antsRegistration
# --version: "ANTs Version: 2.6.5.dev1-gGIT-NOTFOUND").  Steps: make-phantom.py writes
# fixed/moving.nii.gz; antsRegistration (Affine then SyN, seed 1, one thread) runs twice,
# once writing reg_0GenericAffine.mat + reg_1Warp/InverseWarp.nii.gz, once writing
# reg_Composite.h5; antsApplyTransforms writes the reference displacement fields on the
# fixed grid (double precision, stored as float by ConvertImage);
# CreateJacobianDeterminantImage writes det(J) (doLogJacobian=0, useGeometric=0).
#
# Usage:  sudo ./make-ants-data.sh            on a Debian 12 host: creates (or reuses) a
#                                             Debian forky chroot in $CHROOT (default
#                                             /work/chroots/forky), runs there, copies
#                                             the results back next to this script.
#         ./make-ants-data.sh --inside DIR    on a system that has ANTs 2.6.5 and
#                                             python3-numpy (e.g. Debian forky): run in DIR.
set -eu

HERE=$(cd "$(dirname "$0")" && pwd)
OUTPUTS="fixed.nii.gz moving.nii.gz phantom-truth.txt
 reg_0GenericAffine.mat reg_1Warp.nii.gz reg_1InverseWarp.nii.gz reg_Composite.h5
 composed_field.nii.gz warp_only_field.nii.gz affine_only_field.nii.gz
 inverse_affine_field.nii.gz composite_field.nii.gz
 composed_jacobian.nii.gz warp_only_jacobian.nii.gz ants-info.txt"

if [ "${1:-}" != "--inside" ]; then
  CHROOT=${CHROOT:-/work/chroots/forky}
  MIRROR=${MIRROR:-http://deb.debian.org/debian}
  if [ ! -x "$CHROOT/usr/bin/apt-get" ]; then
    command -v debootstrap >/dev/null || apt-get install -y debootstrap
    # Debian 12's debootstrap has no "forky" script; forky bootstraps like sid.
    debootstrap --variant=minbase forky "$CHROOT" "$MIRROR" /usr/share/debootstrap/scripts/sid
  fi
  echo 'Acquire::Check-Valid-Until "false";' > "$CHROOT/etc/apt/apt.conf.d/99no-check-valid-until"
  mount -t proc proc "$CHROOT/proc"
  mount -t tmpfs tmpfs "$CHROOT/dev/shm"
  trap 'umount "$CHROOT/dev/shm"; umount "$CHROOT/proc"' EXIT
  if [ ! -x "$CHROOT/usr/lib/ants/antsRegistration" ]; then
    chroot "$CHROOT" apt-get update
    DEBIAN_FRONTEND=noninteractive chroot "$CHROOT" \
      apt-get install -y --no-install-recommends ants python3-numpy
  fi
  rm -rf "$CHROOT/root/ants-data"
  mkdir -p "$CHROOT/root/ants-data"
  cp "$HERE/make-ants-data.sh" "$HERE/make-phantom.py" "$CHROOT/root/ants-data/"
  chroot "$CHROOT" sh /root/ants-data/make-ants-data.sh --inside /root/ants-data
  for f in $OUTPUTS; do cp "$CHROOT/root/ants-data/$f" "$HERE/"; done
  exit 0
fi

# ---------------------------------------------------------------- inside forky
cd "${2:-.}"
PATH=/usr/lib/ants:$PATH            # Debian keeps most ANTs tools in /usr/lib/ants
export ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS=1
SCRIPTDIR=$(cd "$(dirname "$0")" && pwd)

python3 "$SCRIPTDIR/make-phantom.py" .

reg() {  # $1 = value of --write-composite-transform
  antsRegistration --dimensionality 3 --float 0 --random-seed 1 --verbose 0 \
    --output '[reg_,reg_Warped.nii.gz,reg_InverseWarped.nii.gz]' \
    --interpolation Linear --use-histogram-matching 0 \
    --collapse-output-transforms 1 --write-composite-transform "$1" \
    --initial-moving-transform '[fixed.nii.gz,moving.nii.gz,1]' \
    --transform 'Affine[0.1]' \
    --metric 'MeanSquares[fixed.nii.gz,moving.nii.gz,1,32,None]' \
    --convergence '[100x50,1e-6,10]' --shrink-factors 2x1 --smoothing-sigmas 1x0vox \
    --transform 'SyN[0.2,3,0]' \
    --metric 'MeanSquares[fixed.nii.gz,moving.nii.gz,1,32,None]' \
    --convergence '[50x20,1e-6,10]' --shrink-factors 2x1 --smoothing-sigmas 1x0vox
}
reg 0       # reg_0GenericAffine.mat, reg_1Warp.nii.gz, reg_1InverseWarp.nii.gz
reg 1       # reg_Composite.h5, reg_InverseComposite.h5

field() {  # $1 = output, rest = transforms: displacement field on the fixed grid,
           # composed in double precision, then stored as a float vector image
  out=$1; shift
  antsApplyTransforms -d 3 --float 0 -r fixed.nii.gz -o "[double_$out,1]" "$@"
  ConvertImage 3 "double_$out" "$out" 12 && rm "double_$out"
}
field composed_field.nii.gz       -t reg_1Warp.nii.gz -t reg_0GenericAffine.mat
field warp_only_field.nii.gz      -t reg_1Warp.nii.gz
field affine_only_field.nii.gz    -t reg_0GenericAffine.mat
field inverse_affine_field.nii.gz -t '[reg_0GenericAffine.mat,1]'
field composite_field.nii.gz      -t reg_Composite.h5

# args: dim field output doLogJacobian=0 useGeometric=0  -> plain det(J)
CreateJacobianDeterminantImage 3 composed_field.nii.gz composed_jacobian.nii.gz 0 0
CreateJacobianDeterminantImage 3 warp_only_field.nii.gz warp_only_jacobian.nii.gz 0 0

ConvertTransformFile 3 reg_0GenericAffine.mat reg_0GenericAffine.txt

{
  antsRegistration --version
  echo
  for f in fixed.nii.gz moving.nii.gz reg_1Warp.nii.gz composed_field.nii.gz composed_jacobian.nii.gz; do
    echo "== PrintHeader $f"; PrintHeader "$f"; echo
  done
  echo "== ConvertTransformFile 3 reg_0GenericAffine.mat"; cat reg_0GenericAffine.txt; echo
  python3 - <<'EOF'
import gzip, struct, numpy as np
def nii(path):
    b = gzip.open(path).read()
    dim = struct.unpack_from("<8h", b, 40)
    intent, dt = struct.unpack_from("<hh", b, 68)      # intent_code, datatype
    off = int(struct.unpack_from("<f", b, 108)[0])
    typ = {16: "<f4", 64: "<f8"}[dt]
    n = int(np.prod([d for d in dim[1:dim[0] + 1]]))
    return np.frombuffer(b, typ, n, off), dim, intent, dt
for f in ("fixed.nii.gz", "reg_1Warp.nii.gz", "composed_field.nii.gz", "composed_jacobian.nii.gz"):
    _, dim, intent, dt = nii(f)
    print("%-26s nifti dim %s intent_code %d datatype %d" % (f, dim, intent, dt))
for f in ("composed_jacobian.nii.gz", "warp_only_jacobian.nii.gz"):
    v = nii(f)[0]
    print("%-26s mean %.6f min %.6f max %.6f" % (f, v.mean(), v.min(), v.max()))
for f in ("warp_only_field.nii.gz", "composed_field.nii.gz"):
    u = nii(f)[0].reshape(3, -1)                  # NIfTI vector: component slowest
    print("%-26s max |u| %.4f mm" % (f, np.sqrt((u * u).sum(0)).max()))
a, b = nii("composed_field.nii.gz")[0], nii("composite_field.nii.gz")[0]
print("max |composed_field - composite_field| = %.3g" % np.abs(a - b).max())
p = [l for l in open("reg_0GenericAffine.txt") if l.startswith("Parameters:")][0]
m = np.array(p.split()[1:10], float).reshape(3, 3)
print("affine matrix determinant %.6f" % np.linalg.det(m))
EOF
} > ants-info.txt
cat ants-info.txt
