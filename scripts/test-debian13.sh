#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds vtkSSAO against Debian 13 (trixie)'s VTK 9.3 and runs the whole test suite there,
# headless, in a Debian 13 root made with debootstrap. Run as root on a Debian machine:
#
#   bash scripts/test-debian13.sh            # make (or reuse) the root, build, test
#   bash scripts/test-debian13.sh -R Corner  # the same, arguments go to ctest
#   bash scripts/test-debian13.sh prepare    # only make the root and install its packages
#
# The root lives in ${VTKSSAO_DEBIAN13_ROOT:-/var/tmp/vtkssao-debian13}, a folder this script
# owns: it is reused when present (delete it to start over). The project is bind-mounted
# read-only at /vtkssao inside it and built in /build there. Everything this script mounts is
# unmounted when it ends, however it ends. Debian's archive is reached through the mirror the
# host's own apt configuration uses.
set -euo pipefail

ROOT="${VTKSSAO_DEBIAN13_ROOT:-/var/tmp/vtkssao-debian13}"
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
STAGE="all"
if [ "${1:-}" = "prepare" ]; then
  STAGE="prepare"
  shift
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "error: run as root (debootstrap, mount and chroot need it)" >&2
  exit 1
fi
if ! command -v debootstrap > /dev/null; then
  echo "== installing debootstrap"
  DEBIAN_FRONTEND=noninteractive apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap > /dev/null
fi

# the host's Debian mirror, from its apt sources
mirror=$(source "$SRC/scripts/common.sh" && vtkssao_debian_mirror)
if [ -z "$mirror" ]; then
  echo "error: no Debian mirror found in the host's apt sources" >&2
  exit 1
fi

mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[$i]}" 2> /dev/null || umount -l "${mounted[$i]}" 2> /dev/null || true
  done
}
trap cleanup EXIT
mount_in() { # mount_in <mount arguments...> <target>
  local target="${!#}"
  mkdir -p "$target"
  mount "$@"
  mounted+=("$target")
}

start=$(date +%s)
if [ ! -f "$ROOT/.vtkssao-debootstrap-done" ]; then
  echo "== debootstrap Debian 13 (minbase) into $ROOT"
  rm -rf "$ROOT"
  mkdir -p "$ROOT"
  debootstrap --variant=minbase trixie "$ROOT" "$mirror" > "$ROOT.debootstrap.log" 2>&1 ||
    { tail -20 "$ROOT.debootstrap.log"; exit 1; }
  touch "$ROOT/.vtkssao-debootstrap-done"
else
  echo "== reusing the Debian 13 root $ROOT"
fi
cp /etc/resolv.conf "$ROOT/etc/resolv.conf"

# /proc is needed by VTK's Java post-install step, /dev and /dev/pts by Xvfb and apt
mount_in -t proc proc "$ROOT/proc"
mount_in --bind /dev "$ROOT/dev"
mount_in --bind /dev/pts "$ROOT/dev/pts"
mount_in -t tmpfs tmpfs "$ROOT/tmp"
mount_in --bind "$SRC" "$ROOT/vtkssao"
mount -o remount,ro,bind "$ROOT/vtkssao"

in_root() {
  chroot "$ROOT" /usr/bin/env -i HOME=/root LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    VTKSSAO_BUILD=/build "$@"
}

echo "== packages in the root (the project's own list, scripts/common.sh)"
in_root bash -c 'source /vtkssao/scripts/common.sh && vtkssao_install'
in_root bash -c 'dpkg-query -W -f "   \${Package} \${Version}\n" libvtk9-dev cmake g++ libgl1-mesa-dri'
if [ "$STAGE" = "prepare" ]; then
  echo "== root ready after $(( $(date +%s) - start )) s"
  exit 0
fi

echo "== build and test against VTK 9.3"
status=0
in_root bash /vtkssao/scripts/run-tests.sh "$@" || status=$?
echo "== Debian 13 run finished after $(( $(date +%s) - start )) s with status $status"
exit $status
