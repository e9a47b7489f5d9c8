#!/usr/bin/env bash
# The main job: installs, builds and runs the dual-crane tailing lift.
# With no display (or --headless) it runs the scripted lift headless and leaves the summary,
# the per-step trace and, when render-proc is built, screenshots under out/.
# usage: tools/run_rig.sh [--headless] [--scenario FILE] [--plan FILE] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=configs/tailing_lift.yaml plan=configs/plans/tailing_lift.yaml out=out/rig headless=0
while (($#)); do
  case $1 in
    --headless) headless=1 ;;
    --scenario) scenario=$2; shift ;;
    --plan) plan=$2; shift ;;
    --out) out=$2; shift ;;
    *) echo "run_rig: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -z ${DISPLAY:-} ]] && headless=1
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)" --target physics-proc
mkdir -p "$out"
./build/physics-proc/physics-proc --headless --scenario "$scenario" --plan "$plan" \
  --summary "$out/summary.json" --trace "$out/trace.csv"
python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"lift {s['plan']['name']}: {'completed' if s['plan']['completed'] else 'FAILED ' + s['plan']['failure']}")
print(f"  {s['sim_time_s']:.1f} s simulated in {s['wall_time_s']:.1f} s ({s['real_time_factor']:.1f}x real time), "
      f"exploded={s['exploded']}, max joint error {s['max_joint_error_m']*1000:.3f} mm, collisions {s['collisions']}")
l = s["load"]
print(f"  load: final tilt {l['final_tilt_deg']:.2f} deg, set-down error {l['set_down_error_m']:.3f} m")
for c in s["cranes"]:
    print(f"  {c['name']:>5}: peak hook load {c['max_hook_load_kN']:.0f} kN, peak {c['max_capacity_pct']:.1f} % of chart, "
          f"LMI blocked {c['lmi_blocked_s']:.1f} s, released at {c['released_at_s']:.1f} s")
print(f"  state hash {s['state_hash']}")
PY
echo "run_rig: summary and trace in $out/"
