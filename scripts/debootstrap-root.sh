# SPDX-License-Identifier: BSD-3-Clause
# Sourced by test-debian13.sh, test-debian14.sh and test-paraview.sh: a Debian root of their own,
# made with debootstrap (minbase) from the mirror the host's apt configuration uses, reused when
# present, with the project bind-mounted read-only at /vtkssao. Everything mounted is unmounted
# when the script ends, however it ends. Root only.
#
# Debian 12's debootstrap has no script for forky (Debian 14, testing): sid's serves it. The
# archive may be a snapshot whose testing Release file is past its Valid-Until date, so apt in
# such a root does not check that date.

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
    local script=()
    if [ ! -e "/usr/share/debootstrap/scripts/$suite" ]; then
      script=(/usr/share/debootstrap/scripts/sid)
    fi
    debootstrap --variant=minbase "$suite" "$root" "$mirror" "${script[@]}" \
      > "$root.debootstrap.log" 2>&1 || { tail -20 "$root.debootstrap.log"; exit 1; }
    # recommends are not needed by anything the project runs (and cost minutes to install)
    cat > "$root/etc/apt/apt.conf.d/90vtkssao" << 'EOF'
Acquire::Check-Valid-Until "false";
APT::Install-Recommends "false";
EOF
    touch "$root/.vtkssao-debootstrap-done"
  else
    echo "== reusing the Debian $suite root $root"
  fi
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  trap vtkssao_root_cleanup EXIT
  # /proc is needed by VTK's Java post-install step and MPI, /sys by Open MPI 5 (its UCX
  # transport prints errors on stdout without it), /dev and /dev/pts by Xvfb and apt
  vtkssao_root_mount -t proc proc "$root/proc"
  vtkssao_root_mount -t sysfs sysfs "$root/sys"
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

# vtkssao_root_tests <suite> <root folder> <project folder> <package lists> <suites> [prepare]
# [ctest arguments...]: the whole run of a test-debian*.sh script. Makes (or reuses) the root,
# installs the packages of the named lists of scripts/common.sh (space-separated array names),
# then runs each named suite in it: "vtk" (scripts/run-tests.sh, the project against the root's
# VTK, under Xvfb), "vtk-no-x" (the same with no X server: VTKSSAO_NO_X, scripts/common.sh),
# "paraview" (scripts/run-paraview-tests.sh, the plugin against the root's ParaView).
# With "prepare" it stops once the packages are in. Exits with the first failing suite's status
# after running them all.
vtkssao_root_tests() {
  local suite="$1" root="$2" src="$3" lists="$4" suites="$5"
  shift 5
  vtkssao_root_begin "$suite" "$root" "$src" "$@"
  echo "== packages in the $suite root (scripts/common.sh: $lists)"
  local list_args=""
  for l in $lists; do list_args+=" \"\${${l}[@]}\""; done
  vtkssao_in_root "$root" bash -c "source /vtkssao/scripts/common.sh &&
    vtkssao_install_packages $list_args"
  vtkssao_in_root "$root" bash -c 'dpkg-query -W -f "   \${Package} \${Version}\n" cmake g++ \
    libgl1-mesa-dri libvtk9-dev paraview-dev 2> /dev/null' || true
  echo "== root ready after $(( $(date +%s) - VTKSSAO_ROOT_START )) s"
  if [ "$VTKSSAO_ROOT_STAGE" = "prepare" ]; then
    return 0
  fi
  local status=0 s t
  for s in $suites; do
    t=$(date +%s)
    case "$s" in
      vtk) vtkssao_in_root "$root" bash /vtkssao/scripts/run-tests.sh "${VTKSSAO_ROOT_ARGS[@]}" ;;
      vtk-no-x) vtkssao_in_root "$root" VTKSSAO_NO_X=1 bash /vtkssao/scripts/run-tests.sh \
        "${VTKSSAO_ROOT_ARGS[@]}" ;;
      paraview) vtkssao_in_root "$root" bash /vtkssao/scripts/run-paraview-tests.sh \
        "${VTKSSAO_ROOT_ARGS[@]}" ;;
    esac || { local rc=$?; [ "$status" -ne 0 ] || status=$rc; }
    echo "== $suite: the $s suite took $(( $(date +%s) - t )) s"
  done
  echo "== $suite run finished after $(( $(date +%s) - VTKSSAO_ROOT_START )) s with status $status"
  return "$status"
}
