#!/usr/bin/env bash
# Sets up, builds, and renders the default scene to a PNG.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
xvfb-run -a -s "-screen 0 1024x768x24" build/bin/deformcast render -o out/default.png
echo "default scene: $(pwd)/out/default.png"
