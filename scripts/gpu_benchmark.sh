#!/usr/bin/env bash
# DeformCast on a real GPU: frames per
# second at 1024 x 1024 for the brain scene (Colin27 and its synthetic
# registration field), BenchmarkRendering's default rows beside plain VTK
# volume rendering of the same volume (the growth storages: half texture,
# the lit focus's RGBA texture with its gradient, live central differences;
# the contours through the scalar gradient texture; all modes) with
# the frame-cost targets, the time from a change of h, sigma or the context
# range to the next frame (BenchmarkScaleChange, the scalar gradient's
# rebuild included), and an elastix chain drawn exactly against its dense
# field (BenchmarkExactTransform: the B-spline's Jacobian in the shader, 64
# node reads or 24 filtered ones, whose 8-bit filtering weights a GPU shows)
# where the bundle holds the brain example's chain. All together take a few
# minutes of device time.
#
# Two steps, because the GPU machine may have nothing installed:
#   scripts/gpu_benchmark.sh pack [DIR]   here, after scripts/build.sh: copies
#       the benchmarks, the libraries they load (ldd's closure, without the
#       OpenGL/EGL/GLX driver libraries, which must be the GPU's own), the
#       shaders and the brain into DIR (default build/gpu-bundle), with this
#       script; with the brain example's output (Examples/brain/brain.sh,
#       out/brain or DEFORMCAST_BRAIN_CHAIN), its fixed image and chain.
#   DIR/gpu_benchmark.sh run [--size N] [--frames N] [--allow-software]
#       there: checks that OpenGL is the NVIDIA driver (not llvmpipe) and
#       runs both benchmarks, printing their tables and frames per second.
# Where the machine has VTK 9.1 and a compiler, `build` configures and
# builds DeformCast in build-gpu first, then runs from there.
#
# VTK's window needs GLX: an X server on the GPU (DISPLAY set). Debian's
# VTK is built for X; a headless machine needs a VTK built with EGL
# (VTK_OPENGL_HAS_EGL) and `build` against it (VTK_DIR=...).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
command="${1:-run}"
shift || true

size=1024
frames=36
allow_software=0
parse_run_options() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --size) size="$2"; shift 2 ;;
      --frames) frames="$2"; shift 2 ;;
      --allow-software) allow_software=1; shift ;;
      *) echo "gpu_benchmark.sh: unknown option $1" >&2; exit 2 ;;
    esac
  done
}

# The bundle's own libraries first; the GPU driver's OpenGL from the system.
run_benchmarks() {
  local bin="$1" brain="$2"
  export LD_LIBRARY_PATH="$bin/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total \
    --format=csv,noheader || echo "no nvidia-smi: not an NVIDIA machine?"
  if [ -z "${DISPLAY:-}" ]; then
    echo "note: DISPLAY is not set; a GLX build of VTK needs an X server on the GPU" >&2
  fi
  local log
  log="$(mktemp)"
  "$bin/BenchmarkRendering" --scenes brain --brain "$brain" --size "$size" --frames "$frames" \
    --plot "${OUT:-.}/gpu-benchmark-rendering.png" | tee "$log"
  if grep -qi "llvmpipe\|softpipe\|swrast" "$log" && [ "$allow_software" = 0 ]; then
    echo "gpu_benchmark.sh: OpenGL is Mesa's software renderer, not the GPU; numbers above are" \
      "not the GPU's (pass --allow-software to run anyway)" >&2
    exit 3
  fi
  echo
  echo "frames per second at ${size} x ${size} (brain):"
  awk '/^== brain/ { on = 1; next } on && /^-- / { on = 0 }
       on && $0 ~ /[0-9]+\.[0-9]+ +[0-9]+\.[0-9]+ +[0-9]+\.[0-9]+ +[0-9]+\.[0-9]+$/ {
         n = NF; name = $1; for (i = 2; i <= n - 4; ++i) name = name " " $i;
         if (!seen) { printf "%-40s %8.1f fps\n", "plain VTK, unshaded", 1000 / $(n - 2); seen = 1 }
         printf "%-40s %8.1f fps\n", name, 1000 / $(n - 3) }' "$log"
  echo "(the paper: 10 fps on a GeForce GTX 280)"
  echo
  "$bin/BenchmarkScaleChange" --size "$size" --brain "$brain"
  rm -f "$log"
  local chain="$3"
  if [ -f "$chain/elastix/TransformParameters.0.txt" ]; then
    echo
    "$bin/BenchmarkExactTransform" "$chain" --size "$size" --frames "$frames" \
      --plot "${OUT:-.}/gpu-benchmark-exact.png"
  else
    echo "no elastix chain in $chain: the exact transform's rows are not run"
  fi
}

case "$command" in
  pack)
    root="$(cd "$here/.." && pwd)"
    bundle="${1:-$root/build/gpu-bundle}"
    mkdir -p "$bundle/bin" "$bundle/lib"
    for program in BenchmarkRendering BenchmarkScaleChange BenchmarkExactTransform; do
      cp "$root/build/bin/$program" "$bundle/bin/"
      ldd "$root/build/bin/$program" | awk '/=> \// { print $3 }' | while read -r library; do
        case "$(basename "$library")" in
          libGL.so*|libGLX*|libEGL*|libGLdispatch*|libOpenGL*|libnvidia*|libcuda*|libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|ld-linux*) ;;
          *) cp -n "$library" "$bundle/lib/" ;;
        esac
      done
    done
    cp /usr/share/mricron/templates/ch2.nii.gz "$bundle/"
    chain="${DEFORMCAST_BRAIN_CHAIN:-$root/out/brain}"
    if [ -f "$chain/elastix/TransformParameters.0.txt" ]; then
      mkdir -p "$bundle/brain-chain/elastix"
      cp "$chain/fixed.mha" "$bundle/brain-chain/"
      cp "$chain/elastix/TransformParameters.0.txt" "$bundle/brain-chain/elastix/"
    fi
    cp "$here/gpu_benchmark.sh" "$bundle/"
    echo "bundle: $bundle ($(du -sh "$bundle" | cut -f1)); run there: $bundle/gpu_benchmark.sh run"
    ;;
  run)
    parse_run_options "$@"
    if [ -x "$here/bin/BenchmarkRendering" ]; then
      run_benchmarks "$here/bin" "$here/ch2.nii.gz" "$here/brain-chain"
    else
      run_benchmarks "$here/../build/bin" /usr/share/mricron/templates/ch2.nii.gz \
        "${DEFORMCAST_BRAIN_CHAIN:-$here/../out/brain}"
    fi
    ;;
  build)
    parse_run_options "$@"
    root="$(cd "$here/.." && pwd)"
    cmake -S "$root" -B "$root/build-gpu" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON \
      ${VTK_DIR:+-DVTK_DIR="$VTK_DIR"} >/dev/null
    cmake --build "$root/build-gpu" -j "$(nproc)" --target BenchmarkRendering BenchmarkScaleChange \
      BenchmarkExactTransform
    run_benchmarks "$root/build-gpu/bin" /usr/share/mricron/templates/ch2.nii.gz \
      "${DEFORMCAST_BRAIN_CHAIN:-$root/out/brain}"
    ;;
  *)
    echo "usage: gpu_benchmark.sh pack [DIR] | run [--size N] [--frames N] [--allow-software]" \
      "| build [...]" >&2
    exit 2
    ;;
esac
