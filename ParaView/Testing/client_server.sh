#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Client/server: a pvserver on localhost, the plugin loaded on both sides, and a pvpython client
# that renders the test scene remotely with vtkSSAO and saves a screenshot (both on the
# current X display).
#   client_server.sh <pvserver> <pvpython> <script> <plugin> <output.png>
set -euo pipefail
pvserver="$1" pvpython="$2" script="$3" plugin="$4" output="$5"

# a free port on the loopback interface
port=$("$pvpython" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
log="$(mktemp)"
"$pvserver" --server-port="$port" --hostname=localhost \
  --multi-clients=0 > "$log" 2>&1 &
server=$!
trap 'kill $server 2> /dev/null || true; wait $server 2> /dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 100); do
  grep -q "Accepting connection" "$log" && break
  kill -0 $server 2> /dev/null || { cat "$log"; echo "pvserver exited"; exit 1; }
  sleep 0.2
done
grep -q "Accepting connection" "$log" || { cat "$log"; echo "pvserver did not start"; exit 1; }
echo "pvserver listening on localhost:$port"
"$pvpython" "$script" --plugin "$plugin" \
  --server "localhost:$port" --output "$output"
