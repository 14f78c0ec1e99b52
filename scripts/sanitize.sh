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
# Leaks are reported for this project's code only: Mesa's and X's own
# allocations live as long as the process (Testing/sanitizer-leaks.supp).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$(pwd)/Testing/sanitizer-leaks.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
xvfb-run -a -s "-screen 0 1024x768x24" \
  ctest --test-dir build-sanitize --output-on-failure --timeout 1800 -j "$(nproc)" -L sanitized \
  -LE slow "$@"
