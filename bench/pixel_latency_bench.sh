#!/usr/bin/env bash
# pixel_latency_bench.sh: input -> rendered-frame latency (p50 / p99) of the windowed rig, with
# input -> world_state and the raw LCM round trip measured in the same run.
#
# The rig as tools/rig_launcher.py starts it windowed with --instructor-station, on an Xvfb
# screen (1920x1080, tiled like the launcher: one 640-px column per station, console on top,
# renderer below), in a private network namespace (tools/netns/run_private.sh: loopback only):
#   lcm-logger -q                         records the session, as the launcher does
#   physics-proc --time-scale 1           real time, the launcher's --watchdog-ms 500
#   operator-console station-b            windowed, tail crane (unscripted like the launcher
#                                         without --scripted; SCRIPTED_TAIL=1 gives it the plan)
#   instructor-console window             the instructor's window
#   render-proc x 3, windowed, 640x540    station-a cab-main, station-b cab-tail, instructor
#                                         orbit; 60 fps cap (the instructor's 32, as the
#                                         launcher's INSTRUCTOR_RENDER_FPS), HUD on, each with
#                                         --frame-log (render-proc/render/frame_log.h)
#   bench/latency_probe                   stands in for station-a's console (its key, the main
#                                         crane): steps the hoist stick and times each edge to the
#                                         first world_state showing it, then to the first frame of
#                                         each renderer that drew that state (see its header)
#   DRIVE=keys: the whole rig, end to end   station-a's operator console runs windowed too (top
#                                         left, focused), and the probe presses its keys (XTEST:
#                                         C, Space held, W / S) instead of publishing: a key event
#                                         -> the console's window loop -> its command -> physics
#                                         -> world_state -> each renderer's frame
# Priorities as the launcher sets them relative to each other (renderers 10 nicer than the rest),
# the whole rig lifted to RIG_NICE (default -10 as root, like bench/latency_bench.sh). That ranks
# the rig above other work of this session only: with sched_autogroup (on where the figures in
# RESULTS.md were taken) a build in another session takes its share whatever its nice.
#
# usage: bench/pixel_latency_bench.sh [SAMPLES]   (as root; default 100 input edges, ~0.4 s each)
# Environment: BUILD_DIR (default build; needs the GUI processes), BUILD=0 skips building,
#              JOBS (build jobs, default 2), PINGS (default 1000), RIG_NICE (see above),
#              SCRIPTED_TAIL=1 (station-b runs configs/plans/tailing_lift.yaml), WARMUP_S (seconds
#              of rendering between the first drawn world state and the first input, default 10),
#              RENDER_NICE_GAP (how much nicer the renderers run than the rest; default 10 as
#              the launcher's RENDER_NICE, 0 = the same priority), DRIVE=keys (above: through
#              station-a's console window; needs latency_probe built with libxtst-dev),
#              DRIVE_STATION=station-b (with DRIVE=keys: the probe types into station-b's console
#              and drives the tail crane instead; station-b then must not run SCRIPTED_TAIL),
#              INSTRUCTOR_FPS (the instructor renderer's --max-fps, default 32 as the launcher's),
#              INSTRUCTOR_RENDER_NICE_GAP (how much nicer than the cab views it runs; 5 as the
#              launcher's INSTRUCTOR_RENDER_NICE),
#              RENDER_ARGS (more render-proc options, e.g. "--ibeam-distance 40"),
#              RIG=lean (only lcm-logger,
#              physics-proc and station-a's renderer: the floor with the CPU to spare).
# Output: the probe's JSON line on stdout and in out/bench/pixel_latency.json, raw samples in
# out/bench/pixel_latency_raw.csv, the machine and its load (uptime before / after) in
# out/bench/pixel_latency_machine.txt, each process's CPU share during the run in
# out/bench/pixel_latency_cpu.txt, every process's log and the frame logs in
# out/bench/pixel_latency/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
samples="${1:-100}"
build_dir="${BUILD_DIR:-build}"
out_dir="$root/out/bench"
work="$out_dir/pixel_latency"
mkdir -p "$out_dir"

