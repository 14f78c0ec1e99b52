#!/bin/sh
# make-niftyreg-data.sh - regenerate the NiftyReg test data in this folder.
#
# Made with NiftyReg v2.0.0 (git tag v2.0.0, commit ee6a92d71263a4b1eb29b829fdeb3961d26d8a13,
# "NiftyReg version: 2.0.0" from its CMake), built on Debian 12 (g++ 12.2, cmake 3.25,
# ninja) as
#   cmake -S niftyreg -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DUSE_CUDA=OFF \
#         -DUSE_OPENCL=OFF -DUSE_OPENMP=ON -DCHECK_GPU=OFF -DBUILD_TESTING=OFF
#   ninja -C build          (USE_SSE defaults to ON; system zlib and libpng)
# and run from the build tree (not installed).  Every tool runs with -omp 1 so that the
# floating-point summation order, hence the output, is reproducible.
#
# Steps: make-phantom.py writes ref/flo/probe.nii.gz; reg_f3d registers flo to ref
# (-ln 2 -maxit 50 -sx 5: final control point spacing 5 mm on all axes, since a
# positive -sx is millimetres and a negative one voxels); reg_transform writes the dense
# displacement (-disp) and deformation (-def) fields NiftyReg computes from the grid on
# the reference lattice and on the oblique probe lattice; reg_jacobian writes det J
# (-jac) and the Jacobian matrices (-jacM, probe lattice only to keep the folder small);
# reg_aladin gives aff.txt, and reg_f3d -aff aff.txt gives cpp_aff.nii.gz and its
# displacement field (its det J is not kept: aff.txt is nearly rigid, so it adds nothing).
# res.nii.gz, res_aff.nii.gz and aladin_res.nii.gz are made but not kept.
# Then check-convention.py re-evaluates every field from the grids alone.
#
# Usage:  ./make-niftyreg-data.sh [NIFTYREG_BIN]
#         NIFTYREG_BIN: folder holding reg_f3d etc. (default: $NIFTYREG_BIN, else
#         /work/src/niftyreg-work/build/reg-apps).  Needs python3 with numpy.
set -eu

HERE=$(cd "$(dirname "$0")" && pwd)
BIN=${1:-${NIFTYREG_BIN:-/work/src/niftyreg-work/build/reg-apps}}
PY=${PYTHON:-}
if [ -z "$PY" ]; then   # first python3 that has numpy
  for p in python3 /usr/bin/python3; do
    if "$p" -c "import numpy" 2>/dev/null; then PY=$p; break; fi
  done
fi
[ -n "$PY" ] || { echo "needs python3 with numpy (set PYTHON)" >&2; exit 1; }
W=$(mktemp -d "${TMPDIR:-/tmp}/niftyreg-data.XXXXXX")
trap 'rm -rf "$W"' EXIT

for t in reg_f3d reg_aladin reg_transform reg_jacobian; do
  [ -x "$BIN/$t" ] || { echo "no $BIN/$t" >&2; exit 1; }
done

cd "$W"
cp "$HERE/nii.py" "$HERE/make-phantom.py" "$HERE/check-convention.py" .
"$PY" make-phantom.py . > /dev/null

run() { echo "+ $*" >> commands.log; "$@" > last.log 2>&1 || { cat last.log >&2; exit 1; }; }

# 1. Free-form registration without affine initialisation
run "$BIN/reg_f3d" -ref ref.nii.gz -flo flo.nii.gz -cpp cpp.nii.gz -res res.nii.gz \
    -ln 2 -maxit 50 -sx 5 -omp 1
run "$BIN/reg_transform" -ref ref.nii.gz -disp cpp.nii.gz disp.nii.gz -omp 1
run "$BIN/reg_transform" -ref ref.nii.gz -def cpp.nii.gz def.nii.gz -omp 1
run "$BIN/reg_jacobian" -ref ref.nii.gz -trans cpp.nii.gz -jac jac.nii.gz -omp 1
run "$BIN/reg_transform" -ref probe.nii.gz -disp cpp.nii.gz probe_disp.nii.gz -omp 1
run "$BIN/reg_jacobian" -ref probe.nii.gz -trans cpp.nii.gz -jac probe_jac.nii.gz \
    -jacM probe_jacmat.nii.gz -omp 1

# 2. Affine (reg_aladin) then free-form registration initialised with it
run "$BIN/reg_aladin" -ref ref.nii.gz -flo flo.nii.gz -aff aff.txt -res aladin_res.nii.gz -omp 1
run "$BIN/reg_f3d" -ref ref.nii.gz -flo flo.nii.gz -aff aff.txt -cpp cpp_aff.nii.gz \
    -res res_aff.nii.gz -ln 2 -maxit 50 -sx 5 -omp 1
run "$BIN/reg_transform" -ref ref.nii.gz -disp cpp_aff.nii.gz disp_aff.nii.gz -omp 1

# 3. Record and check
{
  echo "# NiftyReg v2.0.0 (commit ee6a92d71263a4b1eb29b829fdeb3961d26d8a13), built from source"
  echo "# commands (run in a scratch folder by make-niftyreg-data.sh):"
  sed 's|^+ .*/\(reg_[a-z0-9]*\)|+ \1|' commands.log
  echo
  echo "# aff.txt (reg_aladin: maps reference world (RAS mm) to floating world)"
  cat aff.txt
  echo
  "$PY" -c '
import sys, nii
for f in sys.argv[1:]:
    h, d = nii.read(f)
    print("==== %s   shape %s" % (f, d.shape))
    print(nii.header_text(h))
' cpp.nii.gz disp.nii.gz def.nii.gz jac.nii.gz probe.nii.gz probe_disp.nii.gz \
    probe_jacmat.nii.gz cpp_aff.nii.gz
} > niftyreg-info.txt

OUTPUTS="ref.nii.gz flo.nii.gz probe.nii.gz phantom-truth.txt cpp.nii.gz disp.nii.gz
 def.nii.gz jac.nii.gz probe_disp.nii.gz probe_jac.nii.gz probe_jacmat.nii.gz aff.txt
 cpp_aff.nii.gz disp_aff.nii.gz niftyreg-info.txt"
"$PY" check-convention.py . > check-convention.txt
for f in $OUTPUTS check-convention.txt; do cp "$f" "$HERE/"; done
echo "done: $(cd "$HERE" && du -ch $OUTPUTS check-convention.txt | tail -1)"
