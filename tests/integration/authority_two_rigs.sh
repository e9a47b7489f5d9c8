#!/usr/bin/env bash
# authority_two_rigs: a training centre runs two rigs side by side. Two launchers (two sessions,
# each with its own roster and keys) share one private network namespace AND one multicast
# group and port (the worst case: a room where someone forgot to give each rig its own group).
# Each rig must refuse the other's traffic by its session id and complete its own lift exactly
# as alone: both sessions OK, both physics-procs counting the other session's commands as
# kWrongSession, every console counting the other rig's world states as refused.
# Headless, no renderers, time scale 4 (two rigs share the two cores).
# usage: authority_two_rigs.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init authority_two_rigs "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
for r in 1 2; do
  rig_start "rig$r" - python3 "$RIG_SRC/tools/rig_launcher.py" --lcm-url "$url" --headless --no-render \
    --no-screenshots --time-scale 4 --timeout-s 220 --build-dir "$RIG_BIN" --out "$w/rig$r"
  sleep 0.5
done
for r in 1 2; do rig_wait "rig$r" 240 || { rig_fail "rig $r did not end"; rig_stop "rig$r"; }; done
for r in 1 2; do
  [[ "${RIG_RC[rig$r]}" == 0 ]] && rig_note "PASS: rig $r: session OK" || rig_fail "rig $r: launcher exit ${RIG_RC[rig$r]}"
  rig_check_lift_completed "$w/rig$r/physics_summary.json"
  rig_check "rig $r's physics refused the other session's commands (kWrongSession)" \
    's["rejected_by_reason"].get("kWrongSession", 0) > 100 and s["link_losses"] == 0' "$w/rig$r/physics_summary.json"
  for st in station-a station-b; do
    rig_check "rig $r's $st refused the other rig's world states" \
      's["channels"]["world_state"]["rejected"] > 100' "$w/rig$r/console_$st.json"
  done
done
id1="$(sed -n 's/^ *session_id: //p' "$w/rig1/roster.yaml")"
id2="$(sed -n 's/^ *session_id: //p' "$w/rig2/roster.yaml")"
[[ -n "$id1" && "$id1" != "$id2" ]] && rig_note "PASS: two sessions ($id1, $id2)" || rig_fail "the rigs did not get two sessions"
rig_finish
