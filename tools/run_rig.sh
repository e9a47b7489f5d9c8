#!/usr/bin/env bash
# The main job: installs the Debian packages, builds what a session runs and runs one training session of
# the dual-crane tailing lift with tools/rig_launcher.py: physics-proc, both operator consoles
# (main at station-a, tail at station-b), a renderer per station and lcm-logger, all inside a
# private network namespace of the launcher's own (no packet reaches a real interface).
# With no display (or --headless) the trainees are the scripted plan, the sim runs 8x faster than
# the wall clock, and the session ends with screenshots replayed from the recorded log; with a
# display the consoles and renderers open windows. Everything lands in OUT (default
# out/session-<timestamp>/): session.lcmlog, physics_summary.json, console_<station>.json,
# shot_<camera>_<t>.png, launcher.log; a short summary is printed. Exit 0 only if the lift ended
# and nothing exploded.
# With --replay FOLDER it shows a recorded session again instead (tools/rig_replay_session.py: the
# stations' views and consoles fed by rig-replay, with its timeline window; needs a display).
# usage: tools/run_rig.sh [--headless] [--scenario FILE] [--plan FILE] [--out DIR] [-- LAUNCHER ARGS...]
#        tools/run_rig.sh --replay out/session-<timestamp>/ [-- REPLAY ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
launcher_args=()
replay_folder=""
while (($#)); do
  case $1 in
    --replay) replay_folder="$2"; shift ;;
    --headless) launcher_args+=(--headless) ;;
    --scenario | --plan | --out) launcher_args+=("$1" "$2"); shift ;;
    --) shift; launcher_args+=("$@"); break ;;
    *) echo "run_rig: unknown argument $1 (launcher options go after --)" >&2; exit 2 ;;
  esac
  shift
done
[[ -z ${DISPLAY:-} && -z $replay_folder ]] && launcher_args+=(--headless)
bash tools/install_deps.sh
# RIG_BUILD_DIR: another build folder (a user who cannot write the checkout's build/).
build=${RIG_BUILD_DIR:-build}
mkdir -p "$build" 2>/dev/null || true
if [[ ! -w $build ]]; then
  echo "run_rig: cannot write the build folder $build (it belongs to $(stat -c %U "$build" 2>/dev/null || echo another user));" \
    "use RIG_BUILD_DIR=/some/writable/folder bash tools/run_rig.sh" >&2
  exit 1
fi
# Only what a session runs (not the tests and benchmarks), under a lock: two run_rig.sh at once
# build one after the other instead of into each other.
targets=(physics-proc operator-console render-proc instructor-console rig-keys)
[[ -n $replay_folder ]] && targets=(rig-replay render-proc operator-console)
(
  flock 9
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
) 9>"$build/.rig-build.lock"
if [[ -n $replay_folder ]]; then
  exec python3 tools/rig_replay_session.py "$replay_folder" --build-dir "$build" "${launcher_args[@]}"
fi
exec python3 tools/rig_launcher.py --build-dir "$build" "${launcher_args[@]}"