if [[ "${PIXEL_BENCH_INNER:-}" != "1" ]]; then
  if [[ "${BUILD:-1}" != "0" ]]; then
    cmake --build "$build_dir" -j"${JOBS:-2}" --target physics-proc render-proc operator-console instructor-console \
      latency_probe rig-keys
  fi
  for bin in physics-proc/physics-proc render-proc/render-proc operator-console/operator-console \
    instructor-console/instructor-console bench/latency_probe libs/transport/tools/rig-keys; do
    [[ -x "$build_dir/$bin" ]] || { echo "pixel_latency_bench: $build_dir/$bin is not built" >&2; exit 1; }
  done
  command -v Xvfb >/dev/null || { echo "pixel_latency_bench: needs Xvfb" >&2; exit 1; }
  command -v lcm-logger >/dev/null || { echo "pixel_latency_bench: needs lcm-logger (liblcm-bin)" >&2; exit 1; }
  rm -rf "$work"
  mkdir -p "$work"
  echo "machine: nproc $(nproc), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); before: $(uptime)" \
    | tee "$out_dir/pixel_latency_machine.txt"
  status=0
  PIXEL_BENCH_INNER=1 timeout --kill-after=10 600 tools/netns/run_private.sh bash "$0" "$@" || status=$?
  echo "after: $(uptime)" | tee -a "$out_dir/pixel_latency_machine.txt"
  exit "$status"
fi

url="udpm://239.255.76.67:7667?ttl=0"
nice_level="${RIG_NICE:-$([[ $(id -u) -eq 0 ]] && echo -10 || echo 0)}"
render_nice=$((nice_level + ${RENDER_NICE_GAP:-10}))  # the launcher's RENDER_NICE gap
build_dir="$(cd "$build_dir" && pwd)"
keys="$(mktemp -d /tmp/crane-rig-keys-XXXXXX)"  # a fresh signed session, outside the repository
# Job control: a non-interactive shell starts background jobs with SIGINT ignored, and SDL (the
# render-proc windows) then never installs its handler; with -m they keep the default and stop on
# SIGINT as under the launcher (each prints its frame statistics at exit).
set -m
pids=()
names=()
xvfb=""
stop_all() {  # the rig newest first, like the launcher (SIGINT, SIGKILL after 5 s), then the X server
  local pid alive
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill -INT "${pids[i]}" 2>/dev/null || true; done
  for _ in $(seq 50); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [[ $alive -eq 0 ]] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  pids=()
  if [[ -n "$xvfb" ]]; then kill -TERM "$xvfb" 2>/dev/null || true; fi
  wait 2>/dev/null || true
  xvfb=""
}
trap 'stop_all; rm -rf "$keys"' EXIT
start() {  # start NAME NICE ARGV...: one rig process, output in $work/NAME.log
  local name=$1 level=$2
  shift 2
  nice -n "$level" "$@" </dev/null >"$work/$name.log" 2>&1 &
  pids+=($!)
  names+=("$name")
}

for n in $(seq 70 99); do [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] || break; done
nice -n "$nice_level" Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp -noreset </dev/null >"$work/xvfb.log" 2>&1 &
xvfb=$!
export DISPLAY=":$n"
for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done

"$build_dir/libs/transport/tools/rig-keys" new-session --out "$keys" --lcm-url "$url" >/dev/null
member() { echo --roster "$keys/roster.yaml" --key "$keys/$1.key"; }
scenario=configs/tailing_lift.yaml

