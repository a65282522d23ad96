#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# mpiexec kept on this machine: Open MPI's shared-memory and loopback TCP transports only, as
# root, more ranks than cores allowed. The one place the plugin's MPI tests and the ParaView
# benchmark get their launcher from. Usage: mpiexec-local.sh -n <ranks> <program> [args...]
#
# Open MPI 4 (Debian 12) starts its ranks through ORTE, whose out-of-band channel is kept on
# loopback too. Open MPI 5 and later (Debian 13, 14) start them through PRRTE and PMIx: on one
# node the ranks reach the launcher through PMIx's local sockets, PRRTE's out-of-band TCP only
# links daemons on other nodes, and PRRTE leaves loopback out of its interface list whenever
# the machine has another interface ("No network interfaces were found for out-of-band
# communications" for lo, "Did not find interface matching this subnet" for 127.0.0.1/8), so
# that channel is not restricted there. The shared-memory transport is "sm" from Open MPI 5
# ("vader" before).
set -euo pipefail
version=$(mpiexec --version 2>/dev/null | sed -n 's/^mpiexec ([^)]*) \([0-9]*\)\..*/\1/p' | head -n 1)
if [ -z "$version" ]; then
  echo "error: mpiexec-local.sh: 'mpiexec --version' names no Open MPI version" >&2
  exit 1
fi
flags=(--allow-run-as-root --oversubscribe --mca btl_tcp_if_include lo)
if [ "$version" -ge 5 ]; then
  flags+=(--mca btl self,sm,tcp)
else
  flags+=(--mca btl self,vader,tcp --mca oob_tcp_if_include lo)
fi
exec mpiexec "${flags[@]}" "$@"
