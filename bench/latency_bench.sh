#!/usr/bin/env bash
# latency_bench.sh: input -> physics -> world_state latency of the real-time rig, p50 / p99, with
# the raw LCM round trip (publish -> receive on loopback, same namespace) measured in the same
# run as the baseline. Everything runs in a private network namespace
# (tools/netns/run_private.sh: loopback only, no packet reaches a real interface):
#   physics-proc --scenario configs/tailing_lift.yaml --time-scale 1 (real time, as in training)
#   bench/latency_probe: claims the main crane, steps the hoist stick and times the first
#                        world_state that shows the rope rate change (see its header)
# Rendered frames are not timed here (no renderer runs): bench/pixel_latency_bench.sh runs the
# same probe against the windowed rig and times each input to the frames that show it.
#
# usage: bench/latency_bench.sh [SAMPLES]   (default 100 input edges, ~1.3 s each)
# Environment: BUILD_DIR (default build-bench, Release, relative to the repository root),
#              JOBS (parallel build jobs, default 2), PINGS (default 1000), NICE (priority of
#              physics-proc and the probe; default -10 as root, else 0).
# Output: the probe's JSON line on stdout and out/bench/latency.json, raw samples in
# out/bench/latency_raw.csv, physics-proc's session summary in out/bench/latency_physics.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
samples="${1:-100}"
build_dir="${BUILD_DIR:-build-bench}"
out_dir="$root/out/bench"
mkdir -p "$out_dir"

if [[ "${LATENCY_BENCH_INNER:-}" != "1" ]]; then
  gui=()  # a fresh build folder needs no GUI; an existing one keeps its setting
  [[ -f "$build_dir/CMakeCache.txt" ]] || gui=(-DRIG_BUILD_GUI=OFF)
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${gui[@]}" >/dev/null
  cmake --build "$build_dir" -j"${JOBS:-2}" --target physics-proc latency_probe rig-keys
  echo "machine: nproc $(nproc), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)" \
    | tee "$out_dir/latency_machine.txt"
  LATENCY_BENCH_INNER=1 exec timeout --kill-after=5 600 tools/netns/run_private.sh bash "$0" "$@"
fi

url="udpm://239.255.76.67:7667?ttl=0"
# Both at nice $NICE (default -10 as root, like tests/integration): the figures are about the
# rig, not about the builds that share the machine.
nice_level="${NICE:-$([[ $(id -u) -eq 0 ]] && echo -10 || echo 0)}"
build_dir="$(cd "$build_dir" && pwd)"
physics_pid=""
keys="$(mktemp -d /tmp/crane-rig-keys-XXXXXX)"  # a fresh signed session, outside the repository
trap '[[ -n "$physics_pid" ]] && kill -INT "$physics_pid" 2>/dev/null; wait; rm -rf "$keys"' EXIT
"$build_dir/libs/transport/tools/rig-keys" new-session --out "$keys" --lcm-url "$url" >/dev/null
nice -n "$nice_level" "$build_dir/physics-proc/physics-proc" --scenario configs/tailing_lift.yaml --lcm-url "$url" --time-scale 1 \
  --duration-s 590 --summary "$out_dir/latency_physics.json" --roster "$keys/roster.yaml" --key "$keys/physics.key" \
  >"$out_dir/latency_physics.log" 2>&1 &
physics_pid=$!
sleep 1
nice -n "$nice_level" "$build_dir/bench/latency_probe" --roster "$keys/roster.yaml" --key "$keys/station-a.key" \
  --lcm-url "$url" --samples "$samples" --pings "${PINGS:-1000}" \
  --raw "$out_dir/latency_raw.csv" --timeout-s 560 | tee "$out_dir/latency.json"
kill -INT "$physics_pid"
wait "$physics_pid" || true
physics_pid=""
python3 - "$out_dir/latency_physics.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"physics-proc: {s['sim_time_s']:.1f} s sim in {s['wall_time_s']:.1f} s wall, overruns {s['overruns']}, "
      f"commands received {s['commands_received']}, world states published {s['world_states_published']}")
PY
