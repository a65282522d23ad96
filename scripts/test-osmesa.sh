#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds VTK with OSMesa (no X at all) from Debian 12's own source package, builds vtkSSAO
# against it and runs the whole test suite with no X server and DISPLAY unset. Run as root:
#
#   bash scripts/test-osmesa.sh            # build (or reuse) the OSMesa VTK, build, test
#   bash scripts/test-osmesa.sh -R Corner  # the same, arguments go to ctest
#   bash scripts/test-osmesa.sh prepare    # only build and install the OSMesa VTK
#
# Debian's VTK 9.1 source excludes the bundled GLEW and Debian's libglew is built for GLX, so
# GLEW is built first, from Debian's glew source package, in its OSMesa flavour
# (SYSTEM=linux-osmesa: GLEW_OSMESA, linked to libOSMesa). VTK is configured with
# VTK_USE_X=OFF and VTK_OPENGL_HAS_OSMESA=ON (vtkRenderWindow::New() then gives
# vtkOSOpenGLRenderWindow), only the modules the project, its tests, its Python package and
# its CLI use (and what they depend on), Python wrapping, -O1 and no debug information.
#
# Both land in a prefix outside the clone, keyed by the source package's version and a hash of
# the options below: ${VTKSSAO_OSMESA_CACHE:-/var/tmp/vtkssao-osmesa}/vtk-<version>-<hash>.
# It is reused when present (a second run builds only the project and runs the tests); the
# sources and VTK's build folder stay beside it, so an interrupted VTK build resumes.
set -euo pipefail

SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$SRC/scripts/common.sh"
CACHE="${VTKSSAO_OSMESA_CACHE:-/var/tmp/vtkssao-osmesa}"
BUILD="${VTKSSAO_OSMESA_BUILD:-${SRC}/build-osmesa}"
STAGE="all"
if [ "${1:-}" = "prepare" ]; then
  STAGE="prepare"
  shift
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "error: run as root (apt-get installs the build dependencies)" >&2
  exit 1
fi
start=$(date +%s)
elapsed() { echo "$(( $(date +%s) - start )) s"; }

# --- build dependencies ------------------------------------------------------------------
# compiler and tools, OSMesa (Mesa's llvmpipe), Python for the wrapping, the system libraries
# Debian's VTK source expects in place of the bundled ones it removed, GLM and Embree for
# the project, numpy for the Python tests
packages=(
  cmake g++ ninja-build make dpkg-dev xz-utils
  libosmesa6-dev libpython3-dev python3-numpy python3-matplotlib
  zlib1g-dev libpng-dev libjpeg-dev libtiff-dev libexpat1-dev libfreetype-dev
  libdouble-conversion-dev liblz4-dev liblzma-dev libutfcpp-dev libeigen3-dev libjsoncpp-dev
  libglm-dev libembree-dev
)
vtkssao_install_packages "${packages[@]}"

# --- Debian's source packages ------------------------------------------------------------
# A deb-src entry for the suite the host runs, through the mirror its apt sources use.
if ! apt-get source --print-uris -qq vtk9 > /dev/null 2>&1; then
  mirror=$(vtkssao_debian_mirror)
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME}")
  if [ -z "$mirror" ] || [ -z "$codename" ]; then
    echo "error: no Debian mirror or suite found for a deb-src entry" >&2
    exit 1
  fi
  echo "== adding a deb-src entry: $mirror $codename"
  cat > /etc/apt/sources.list.d/vtkssao-src.sources << EOF
Types: deb-src
URIs: $mirror
Suites: $codename
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  apt-get update -qq
fi
vtk_version=$(apt-get source --print-uris -qq vtk9 | awk '/\.dsc/ { print $2 }' |
  sed -e 's/^vtk9_//' -e 's/\.dsc$//')
glew_version=$(apt-get source --print-uris -qq glew | awk '/\.dsc/ { print $2 }' |
  sed -e 's/^glew_//' -e 's/\.dsc$//')
