#!/usr/bin/env bash
# The brain example, paper fig. 7 from start to finish: Colin27 and a copy
# warped by a known field (WarpBrain), registered with elastix (B-spline,
# bspline.txt), the field written by transformix -def all and rendered over
# the brain by deformcast in the paper's integrated style: growth and
# shrinkage (focus) among the brain's contours (static context) and its
# contours deformed by the field (dynamic context).
#
#   Examples/brain/brain.sh [--spacing MM] [--out DIR] [--bin DIR] [--check]
#
#   --spacing MM  grid of the scans: 1 is Colin27's own (the paper's grid,
#                 elastix takes minutes), 2 averages it down (about half a
#                 minute); default 1
#   --out DIR     where everything goes (default out/brain)
#   --bin DIR     where deformcast, WarpBrain and CheckImages are (default
#                 build/bin)
#   --check       also check the result against the known field: growth of
#                 the right sign at every blob's centre (deformcast probe),
#                 and the rendered features where the truth's are
#
# Writes DIR/brain.png (everything the registration found, the background's
# growth and folds too), DIR/brain-masked.png (limited to the brain with
# --mask DIR/brain-mask.mha, from Colin27's skull-stripped ch2bet) and
# DIR/transformix/deformationField.mhd.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
spacing=1
out="$root/out/brain"
bin="$root/build/bin"
check=0
while [ $# -gt 0 ]; do
  case "$1" in
    --spacing) spacing="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --check) check=1; shift ;;
    *) echo "brain.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
brain=/usr/share/mricron/templates/ch2.nii.gz
extracted=/usr/share/mricron/templates/ch2bet.nii.gz  # skull-stripped: the brain mask
[ -f "$brain" ] || { echo "brain.sh: '$brain' is missing (apt-get install mricron-data)" >&2; exit 2; }
command -v elastix > /dev/null || { echo "brain.sh: elastix is missing (apt-get install elastix)" >&2; exit 2; }
mkdir -p "$out/elastix" "$out/transformix"

echo "brain.sh: warping Colin27 at $spacing mm"
"$bin/WarpBrain" "$brain" "$spacing" "$out" "$extracted"
echo "brain.sh: registering with elastix (B-spline)"
elastix -f "$out/fixed.mha" -m "$out/moving.mha" -p "$here/bspline.txt" -out "$out/elastix" \
  > "$out/elastix/stdout.txt"
echo "brain.sh: writing the field with transformix -def all"
transformix -def all -tp "$out/elastix/TransformParameters.0.txt" -out "$out/transformix" \
  > "$out/transformix/stdout.txt"
field="$out/transformix/deformationField.mhd"

# Integrated style: focus, contours, and the contours deformed to t1 = 1.5
# (the field exaggerated, so that millimetres show) where the head moves
# most. Gaussian derivatives of kernel radius 3 voxels (sigma 1), the
# paper's higher threshold (0.14).
style=(--scalar "$out/fixed.mha" --field "$field" --method gaussian --sigma 1 --threshold 0.14
  --contour-opacity 0.5 --overlay 1.5 --dynamic-interest 1.8,2.5 --view sagittal --azimuth -30
  --elevation 15 --legend --size 300,300)
"$bin/deformcast" render "${style[@]}" -o "$out/brain.png"
"$bin/deformcast" render "${style[@]}" --mask "$out/brain-mask.mha" --zoom 1.6 \
  -o "$out/brain-masked.png"

[ "$check" -eq 1 ] || exit 0
echo "brain.sh: checking against the known field"
failed=0
while read -r name x y z sign expected; do
  case "$name" in \#*) continue ;; esac
  found=$("$bin/deformcast" probe --field "$field" --point "$x,$y,$z" --method gaussian --sigma 1 |
    sed -n 's/^growth: //p')
  if awk -v g="$found" -v s="$sign" 'BEGIN { exit !(g * s > 0.05) }'; then
    verdict=ok
  else
    verdict=WRONG
    failed=1
  fi
  printf '%-12s at %6s %6s %6s  growth %9s  (truth %s)  %s\n' "$name" "$x" "$y" "$z" "$found" \
    "$expected" "$verdict"
done < "$out/blobs.txt"

# The features as rendered: the truth's field v rendered reversed (its
# growth is minus that of T = (id + v)^-1) and the registration's, both
# axial, focus only, in tissue (where Colin27 is at least 40 of its 254:
# scalp and brain, not the air); the registration's features must cover
# most of the truth's (at 2 mm: 77% of the growth, 56% of the shrinkage).
view=(--scalar "$out/fixed.mha" --no-contours --method gaussian --sigma 1 --threshold 0.09
  --mask-threshold 40 --view axial --parallel --size 200,200)
"$bin/deformcast" render "${view[@]}" --field "$out/truth.vti" --reverse -o "$out/truth-axial.png"
"$bin/deformcast" render "${view[@]}" --field "$field" -o "$out/found-axial.png"
for class in growth shrinkage; do
  "$bin/CheckImages" overlap "$out/truth-axial.png" "$out/found-axial.png" "$class" 0.4 || failed=1
done
[ "$failed" -eq 0 ] || { echo "brain.sh: the registration's field does not show the known blobs" >&2; exit 1; }
echo "brain.sh: every blob found with the right sign, and rendered where the truth is"
