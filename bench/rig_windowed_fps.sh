#!/usr/bin/env bash
# Windowed frame rate of each renderer with the whole rig running on this machine: Xvfb (1920x1080),
# tools/rig_launcher.py --scripted --instructor-station at real time (time scale 1) for SECONDS of
# wall time, in a private network namespace; two operator consoles, three render-proc windows
# (both cabs, the instructor's orbit view, 640x540 each), the instructor window, physics-proc and
# lcm-logger. Each render-proc prints its frames, average rate and frame-time p50 / p99 at exit.
# usage: bench/rig_windowed_fps.sh [BUILD_DIR] [SECONDS]   (as root; default build, 60 s)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seconds=${2:-60}
out=$(mktemp -d /tmp/rig-fps-XXXXXX)
for n in $(seq 70 99); do [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] || break; done
Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp -noreset >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
sleep 1
DISPLAY=":$n" python3 tools/rig_launcher.py --build-dir "$build" --scripted --time-scale 1 --instructor-station \
  --timeout-s "$seconds" --no-screenshots --out "$out/session" >"$out/launcher.out" 2>&1 || true
echo "session folder: $out/session"
for r in render_station-a render_station-b render_instructor; do
  printf '%-18s %s\n' "$r" "$(grep -h "frames in" "$out/session/$r.log" | tail -1 | sed 's/^render-proc: //')"
done
grep -h "progress:" "$out/launcher.out" | tail -1
