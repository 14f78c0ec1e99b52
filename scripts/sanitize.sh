#!/usr/bin/env bash
# Builds DeformCast with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/ and runs the test suite there (ctest arguments pass
# through). The builds outside this tree (label slow) are left out: they
# link the instrumented library into projects built without the flags.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DDEFORMCAST_SANITIZE=ON >/dev/null
cmake --build build-sanitize
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$(pwd)/Testing/sanitizer-leaks.supp:print_suppressions=0"
# Runs one selection, or says it is empty: extra arguments (-L unit) can leave
# one of the two passes below with nothing, and ctest alone would print
# "No tests were found" as if the suite had gone missing.
run() {
  if ! ctest --test-dir build-sanitize -N "$@" | grep -q 'Total Tests: [1-9]'; then
    echo "sanitize: no test matches $*: this pass is skipped"
    return 0
  fi
  xvfb-run -a -s "-screen 0 1024x768x24 -noreset" \
    ctest --test-dir build-sanitize --output-on-failure --timeout 1800 -j "$(nproc)" "$@"
}
# Without OpenGL: every error, leaks included.
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1" \
  run -L sanitized -LE 'slow|render|shader' "$@"
# With OpenGL: every error but leaks. VTK itself leaks two blocks (112 bytes)
# there, which a plain vtkOpenGLGPUVolumeRayCastMapper program without
# DeformCast leaks as well, and whose one-frame stacks name a different
# library from run to run, so no suppression can single them out.
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1" \
  run -L sanitized -L 'render|shader' -LE slow "$@"