# Start order as the launcher's: logger, stations, physics, instructor.
start lcm-logger "$nice_level" lcm-logger "--lcm-url=$url" -q "$work/session.lcmlog"
frame_logs=()
renderers=()
full=1
[[ "${RIG:-full}" == "lean" ]] && full=0
render() {  # render NAME KEY CAMERA X NICE [ARGS...]: a 640x540 render-proc window in the bottom half
  local name=$1 key=$2 camera=$3 x=$4 level=$5
  shift 5
  # shellcheck disable=SC2046
  start "render_$name" "$level" "$build_dir/render-proc/render-proc" --lcm-url "$url" --camera "$camera" \
    $(member "$key") --station "$name" --title "$name - $camera view" --window-pos "$x,540" --width 640 --height 540 \
    --frame-log "$work/frames_$name.txt" ${RENDER_ARGS:-} "$@"
  frame_logs+=(--frame-log "$name=$work/frames_$name.txt")
  renderers+=("$name")
}
render station-a render-station-a cab-main 0 "$render_nice"
script=()
[[ "${SCRIPTED_TAIL:-0}" == "1" ]] && script=(--script configs/plans/tailing_lift.yaml)
keys_drive=0
[[ "${DRIVE:-lcm}" == "keys" ]] && keys_drive=1
if [[ "${DRIVE_STATION:-station-a}" != "station-a" ]] &&
  [[ $keys_drive -eq 0 || "${DRIVE_STATION}" != "station-b" || $full -eq 0 || "${SCRIPTED_TAIL:-0}" == "1" ]]; then
  echo "pixel_latency_bench: DRIVE_STATION=station-b needs DRIVE=keys, the full rig and no SCRIPTED_TAIL" >&2
  exit 2
fi
if [[ $keys_drive -eq 1 ]]; then
  command -v xdotool >/dev/null || { echo "pixel_latency_bench: DRIVE=keys needs xdotool" >&2; exit 1; }
  # shellcheck disable=SC2046
  start console_station-a "$nice_level" "$build_dir/operator-console/operator-console" --crane main --lcm-url "$url" \
    --scenario "$scenario" --summary "$work/console_station-a.json" $(member station-a) \
    --window 640x540 --window-pos 0,0 --gamepad-index 0 ${CONSOLE_ARGS:-}
fi
if [[ $full -eq 1 ]]; then
  # shellcheck disable=SC2046
  start console_station-b "$nice_level" "$build_dir/operator-console/operator-console" --crane tail --lcm-url "$url" \
    --scenario "$scenario" --summary "$work/console_station-b.json" $(member station-b) "${script[@]}" \
    --window 640x540 --window-pos 640,0 --gamepad-index 1 ${CONSOLE_ARGS:-}
  render station-b render-station-b cab-tail 640 "$render_nice"
fi
# shellcheck disable=SC2046
start physics-proc "$nice_level" "$build_dir/physics-proc/physics-proc" --scenario "$scenario" --lcm-url "$url" \
  --watchdog-ms 500 --time-scale 1 --duration-s 590 --summary "$work/physics_summary.json" $(member physics) \
  --tailing-curve configs/plans/tailing_lift_curve.yaml
if [[ $full -eq 1 ]]; then
  # shellcheck disable=SC2046
  start instructor_window "$nice_level" "$build_dir/instructor-console/instructor-console" --lcm-url "$url" \
    $(member instructor) window --x 1280 --y 0 --width 640 --height 540 --title "instructor - site overview and controls"
  # As the launcher's: 32 frames a second, and 5 nicer than the trainees' views.
  render instructor render-instructor orbit 1280 $((render_nice + ${INSTRUCTOR_RENDER_NICE_GAP:-5})) \
    --max-fps "${INSTRUCTOR_FPS:-32}"
fi

# Every renderer drawing world states before the first input (llvmpipe compiles its shaders on
# the first frames): up to 60 s.
for _ in $(seq 600); do
  ready=1
  for name in "${renderers[@]}"; do
    f="$work/frames_$name.txt"
    [[ -f "$f" ]] && awk '!/^#/ && $2 >= 0 {found = 1} END {exit !found}' "$f" || ready=0
  done
  [[ $ready -eq 1 ]] && break
  sleep 0.1