if [ -z "$vtk_version" ] || [ -z "$glew_version" ]; then
  echo "error: apt-get source finds no vtk9 or glew source package" >&2
  exit 1
fi

# --- VTK's options: the cache key hashes them --------------------------------------------
modules=(
  CommonComputationalGeometry CommonCore CommonDataModel CommonMath
  DomainsChemistry DomainsChemistryOpenGL2
  FiltersCore FiltersGeneral FiltersGeometry FiltersSources
  IOChemistry IOGeometry IOImage IOLegacy IOPLY IOXML
  ImagingCore ImagingHybrid ImagingSources
  InteractionStyle
  RenderingCore RenderingFreeType RenderingOpenGL2 RenderingVolumeOpenGL2
  TestingCore TestingRendering
)
vtk_options=(
  -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG"
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
  -DBUILD_SHARED_LIBS=ON
  -DVTK_USE_X=OFF
  -DVTK_OPENGL_HAS_OSMESA=ON
  -DVTK_OPENGL_HAS_EGL=OFF
  -DVTK_BUILD_ALL_MODULES=OFF
  -DVTK_BUILD_TESTING=OFF
  -DVTK_BUILD_EXAMPLES=OFF
  -DVTK_BUILD_DOCUMENTATION=OFF
  -DVTK_ENABLE_REMOTE_MODULES=OFF
  -DVTK_USE_MPI=OFF
  -DVTK_WRAP_JAVA=OFF
  -DVTK_WRAP_PYTHON=ON
  -DVTK_PYTHON_VERSION=3
  -DPython3_EXECUTABLE=/usr/bin/python3
  -DVTK_SMP_IMPLEMENTATION_TYPE=Sequential
  -DVTK_GROUP_ENABLE_Imaging=DONT_WANT
  -DVTK_GROUP_ENABLE_MPI=DONT_WANT
  -DVTK_GROUP_ENABLE_Qt=DONT_WANT
  -DVTK_GROUP_ENABLE_Rendering=DONT_WANT
  -DVTK_GROUP_ENABLE_StandAlone=DONT_WANT
  -DVTK_GROUP_ENABLE_Views=DONT_WANT
  -DVTK_GROUP_ENABLE_Web=DONT_WANT
)
for m in "${modules[@]}"; do
  vtk_options+=("-DVTK_MODULE_ENABLE_VTK_${m}=YES")
done
# Debian's source removed these bundled libraries: the system's are used instead
for lib in doubleconversion eigen expat freetype glew jpeg jsoncpp lz4 lzma png tiff utf8 zlib; do
  vtk_options+=("-DVTK_MODULE_USE_EXTERNAL_VTK_${lib}=ON")
done
key=$(printf '%s\n' "$vtk_version" "$glew_version" "${vtk_options[@]}" | sha256sum | cut -c1-12)
PREFIX="$CACHE/vtk-${vtk_version}-${key}"
WORK="$CACHE/work-${vtk_version}-${key}"

# --- GLEW (OSMesa flavour) and VTK, unless the prefix is there ---------------------------
if [ -f "$PREFIX/.vtkssao-osmesa-done" ]; then
  echo "== reusing the OSMesa VTK in $PREFIX"
