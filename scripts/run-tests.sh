#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is needed, builds, and runs the whole test suite headless.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
cd "${VTKSSAO_BUILD}"
log="${VTKSSAO_BUILD}/Testing/ctest-output.log"
mkdir -p "$(dirname "$log")"
set +e
vtkssao_headless ctest --output-on-failure "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
# Once in a while Xvfb refuses a client ("bad X server connection", VTK then aborts): that
# says nothing about the code under test, so the failed tests, and only they, run once more.
# A test that failed for another reason fails again: llvmpipe renders deterministically.
if [ "$status" -ne 0 ] && grep -q "bad X server connection" "$log"; then
  echo "== the X server refused a connection; running the failed tests once more"
  vtkssao_headless ctest --output-on-failure --rerun-failed
  status=$?
fi
exit "$status"
