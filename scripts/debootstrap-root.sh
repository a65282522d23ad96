# SPDX-License-Identifier: BSD-3-Clause
# Sourced by test-debian13.sh and test-paraview.sh: a Debian root of their own, made with
# debootstrap (minbase) from the mirror the host's apt configuration uses, reused when present,
# with the project bind-mounted read-only at /vtkssao. Everything mounted is unmounted when the
# script ends, however it ends. Root only.

VTKSSAO_ROOT_MOUNTED=()

vtkssao_root_cleanup() {
  local i
  for ((i = ${#VTKSSAO_ROOT_MOUNTED[@]} - 1; i >= 0; i--)); do
    umount "${VTKSSAO_ROOT_MOUNTED[$i]}" 2> /dev/null ||
      umount -l "${VTKSSAO_ROOT_MOUNTED[$i]}" 2> /dev/null || true
  done
}

vtkssao_root_mount() { # vtkssao_root_mount <mount arguments...> <target>
  local target="${!#}"
  mkdir -p "$target"
  mount "$@"
  VTKSSAO_ROOT_MOUNTED+=("$target")
}

# vtkssao_root_prepare <suite> <root folder> <project folder>: makes the root unless it is
# there, then mounts /proc, /dev, /dev/pts, a /tmp of its own and the project.
vtkssao_root_prepare() {
  local suite="$1" root="$2" src="$3"
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: run as root (debootstrap, mount and chroot need it)" >&2
    exit 1
  fi
  if ! command -v debootstrap > /dev/null; then
    echo "== installing debootstrap"
    DEBIAN_FRONTEND=noninteractive apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap > /dev/null
  fi
  local mirror
  mirror=$(source "$src/scripts/common.sh" && vtkssao_debian_mirror)
  if [ -z "$mirror" ]; then
    echo "error: no Debian mirror found in the host's apt sources" >&2
    exit 1
  fi
  if [ ! -f "$root/.vtkssao-debootstrap-done" ]; then
    echo "== debootstrap Debian $suite (minbase) into $root"
    rm -rf "$root"
    mkdir -p "$root"
    debootstrap --variant=minbase "$suite" "$root" "$mirror" > "$root.debootstrap.log" 2>&1 ||
      { tail -20 "$root.debootstrap.log"; exit 1; }
    touch "$root/.vtkssao-debootstrap-done"
  else
    echo "== reusing the Debian $suite root $root"
  fi
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  trap vtkssao_root_cleanup EXIT
  # /proc is needed by VTK's Java post-install step and MPI, /dev and /dev/pts by Xvfb and apt
  vtkssao_root_mount -t proc proc "$root/proc"
  vtkssao_root_mount --bind /dev "$root/dev"
  vtkssao_root_mount --bind /dev/pts "$root/dev/pts"
  vtkssao_root_mount -t tmpfs tmpfs "$root/tmp"
  vtkssao_root_mount --bind "$src" "$root/vtkssao"
  mount -o remount,ro,bind "$root/vtkssao"
}

# vtkssao_root_begin <suite> <root folder> <project folder> [prepare] [arguments...]: the
# start of a script that runs in a root: a first argument "prepare" sets VTKSSAO_ROOT_STAGE to
# prepare (else all), the other arguments go to VTKSSAO_ROOT_ARGS; then the root is made (or
# reused) and mounted, and VTKSSAO_ROOT_START holds the start time.
vtkssao_root_begin() {
  local suite="$1" root="$2" src="$3"
  shift 3
  VTKSSAO_ROOT_STAGE="all"
  if [ "${1:-}" = "prepare" ]; then
    VTKSSAO_ROOT_STAGE="prepare"
    shift
  fi
  VTKSSAO_ROOT_ARGS=("$@")
  VTKSSAO_ROOT_START=$(date +%s)
  vtkssao_root_prepare "$suite" "$root" "$src"
}

# vtkssao_in_root <root folder> <command...>: runs a command in the root, with a clean
# environment (HOME=/root, the build folder /build).
vtkssao_in_root() {
  local root="$1"
  shift
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    VTKSSAO_BUILD=/build "$@"
}
