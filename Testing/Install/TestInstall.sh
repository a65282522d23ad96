#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the build tree into a fresh prefix and uses it as a user would: a separate CMake
# project (examples/consumer) finds it with find_package(vtkSSAO), links vtkSSAO::vtkSSAO and
# renders; VTK's Python imports vtkssao from the prefix with the documented PYTHONPATH; the
# installed vtkssao-render tool renders the default scene.
# The consumer's image is compared strictly with its baseline.
# usage: TestInstall.sh BUILD_DIR SOURCE_DIR WORK_DIR PYTHON_DESTINATION CONSUMER_BASELINE
#        PYTHON [VTK_PYTHONPATH]   (VTK's interpreter, where the Python modules of the VTK
#        built against are)
set -euo pipefail
build="$1" src="$2" work="$3" pydest="$4" baseline="$5" python="$6" vtkpy="${7:-}"
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
test -f "$prefix/include/vtkSSAO/vtkSSAORenderPass.h"
test -f "$prefix/lib/cmake/vtkSSAO/vtkSSAOConfig.cmake" || \
  test -n "$(find "$prefix" -name vtkSSAOConfig.cmake)"

# the licence travels with the package: its text, and one identifier in CMake and in Python
test -f "$prefix/share/doc/vtkSSAO/LICENSE"
config="$(find "$prefix" -name vtkSSAOConfig.cmake | head -n 1)"
license="$(sed -n 's/^set(vtkSSAO_LICENSE "\(.*\)")$/\1/p' "$config")"
test -n "$license"
PYTHONPATH="$prefix/$pydest${vtkpy:+:$vtkpy}" "$python" -c \
  "import sys, vtkssao; sys.exit(0 if vtkssao.__license__ == '$license' else 1)"

cmake -S "$src/examples/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer-configure.log"
cmake --build "$work/consumer" > "$work/consumer-build.log"
"$work/consumer/ssao_consumer" "$work/consumer.png"
test -s "$work/consumer.png"
cp "$work/consumer.png" "$build/Testing/Temporary/TestSSAOInstall-consumer.png"
"$python" -c "
import sys
sys.path.insert(0, '$src/Testing/Python')
import ssao_testing
sys.exit(0 if ssao_testing.matches_baseline('$baseline', ssao_testing.read_png('$work/consumer.png')) else 1)"

PYTHONPATH="$prefix/$pydest${vtkpy:+:$vtkpy}" "$python" -c \
  "import vtkssao, vtkssao.simple; p = vtkssao.vtkSSAORenderPass(); print('import vtkssao from', vtkssao.__file__, 'quality', p.GetQuality())" \
  | tee "$work/python.log"
grep -q "$prefix" "$work/python.log"

"$prefix/bin/vtkssao-render" -o "$work/cli.png" --size 160x120
test -s "$work/cli.png"
echo "install test passed"
