#!/usr/bin/env bash
# Regenerates the README's gallery: each image made by deformcast with the
# command beside it in the README (the commands here are those). The brain
# needs Examples/brain/brain.sh's output first (pass its folder as BRAIN).
#
#   Examples/gallery/make-gallery.sh [BIN_DIR] [BRAIN_DIR]
#
# BIN_DIR defaults to build/bin, BRAIN_DIR to out/brain. Run it under
# xvfb-run -a on a machine without a display.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="$(cd "${1:-$root/build/bin}" && pwd)"
brain="${2:-$root/out/brain}"
render() { "$bin/deformcast" render --size 240,240 "$@"; }

cd "$here"
render --preset fig2 --focus magnitude -o fig2a-magnitude.png
render --preset fig2 --legend -o fig2b-growth.png
render --preset knee --context-weight 0 -o fig3a-focus.png
render --preset knee --focus-weight 0 -o fig3b-contours.png
render --preset knee --smear-length 3 -o fig3c-smear.png
render --preset knee --overlay 3 --legend -o fig4-knee.png
render --preset fig6 --stripes --stripe-width 4 --threshold-full 0.15 --opacity 1 -o fig6-stripes.png
render --preset fig6 --stripes --stripe-width 4 --stripe-color angle --threshold-full 0.15 --opacity 1 \
  --lighting --light-azimuth 20 --light-elevation 20 -o fig6-angle-lit.png
# Folds central differences cannot see: fig. 2's field with a checkerboard.
scratch=$(mktemp -d)
"$bin/deformcast" synth --preset fig2 -o "$scratch/fig2.vti" >/dev/null
/usr/bin/python3 checkerboard_field.py "$scratch/fig2.vti" "$scratch/checkerboard.vti"
render --field "$scratch/checkerboard.vti" --fold-criterion central -o checkerboard-central.png
render --field "$scratch/checkerboard.vti" --fold-criterion digital -o checkerboard-digital.png
rm -rf "$scratch"
if [ -f "$brain/transformix/deformationField.mhd" ]; then
  style=(--scalar "$brain/fixed.mha" --field "$brain/transformix/deformationField.mhd"
    --method gaussian --sigma 1 --threshold 0.14 --contour-opacity 0.5 --overlay 1.5
    --dynamic-interest 1.8,2.5 --view sagittal --azimuth -30 --elevation 15 --legend)
  render "${style[@]}" -o brain.png
  render "${style[@]}" --mask "$brain/brain-mask.mha" --zoom 1.6 -o brain-masked.png
  "$bin/deformcast" slice --scalar "$brain/fixed.mha" --field "$brain/transformix/deformationField.mhd" \
    --plane all --overlay growth --threshold 0.03 --grid 10 --fold-criterion digital --legend \
    --size 240,240 -o brain-slices.png
else
  echo "make-gallery.sh: no $brain/transformix/deformationField.mhd: run Examples/brain/brain.sh first" >&2
fi
