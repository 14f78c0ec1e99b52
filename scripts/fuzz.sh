#!/usr/bin/env bash
# Fuzzes the MetaImage and NIfTI readers and the transform files' parsers
# (elastix .txt, ITK .tfm, .h5, MATLAB .mat) with libFuzzer (clang, with
# AddressSanitizer and UBSan) for a bounded time: SECONDS per format
# (default 120). Builds in build-fuzz/; starts from the committed corpus in
# Testing/Fuzz/corpus/FORMAT and grows a working copy in build-fuzz/corpus/
# (the committed corpus stays small). Crashes land in build-fuzz/crashes/;
# the exit status is nonzero when there is one.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-120}"
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz: needs clang and libFuzzer: apt-get install clang libclang-rt-14-dev" >&2
  exit 2
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DDEFORMCAST_FUZZ=ON >/dev/null
formats=(mha nii txt tfm h5 mat)
cmake --build build-fuzz --target "${formats[@]/#/deformcast-fuzz-}"
mkdir -p build-fuzz/crashes
# Leaks are not findings here: VTK keeps readers' singletons to the end.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export DEFORMCAST_FUZZ_DIR="${TMPDIR:-/tmp}"
status=0
for format in "${formats[@]}"; do
  mkdir -p "build-fuzz/corpus/$format"
  echo "fuzz: $format for $seconds s"
  # An HDF5 file's smallest layout takes a few KiB.
  max_len=4096
  [ "$format" = h5 ] && max_len=16384
  if ! build-fuzz/bin/deformcast-fuzz-$format -max_total_time="$seconds" -max_len="$max_len" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crashes/$format-" \
    "build-fuzz/corpus/$format" "Testing/Fuzz/corpus/$format" >"build-fuzz/$format.log" 2>&1; then
    status=1
  fi
  grep -E "^#[0-9]+ *DONE|number_of_executed_units|peak_rss|ERROR|SUMMARY|Test unit written" \
    "build-fuzz/$format.log" || true
done
ls build-fuzz/crashes
exit $status
