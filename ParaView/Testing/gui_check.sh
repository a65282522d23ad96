#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView GUI with the plugin: starts `paraview` on the current X display with
# gui_check.py (which loads the plugin, shows the test scene in the vtkSSAO render view and
# checks its properties), waits for the script's result, optionally takes a screenshot of the
# whole screen (the README's picture of the properties panel), then closes the GUI. The plugin
# is loaded by the script (LoadPlugin, as the plugin manager does) or, with "--plugins", by
# the GUI's own command-line options (--plugin-search-paths, --plugins).
#   gui_check.sh <paraview> <plugin> <result file> [<screenshot.png> | -] [--plugins]
set -euo pipefail
paraview="$1" plugin="$2" result="$3" screenshot="${4:-}" how="${5:-}"
[ "$screenshot" = "-" ] && screenshot=""
load=(env VTKSSAO_PLUGIN="$plugin")
options=()
if [ "$how" = "--plugins" ]; then
  # (the option takes plugin names, found in the search paths)
  load=(env)
  options=(--plugin-search-paths="$(dirname "$plugin")" --plugins=vtkSSAOParaView)
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -f "$result"
# a home of its own, whose settings skip the first start's welcome dialog (a modal dialog
# would hold the script's calls that wait for the GUI's event loop): in the file named after
# the version (ParaView 5.11: ParaView5.11.0.ini) and in the one without it (ParaView 6)
home="$(mktemp -d)"
mkdir -p "$home/.config/ParaView"
version=$("$paraview" --version 2> /dev/null | awk '/version/ { print $NF; exit }')
for ini in ParaView.ini "ParaView$version.ini"; do
  printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$home/.config/ParaView/$ini"
done
HOME="$home" VTKSSAO_GUI_CHECK_OUTPUT="$result" "${load[@]}" \
  "$paraview" "${options[@]}" --script="$here/gui_check.py" > "$result.log" 2>&1 &
gui=$!
trap 'kill $gui 2> /dev/null || true; wait $gui 2> /dev/null || true; rm -rf "$home"' EXIT
for _ in $(seq 1 120); do
  [ -s "$result" ] && break
  kill -0 $gui 2> /dev/null || { cat "$result.log"; echo "paraview exited"; exit 1; }
  sleep 0.5
done
[ -s "$result" ] || { cat "$result.log"; echo "no result from the GUI script"; exit 1; }
cat "$result"
if [ -n "$screenshot" ]; then
  # the main window as tall as the screen, so that the properties panel reaches the view's
  # ambient-occlusion group
  read -r width height < <(xdpyinfo 2> /dev/null | awk '/dimensions:/ { split($2, s, "x"); print s[1], s[2] }')
  for window in $(xdotool search --onlyvisible --name "ParaView" 2> /dev/null); do
    xdotool windowmove "$window" 0 0 windowsize "$window" "$width" "$height" || true
  done
  sleep 3 # let the GUI repaint its panels
  xwd -root -silent | convert xwd:- "$screenshot"
  echo "wrote $screenshot"
fi
[ "$(head -1 "$result")" = "ok" ]