else
  echo "== building the OSMesa VTK ${vtk_version} into $PREFIX"
  mkdir -p "$WORK"
  cd "$WORK"
  if [ ! -d glew-src ]; then
    # (as root into a root-owned folder: apt's sandbox user could not write there)
    apt-get source -qq -o APT::Sandbox::User=root --download-only glew > /dev/null
    dpkg-source -x --no-check glew_*.dsc glew-src > /dev/null
  fi
  if [ ! -f "$PREFIX/lib/libGLEW.so" ]; then
    echo "== GLEW ${glew_version}, SYSTEM=linux-osmesa"
    make -C glew-src -s SYSTEM=linux-osmesa GLEW_DEST="$PREFIX" LIBDIR="$PREFIX/lib" \
      -j2 glew.lib > "$WORK/glew.log" 2>&1 || { tail -30 "$WORK/glew.log"; exit 1; }
    make -C glew-src -s SYSTEM=linux-osmesa GLEW_DEST="$PREFIX" LIBDIR="$PREFIX/lib" \
      install.include install.lib >> "$WORK/glew.log" 2>&1 ||
      { tail -30 "$WORK/glew.log"; exit 1; }
  fi
  if [ ! -d vtk-src ]; then
    apt-get source -qq -o APT::Sandbox::User=root --download-only vtk9 > /dev/null
    # Debian's patches are applied, as in Debian's own build
    dpkg-source -x --no-check vtk9_*.dsc vtk-src > /dev/null
  fi
  echo "== configuring VTK ($(elapsed))"
  cmake -S vtk-src -B vtk-build -G Ninja -Wno-dev \
    -DCMAKE_INSTALL_PREFIX="$PREFIX" \
    -DCMAKE_INSTALL_RPATH="$PREFIX/lib" \
    -DCMAKE_PREFIX_PATH="$PREFIX" \
    -DGLEW_INCLUDE_DIR="$PREFIX/include" \
    -DGLEW_LIBRARY="$PREFIX/lib/libGLEW.so" \
    -DGLEW_LIBRARY_RELEASE="$PREFIX/lib/libGLEW.so" \
    "${vtk_options[@]}" > "$WORK/vtk-configure.log" 2>&1 ||
    { tail -40 "$WORK/vtk-configure.log"; exit 1; }
  echo "== building VTK: $(ninja -C vtk-build -n | grep -c '^\[') steps ($(elapsed))"
  ninja -C vtk-build -j2 > "$WORK/vtk-build.log" 2>&1 || { tail -40 "$WORK/vtk-build.log"; exit 1; }
  ninja -C vtk-build install > "$WORK/vtk-install.log" 2>&1 ||
    { tail -40 "$WORK/vtk-install.log"; exit 1; }
  touch "$PREFIX/.vtkssao-osmesa-done"
  echo "== OSMesa VTK installed ($(elapsed))"
fi
if [ "$STAGE" = "prepare" ]; then
  exit 0
fi

# --- the project against it, tested with no X server -------------------------------------
vtk_dir=$(dirname "$(find "$PREFIX" -name vtk-config.cmake | head -n 1)")
echo "== configuring and building vtkSSAO in $BUILD against $vtk_dir"
mkdir -p "$BUILD"
cmake -S "$SRC" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DVTK_DIR="$vtk_dir" \
  -Wno-dev > "$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
cmake --build "$BUILD" -- -j2

# No X anywhere: the executables load libOSMesa, and neither libX11 nor libGLX
for exe in "$BUILD/bin/vtkSSAOCxxTests" "$BUILD/bin/SSAODefaultScene"; do
  libs=$(ldd "$exe")
  if ! grep -q "libOSMesa" <<< "$libs" || grep -Eq "libX11|libGLX" <<< "$libs"; then
    echo "error: $exe does not render through OSMesa alone:" >&2
    grep -E "OSMesa|X11|GLX|libGL" <<< "$libs" >&2 || true
    exit 1
  fi
done
echo "== ldd: libOSMesa, no libX11 or libGLX ($(elapsed))"

# The whole suite, DISPLAY unset. VTKSSAO_EXPECTED_RENDER_WINDOW makes the tests that check
# the window class (TestSSAORenderWindowClass, the Python tests) fail on any fallback.
cd "$BUILD"
mkdir -p "$BUILD/Testing"
set +e
env -u DISPLAY -u XAUTHORITY VTKSSAO_EXPECTED_RENDER_WINDOW=vtkOSOpenGLRenderWindow \
  ctest --output-on-failure "$@" 2>&1 | tee "$BUILD/Testing/ctest-output.log"
status=${PIPESTATUS[0]}
echo "== OSMesa suite finished with status $status ($(elapsed))"
exit "$status"
