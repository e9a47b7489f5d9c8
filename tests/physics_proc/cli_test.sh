#!/usr/bin/env bash
# physics-proc --headless from the command line: bad files give a clear error naming the file and
# key and a non-zero exit; the shipped plan completes and two runs give the same state_hash.
# usage: cli_test.sh PHYSICS_PROC SOURCE_DIR WORK_DIR
set -u
proc=$1 src=$2 work=$3
mkdir -p "$work"
fail=0
check() {  # check NAME EXPECTED_EXIT PATTERN -- command...
  local name=$1 want=$2 pattern=$3; shift 4
  local out rc
  out=$(timeout 280 "$@" 2>&1); rc=$?
  if [[ $rc -ne $want ]] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: exit $rc (want $want), output:"; echo "$out" | tail -5; fail=1
  else
    echo "ok   $name"
  fi
}
sed 's/max_speed_m_s: 0.15/max_speed_m_s: -3/' "$src/configs/tailing_lift.yaml" > "$src/configs/cli_bad_speed_test.yaml"
trap 'rm -f "$src/configs/cli_bad_speed_test.yaml"' EXIT
check missing-args 2 "usage" -- "$proc"
check unknown-flag 2 "unknown argument '--frobnicate'" -- "$proc" --headless --frobnicate
check missing-file 1 "nope.yaml: cannot open the file" -- "$proc" --headless --scenario "$work/nope.yaml" --plan "$work/nope.yaml"
check bad-value 1 "cli_bad_speed_test.yaml:[0-9]+: key 'scenario.cranes\[0\].axes.hoist.max_speed_m_s': value -3 is outside the allowed range" -- \
  "$proc" --headless --scenario "$src/configs/cli_bad_speed_test.yaml" --plan "$src/configs/plans/tailing_lift.yaml"
check bad-broad-phase 1 "broad phase" -- "$proc" --headless --scenario "$src/configs/tailing_lift.yaml" \
  --plan "$src/configs/plans/tailing_lift.yaml" --broad-phase octree
for run in 1 2; do
  check "full-lift-$run" 0 "" -- "$proc" --headless --no-progress --scenario "$src/configs/tailing_lift.yaml" \
    --plan "$src/configs/plans/tailing_lift.yaml" --summary "$work/summary_$run.json"
done
python3 - "$work/summary_1.json" "$work/summary_2.json" <<'PY' || fail=1
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
keys = ["sim_time_s", "steps", "wall_time_s", "real_time_factor", "exploded", "max_joint_error_m", "state_hash",
        "collisions"]
missing = [k for k in keys if k not in a] + [k for k in ["final_tilt_deg", "set_down_error_m"] if k not in a["load"]]
for c in a["cranes"]:
    missing += [k for k in ["name", "max_hook_load_kN", "max_capacity_pct", "lmi_blocked_s"] if k not in c]
assert not missing, f"summary lacks {missing}"
assert a["state_hash"] == b["state_hash"], (a["state_hash"], b["state_hash"])
assert not a["exploded"] and abs(a["load"]["final_tilt_deg"] - 90) < 2 and a["load"]["set_down_error_m"] < 0.2
print("ok   summary fields, identical state_hash", a["state_hash"])
PY
exit $fail
