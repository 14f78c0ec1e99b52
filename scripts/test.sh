#!/usr/bin/env bash
# Sets up, builds, and runs the whole test suite (pass ctest arguments, e.g.
# -L unit, to run one group). ctest runs under Xvfb: where VTK renders
# through X alone (Debian 12 and 13) every render test needs it, where VTK
# has EGL (forky) the tests run without a display but those labelled x11
# (Testing/CMakeLists.txt). Xvfb runs with -noreset: an X server resets when
# its last client leaves and refuses connections meanwhile, which a test
# starting as another ends ran into.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
xvfb-run -a -s "-screen 0 1024x768x24 -noreset" \
  ctest --test-dir build --output-on-failure --timeout 1200 -j "$(nproc)" "$@"