done
[[ $ready -eq 1 ]] || { echo "pixel_latency_bench: a renderer drew no world state within 60 s (logs: $work)" >&2; exit 1; }
sleep "${WARMUP_S:-10}"  # past the first frames (scene upload, shader compiles) into the steady rate
for i in "${!pids[@]}"; do
  kill -0 "${pids[i]}" 2>/dev/null && continue
  echo "pixel_latency_bench: ${names[i]} is not running: $(tail -3 "$work/${names[i]}.log")" >&2
  exit 1
done

# CPU time of every rig process (all its threads) and of the whole machine, in clock ticks, so
# that the report can say where the two cores went during the probe's run.
proc_ticks() { sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | awk '{print $12 + $13}' || echo 0; }
machine_ticks() { awk '/^cpu / {print $2 + $3 + $4 + $7 + $8 + $9, $2 + $3 + $4 + $5 + $6 + $7 + $8 + $9}' /proc/stat; }
cpu_before=()
for pid in "${pids[@]}" "$xvfb"; do cpu_before+=("$(proc_ticks "$pid")"); done
read -r machine_busy_before machine_all_before < <(machine_ticks)
wall_before=$(date +%s.%N)

read -r -a drive <<<"$(member station-a)"
if [[ $keys_drive -eq 1 ]]; then
  # The keys go to the window with the focus: the driving station's console (no window manager).
  driver="${DRIVE_STATION:-station-a}"
  crane_name=main
  [[ "$driver" == "station-b" ]] && crane_name=tail
  wid="$(xdotool search --name "$driver - $crane_name crane - operator console" | head -1)"
  [[ -n "$wid" ]] || { echo "pixel_latency_bench: no $driver console window" >&2; exit 1; }
  xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
  sleep 0.3
  drive=(--roster "$keys/roster.yaml" --drive keys --station "$driver")
  [[ "$driver" == "station-b" ]] && drive+=(--crane 1)
fi
status=0
nice -n "$nice_level" "$build_dir/bench/latency_probe" "${drive[@]}" --lcm-url "$url" --samples "$samples" \
  --pings "${PINGS:-1000}" --raw "$out_dir/pixel_latency_raw.csv" --timeout-s 480 "${frame_logs[@]}" \
  | tee "$out_dir/pixel_latency.json" || status=$?
wall_s=$(echo "$(date +%s.%N) - $wall_before" | bc)
read -r machine_busy_after machine_all_after < <(machine_ticks)
hz=$(getconf CLK_TCK)
{
  echo "CPU during the probe's run (${wall_s} s wall), % of one core:"
  rig_ticks=0
  all_names=("${names[@]}" xvfb)
  i=0
  for pid in "${pids[@]}" "$xvfb"; do
    ticks=$(($(proc_ticks "$pid") - cpu_before[i]))
    rig_ticks=$((rig_ticks + ticks))
    printf '  %-18s %5.1f\n' "${all_names[i]}" "$(echo "100 * $ticks / $hz / $wall_s" | bc -l)"
    i=$((i + 1))
  done
  busy=$((machine_busy_after - machine_busy_before))
  all=$((machine_all_after - machine_all_before))
  printf '  machine busy %.0f %% of %d cores; the rig %.0f %%, the probe and all other processes %.0f %%\n' \
    "$(echo "100 * $busy / $all" | bc -l)" "$(nproc)" "$(echo "100 * $rig_ticks / $all" | bc -l)" \
    "$(echo "100 * ($busy - $rig_ticks) / $all" | bc -l)"
} | tee "$out_dir/pixel_latency_cpu.txt"
stop_all
for name in "${renderers[@]}"; do
  printf '%-10s %s\n' "$name" "$(grep -h "frames in" "$work/render_$name.log" | tail -1 | sed 's/^render-proc: //')"
done
python3 - "$work/physics_summary.json" <<'PY' || true
import json, sys
s = json.load(open(sys.argv[1]))
print(f"physics-proc: {s['sim_time_s']:.1f} s sim in {s['wall_time_s']:.1f} s wall, overruns {s['overruns']}, "
      f"commands received {s['commands_received']}, world states published {s['world_states_published']}")
PY
exit "$status"
