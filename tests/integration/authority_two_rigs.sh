#!/usr/bin/env bash
# (also: each session folder re-runs identically with physics-proc --resimulate FOLDER)
# authority_two_rigs: a training centre runs two rigs side by side. Two launchers (two sessions,
# each with its own roster and keys) share one private network namespace AND one multicast
# group and port (the worst case: a room where someone forgot to give each rig its own group).
# Each rig must refuse the other's traffic by its session id and complete its own lift exactly
# as alone: both sessions OK, both physics-procs counting the other session's commands as
# kWrongSession, every console counting the other rig's world states as refused.
# Headless, no renderers, time scale 12 (two rigs share the two cores).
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
    --no-screenshots --time-scale 12 --timeout-s 220 --build-dir "$RIG_BIN" --out "$w/rig$r"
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
# Each session folder is evidence on its own: physics-proc --resimulate takes the scenario and the
# roster from its session.json and re-runs the lift from the journal in its log (which also holds
# the other rig's traffic, refused as another session's).
# Both at once (one core each): the two re-runs are independent.
for r in 1 2; do
  rig_start "resimulate$r" - "$RIG_PHYSICS" --resimulate "$w/rig$r" --summary "$w/rig$r/resimulate.json"
done
for r in 1 2; do
  rig_wait "resimulate$r" 120 || { rig_fail "rig $r's re-simulation did not end"; rig_stop "resimulate$r"; }
  rc="${RIG_RC[resimulate$r]:-1}"
  cat "$w/resimulate$r.log"
  live=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$w/rig$r/physics_summary.json")
  if ((rc == 0)) && grep -q "final state hash $live" "$w/resimulate$r.log"; then
    rig_note "PASS: rig $r's session re-runs identically from its folder (hash $live)"
  else
    rig_fail "rig $r's session did not re-run identically from its folder (exit $rc, live hash $live)"
  fi
done
rig_finish
