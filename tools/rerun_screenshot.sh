#!/bin/bash
# Screenshot of the Rerun viewer showing a recording: `tools/rerun_screenshot.sh FILE.rrd OUT.png`
# (make screenshot). The viewer runs on a virtual X server (Xvfb) and renders in software
# (Vulkan on Mesa's lavapipe; wgpu's GL backend lacks R32Float render targets); it saves its own
# frame (--screenshot-to: a capture of the X screen stays black, the Vulkan frames never reach
# Xvfb's framebuffer) and quits. Run it inside a private network namespace (`unshare -n -p -f`,
# as `make screenshot` does): the viewer's gRPC server listens on port 9876 there, not on the host.
set -euo pipefail
rrd=$1
out=$2
ip link set lo up 2>/dev/null || true
tmp=$(mktemp -d)
export XDG_RUNTIME_DIR=$tmp
# The viewer binary itself (the `rerun` script on PATH is a Python wrapper around it).
viewer=$(python -c "import os, rerun_cli; print(os.path.join(os.path.dirname(rerun_cli.__file__), 'rerun'))")
Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 100); do [ -s "$tmp/display" ] && break; sleep 0.1; done
[ -s "$tmp/display" ] || { echo "rerun_screenshot: Xvfb did not start: $(cat "$tmp/xvfb.log")" >&2; exit 1; }
export DISPLAY=":$(cat "$tmp/display")"
timeout 300 "$viewer" "$rrd" --window-size 1600x1000 --screenshot-to "$out" >"$tmp/rerun.log" 2>&1 \
  || { echo "rerun_screenshot: the viewer failed:" >&2; grep -iE "error|panic" "$tmp/rerun.log" >&2; exit 1; }
[ -s "$out" ] || { echo "rerun_screenshot: no screenshot written" >&2; exit 1; }
