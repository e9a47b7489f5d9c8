#!/usr/bin/env bash
# The main job: installs the Debian packages, builds everything and runs one training session of
# the dual-crane tailing lift with tools/rig_launcher.py: physics-proc, both operator consoles
# (main at station-a, tail at station-b), a renderer per station and lcm-logger, all inside a
# private network namespace of the launcher's own (no packet reaches a real interface).
# With no display (or --headless) the trainees are the scripted plan, the sim runs 8x faster than
# the wall clock, and the session ends with screenshots replayed from the recorded log; with a
# display the consoles and renderers open windows. Everything lands in OUT (default
# out/session-<timestamp>/): session.lcmlog, physics_summary.json, console_<station>.json,
# shot_<camera>_<t>.png, launcher.log; a short summary is printed. Exit 0 only if the lift ended
# and nothing exploded.
# usage: tools/run_rig.sh [--headless] [--scenario FILE] [--plan FILE] [--out DIR] [-- LAUNCHER ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
launcher_args=()
while (($#)); do
  case $1 in
    --headless) launcher_args+=(--headless) ;;
    --scenario | --plan | --out) launcher_args+=("$1" "$2"); shift ;;
    --) shift; launcher_args+=("$@"); break ;;
    *) echo "run_rig: unknown argument $1 (launcher options go after --)" >&2; exit 2 ;;
  esac
  shift
done
[[ -z ${DISPLAY:-} ]] && launcher_args+=(--headless)
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)"
exec python3 tools/rig_launcher.py --build-dir build "${launcher_args[@]}"
