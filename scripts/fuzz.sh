#!/usr/bin/env bash
# Fuzzes the MetaImage and NIfTI readers and the transform files' parsers
# (elastix .txt, ITK .tfm, .h5, MATLAB .mat) with libFuzzer (clang, with
# AddressSanitizer and UBSan) for a bounded time: SECONDS per format
# (default 120). Builds in build-fuzz/; starts from the committed corpus in
# Testing/Fuzz/corpus/FORMAT and grows a working copy in build-fuzz/corpus/
# (the committed corpus stays small). Crashes land in build-fuzz/crashes/;
# the exit status is nonzero when there is one. HDF5 1.10's own crashes,
# hangs and unbounded allocations on damaged files (in libhdf5, which
# DeformCast cannot fix) would end the h5 run at the first: it goes on past
# them, and each of its artifacts is reproduced to tell libhdf5's from ours
# (by the first frame of its report in either); only ours count.
# libhdf5's allocations of what a damaged file's sizes say fail there as
# malloc fails outside ASan, which HDF5 reports as an error.
#   bash scripts/fuzz.sh [SECONDS [FORMAT...]]   (FORMAT: mha nii txt tfm h5 mat)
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
[ $# -gt 1 ] && formats=("${@:2}")
cmake --build build-fuzz --target "${formats[@]/#/deformcast-fuzz-}"
mkdir -p build-fuzz/crashes
# Leaks are not findings here: VTK keeps readers' singletons to the end.
asan="detect_leaks=0:abort_on_error=1"
export ASAN_OPTIONS="$asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export DEFORMCAST_FUZZ_DIR="${TMPDIR:-/tmp}"
limits=(-timeout=10 -rss_limit_mb=2048)
# The first frame of the report an artifact gives that is libhdf5's or
# DeformCast's (not the sanitizers', libFuzzer's or the C and C++ runtimes').
first_frame() {
  build-fuzz/bin/deformcast-fuzz-$1 "${limits[@]}" "$2" 2>&1 | grep -E '^ +#[0-9]+ 0x' |
    grep -E 'libhdf5|libDeformCast|/Module/|/Testing/Fuzz/' | head -1 || true
}
status=0
for format in "${formats[@]}"; do
  mkdir -p "build-fuzz/corpus/$format"
  echo "fuzz: $format for $seconds s"
  # An HDF5 file's smallest layout takes a few KiB.
  max_len=4096
  mode=()
  if [ "$format" = h5 ]; then
    max_len=16384
    mode=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
    export ASAN_OPTIONS="$asan:allocator_may_return_null=1"
  fi
  touch build-fuzz/crashes/.start
  if ! build-fuzz/bin/deformcast-fuzz-$format -max_total_time="$seconds" -max_len="$max_len" \
    "${limits[@]}" "${mode[@]}" -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crashes/$format-" \
    "build-fuzz/corpus/$format" "Testing/Fuzz/corpus/$format" >"build-fuzz/$format.log" 2>&1; then
    # h5's ignored findings leave their status; its artifacts say what it found.
    [ "$format" = h5 ] || status=1
  fi
  if [ "$format" = h5 ]; then
    grep -E "^#[0-9]+: cov|^INFO: fuzzed for|^INFO: exiting" "build-fuzz/$format.log" | tail -3 || true
    for artifact in $(find build-fuzz/crashes -name "h5-*" -newer build-fuzz/crashes/.start); do
      frame=$(first_frame h5 "$artifact")
      if [ -z "$frame" ]; then
        echo "fuzz: does not recur alone: $artifact"
      elif [[ "$frame" == *libhdf5* ]]; then
        frame="${frame#*0x* }"
        echo "fuzz: libhdf5's own: $artifact: ${frame%% (BuildId*}"
      else
        frame="${frame#*0x* }"
        echo "fuzz: ours: $artifact: ${frame%% (BuildId*}"
        status=1
      fi
    done
    export ASAN_OPTIONS="$asan"
  else
    grep -E "^#[0-9]+ *DONE|number_of_executed_units|peak_rss|ERROR|SUMMARY|Test unit written" \
      "build-fuzz/$format.log" || true
  fi
done
ls build-fuzz/crashes
exit $status
