#!/usr/bin/env bash
# Builds this checkout and runs its suite on another Debian release, in a
# chroot made once in a cache folder:
#   scripts/matrix.sh trixie|forky [ctest arguments, e.g. -L unit]
# trixie is Debian 13 (VTK 9.3.0, ParaView 5.13.2), forky is Debian testing
# (VTK 9.6.2, ParaView 6.1.1). Inside, the README's own test command runs
# (scripts/test.sh: setup, build, ctest), so that each release's package
# names stay in scripts/setup.sh alone. As root (debootstrap, chroot, mount).
#
# The chroot lives in DEFORMCAST_MATRIX_CACHE (/var/cache/deformcast-matrix)
# /SUITE, the checkout is copied to its /src with modification times kept, so
# that a second run builds only what changed; DEFORMCAST_MATRIX_REMOVE=1
# removes it after the run (CI's fresh machines keep nothing). Only proc and
# a tmpfs on /dev/shm (Xvfb, MPI) are mounted in it, never the host's /dev,
# and both are unmounted on the way out, whatever happens (a signal too).
set -euo pipefail
cd "$(dirname "$0")/.."
suite=${1:-}
case "$suite" in
  trixie | forky) shift ;;
  *)
    echo "usage: scripts/matrix.sh trixie|forky [ctest arguments]" >&2
    exit 2
    ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "matrix: needs root (debootstrap, chroot, mount)" >&2; exit 2; }

cache=${DEFORMCAST_MATRIX_CACHE:-/var/cache/deformcast-matrix}
root="$cache/$suite"
started=$SECONDS
say() { echo "matrix($suite, $((SECONDS - started)) s): $*"; }

# The Debian mirror the host's apt already uses.
mirror=$({ grep -rhoE '^(deb|URIs:)[[:space:]]+https?://[^[:space:]]+/debian/?' \
  /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null || true; } | awk 'NR == 1 {print $2}')
mirror=${mirror:-http://deb.debian.org/debian}

# A chroot whose removal was cut short keeps no marker (it goes first), and
# one without its apt is made again: a run must not start in half a root.
if [ ! -e "$root/.deformcast-ready" ] || [ ! -x "$root/usr/bin/apt-get" ] || [ ! -d "$root/etc/apt" ]; then
  if ! command -v debootstrap >/dev/null; then
    say "installing debootstrap"
    apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap >/dev/null
  fi
  # Debian 12's debootstrap has no forky script; sid's makes any later suite.
  script=/usr/share/debootstrap/scripts/$suite
  [ -e "$script" ] || script=/usr/share/debootstrap/scripts/sid
  say "debootstrap $suite from $mirror"
  rm -rf "$root.partial"
  mkdir -p "$cache"
  debootstrap --variant=minbase "$suite" "$root.partial" "$mirror" "$script" >"$cache/$suite.debootstrap.log" 2>&1 ||
    { tail -n 20 "$cache/$suite.debootstrap.log" >&2; exit 1; }
  # The mirror's Release files may be past their Valid-Until date.
  echo 'Acquire::Check-Valid-Until "false";' >"$root.partial/etc/apt/apt.conf.d/99deformcast-valid-until"
  # No fsync per package: a throwaway root installs several GB.
  echo force-unsafe-io >"$root.partial/etc/dpkg/dpkg.cfg.d/99deformcast-unsafe-io"
  echo "deb $mirror $suite main" >"$root.partial/etc/apt/sources.list"
  touch "$root.partial/.deformcast-ready"
  rm -rf "$root"
  mv "$root.partial" "$root"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"

unmount() {
  for mount_point in "$root/dev/shm" "$root/proc"; do
    if mountpoint -q "$mount_point"; then
      umount "$mount_point" || umount -l "$mount_point"
    fi
  done
  if [ "${DEFORMCAST_MATRIX_REMOVE:-0}" = 1 ]; then
    say "removing $root"
    rm -f "$root/.deformcast-ready"
    rm -rf --one-file-system "$root"
  fi
}
trap unmount EXIT
trap 'exit 143' TERM INT
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
mkdir -p "$root/dev/shm"
mountpoint -q "$root/dev/shm" || mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"

# The checkout's files (tracked, and untracked ones git does not ignore), as
# they are here, over the last run's, whose build/ stays.
say "copying the checkout to $root/src"
mkdir -p "$root/src"
find "$root/src" -mindepth 1 -maxdepth 1 ! -name 'build*' -exec rm -rf {} +
git ls-files -z --cached --others --exclude-standard |
  while IFS= read -r -d '' file; do if [ -e "$file" ]; then printf '%s\0' "$file"; fi; done |
  tar --null -T - -cf - | tar -xf - -C "$root/src"

say "scripts/test.sh $*"
status=0
# Without /sys, Open MPI's UCX transports report "UCX ERROR" on every rank
# (which the pvbatch tests take for a failure): MPI goes over its own
# shared-memory and TCP transports instead.
chroot "$root" /usr/bin/env -i HOME=/root TERM="${TERM:-dumb}" LANG=C.UTF-8 \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  DEBIAN_FRONTEND=noninteractive CI="${CI:-}" \
  OMPI_MCA_pml=ob1 OMPI_MCA_osc=^ucx OMPI_MCA_btl=^uct \
  bash -c 'cd /src && bash scripts/test.sh "$@"' test.sh "$@" || status=$?
say "done, status $status"
exit "$status"
