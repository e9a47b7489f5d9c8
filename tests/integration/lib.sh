# tests/integration/lib.sh: shared fixtures of the rig's multi-process integration tests.
# Source it from a test script (bash); every helper is bounded in time.
#
# Set-up
#   rig_init TEST_NAME BIN_DIR       RIG_SRC (repository), RIG_WORK (fresh folder under the build
#                                    tree), RIG_PHYSICS / RIG_CONSOLE / RIG_RENDER / RIG_HOSTILE
#                                    (binaries under BIN_DIR = the CMake build tree), RIG_SCENARIO,
#                                    RIG_PLAN, RIG_RESUME_PLAN (env RIG_TEST_PLAN /
#                                    RIG_TEST_RESUME_PLAN override the plans), the cleanup trap
#   rig_require_root                 exit 77 (skip) unless root
#   rig_in_private_netns "$0" ARGS   re-exec the test in a private namespace of its own
#                                    (tools/netns/run_private.sh: loopback only); exit 77 if none
#   rig_lan_up                       tools/netns/lan.sh up (exit 77 if that fails); the LAN is
#                                    torn down by the cleanup trap, also on failure or signal
#   rig_make_session URL [EXTRA...]  a fresh session with rig-keys (EXTRA: more ID:ROLE[:CRANE]
#                                    members): RIG_ROSTER (also copied to
#                                    $RIG_WORK/roster.yaml) and RIG_KEYS (a temporary folder
#                                    outside the repository, removed by the cleanup trap)
#   rig_id MEMBER                    "--roster $RIG_ROSTER --key $RIG_KEYS/MEMBER.key"
# Processes (bookkeeping in RIG_PID / RIG_RC, output in $RIG_WORK/NAME.log)
#   rig_start NAME HOST CMD...       CMD in the background, in lan.sh host HOST (rig-phys,
#                                    rig-sta-a, rig-sta-b, rig-inst) or "-" for this namespace. The process is
#                                    SIGKILLed if this shell dies (setpriv --pdeathsig), so that a
#                                    killed test leaves nothing running. It runs at nice $RIG_NICE
#                                    (default -10): the rig keeps wall-clock deadlines (500 ms
#                                    watchdog, 1 s console link timeout) and the tests share the
#                                    machine with builds; a starved physics-proc or console would
#                                    fail a test for reasons that are not the rig's.
#   rig_start_physics_last NAME HOST CMD...   rig_start after 1.5 s (stations first)
#   rig_alive NAME                   true while it runs
#   rig_wait NAME TIMEOUT_S          wait for it to exit: 0 and RIG_RC[NAME] set, 1 on timeout
#   rig_wait_lift PHYSICS T CONSOLE...  wait up to T s for physics-proc to end the lift (fails
#                                    early once all the consoles are gone)
#   rig_stop NAME [GRACE_S]          SIGINT, up to GRACE_S (5) s, then SIGKILL; sets RIG_RC[NAME]
#   rig_kill9 NAME                   SIGKILL now (a crashed station); RIG_RC[NAME] = 137
# Checks
#   rig_fail MSG / rig_note MSG      print (FAIL: counts a failure, the test exits 1 at the end)
#   rig_check "DESCRIPTION" PY_EXPR [JSON_FILE]   evaluates a python expression with `s` = the
#                                    JSON file's contents; prints PASS/FAIL with the values
#   rig_check_lift_completed SUMMARY physics summary: lift_ended, not exploded, tilt within 2 deg
#                                    of 90, set-down error < 0.2 m, tail released
#   rig_check_console STATION RC SUMMARY [PLAN]   a scripted console did not fail its plan
#   rig_lcmlog ARGS...               tools/rig_lcmlog.py (the LCM log reader: channels, world
#                                    states, hold latency, owners, wait-sim; see its header)
#   rig_finish                       exit 0 if no check failed, else 1
# Shell state: RIG_URL_LAN (ttl=1, lan.sh routes it), RIG_URL_PRIVATE (ttl=0, loopback only).

readonly RIG_URL_LAN="udpm://239.255.76.67:7667?ttl=1"
readonly RIG_URL_PRIVATE="udpm://239.255.76.67:7667?ttl=0"
declare -A RIG_PID=() RIG_RC=()
RIG_FAILURES=0
RIG_LAN_UP=0
RIG_START_S=$(date +%s.%N)
RIG_NICE="${RIG_NICE:--10}"
[[ "$(id -u)" -eq 0 ]] || RIG_NICE=0  # raising priority needs root

rig_note() { echo "[$(rig_elapsed)] $*"; }
rig_fail() { echo "[$(rig_elapsed)] FAIL: $*"; RIG_FAILURES=$((RIG_FAILURES + 1)); }
rig_elapsed() { awk -v a="$RIG_START_S" -v b="$(date +%s.%N)" 'BEGIN { printf "%6.1f s", b - a }'; }
rig_now_us() { echo $(( $(date +%s%N) / 1000 )); }

rig_init() {
  local name="$1" bin="$2"
  RIG_SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  RIG_BIN="$(cd "$bin" && pwd)"
  RIG_WORK="$RIG_BIN/tests/integration/work/$name"
  RIG_PHYSICS="$RIG_BIN/physics-proc/physics-proc"
  RIG_CONSOLE="$RIG_BIN/operator-console/operator-console"
  RIG_RENDER="$RIG_BIN/render-proc/render-proc"
  RIG_HOSTILE="$RIG_BIN/libs/transport/tools/hostile-sender"
  RIG_KEYGEN="$RIG_BIN/libs/transport/tools/rig-keys"
  RIG_SCENARIO="$RIG_SRC/configs/tailing_lift.yaml"
  # RIG_TEST_PLAN / RIG_TEST_RESUME_PLAN: run the tests with other plans (default: the repository's).
  RIG_PLAN="${RIG_TEST_PLAN:-$RIG_SRC/configs/plans/tailing_lift.yaml}"
  RIG_RESUME_PLAN="${RIG_TEST_RESUME_PLAN:-$RIG_SRC/configs/plans/tailing_lift_resume_main.yaml}"
  RIG_LAN="$RIG_SRC/tools/netns/lan.sh"
  local b
  for b in "$RIG_PHYSICS" "$RIG_CONSOLE" "$RIG_RENDER" "$RIG_HOSTILE" "$RIG_KEYGEN"; do
    [[ -x "$b" ]] || { echo "FAIL: $b is not built"; exit 1; }
  done
  command -v lcm-logger >/dev/null || { echo "FAIL: lcm-logger not found (Debian liblcm-bin)"; exit 1; }
  command -v setpriv >/dev/null || { echo "SKIP: no setpriv (util-linux)"; exit 77; }
  rm -rf "$RIG_WORK"
  mkdir -p "$RIG_WORK"
  trap rig_cleanup EXIT
  trap 'rig_fail "interrupted by a signal"; exit 1' INT TERM HUP
}

RIG_KEYS=""
RIG_OLD_KEYS=()
rig_make_session() {
  local url="$1" extra=() spec
  shift
  for spec in "$@"; do extra+=(--extra-member "$spec"); done
  [[ -n "$RIG_KEYS" ]] && RIG_OLD_KEYS+=("$RIG_KEYS")  # a second session: delete both at the end
  RIG_KEYS="$(mktemp -d /tmp/crane-rig-keys-XXXXXX)"
  "$RIG_KEYGEN" new-session --out "$RIG_KEYS" --lcm-url "$url" "${extra[@]}" >/dev/null ||
    { rig_fail "rig-keys new-session failed"; exit 1; }
  RIG_ROSTER="$RIG_KEYS/roster.yaml"
  cp "$RIG_ROSTER" "$RIG_WORK/roster.yaml"
  rig_note "session $(sed -n 's/^ *session_id: //p' "$RIG_ROSTER") (keys in $RIG_KEYS)"
}

rig_id() { echo "--roster $RIG_ROSTER --key $RIG_KEYS/$1.key"; }

rig_require_root() {
  [[ "$(id -u)" -eq 0 ]] || { echo "SKIP: needs root (network namespaces)"; exit 77; }
}

rig_in_private_netns() {
  local script="$1"
  shift
  if [[ "${RIG_TEST_IN_PRIVATE_NETNS:-}" == "1" ]]; then
    return 0
  fi
  local runner
  runner="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/tools/netns/run_private.sh"
  if ! "$runner" true 2>/dev/null; then
    echo "SKIP: cannot create a private network namespace here"
    exit 77
  fi
  RIG_TEST_IN_PRIVATE_NETNS=1 exec "$runner" bash "$script" "$@"
}

rig_lan_up() {
  local out
  if ! out="$("$RIG_LAN" up 2>&1)"; then
    echo "SKIP: lan.sh up failed: $out"
    exit 77
  fi
  eval "$out"
  export RIG_LAN_ID
  RIG_LAN_UP=1
  rig_note "LAN $RIG_LAN_ID up: $("$RIG_LAN" list | tr '\n' ' ')"
}

rig_start() {
  local name="$1" host="$2"
  shift 2
  local -a prefix=()
  if [[ "$host" != "-" ]]; then
    prefix=(ip netns exec "${RIG_LAN_ID}-$host")
  fi
  # ip netns exec, nice and setpriv all exec: $! is the process itself (kill -9 hits it).
  "${prefix[@]}" nice -n "$RIG_NICE" setpriv --pdeathsig KILL -- "$@" >"$RIG_WORK/$name.log" 2>&1 </dev/null &
  RIG_PID[$name]=$!
  local where=""
  [[ "$host" != "-" ]] && where=" in $host"
  rig_note "started $name (pid ${RIG_PID[$name]}$where): $*"
}

# Starts physics-proc (same arguments as rig_start) after the stations had 1.5 s to subscribe.
# Why last: a scripted console that joins after the plan's first relative goto (main and tail
# hoist delta_m -1.0 at sim 2 s, 0.25 s wall at time scale 8, 0.17 s at 12) follows its partner's goto from a
# different starting point, and its plan-wide `reached` wait then never comes true.
rig_start_physics_last() {
  sleep 1.5
  rig_start "$@"
}

rig_alive() {  # a zombie (exited, not yet reaped) counts as exited
  local pid="${RIG_PID[$1]:-}" stat
  [[ -n "$pid" && -z "${RIG_RC[$1]:-}" ]] || return 1
  read -r stat 2>/dev/null <"/proc/$pid/stat" || return 1
  stat="${stat##*) }"
  [[ "${stat:0:1}" != "Z" ]]
}

rig_reap() {  # collects the exit status of an exited process
  local name="$1" rc=0
  [[ -n "${RIG_RC[$name]:-}" ]] && return 0
  wait "${RIG_PID[$name]}" 2>/dev/null || rc=$?
  RIG_RC[$name]=$rc
  rig_note "$name exited with $rc"
}

rig_wait() {
  local name="$1" timeout_s="$2"
  local deadline_us=$(( $(rig_now_us) + timeout_s * 1000000 ))
  while (( $(rig_now_us) < deadline_us )); do
    if ! rig_alive "$name"; then
      rig_reap "$name"
      return 0
    fi
    sleep 0.1
  done
  return 1
}

# rig_wait_lift PHYSICS TIMEOUT_S CONSOLE...: waits for physics-proc to end the lift; gives up
# early (status 1) once every console has exited and physics-proc has not ended within 10 s of
# that (a failed plan leaves the load where it is).
rig_wait_lift() {
  local physics="$1" timeout_s="$2" name
  shift 2
  local start_us deadline_us all_gone_us=0
  start_us=$(rig_now_us)
  deadline_us=$((start_us + timeout_s * 1000000))
  while (($(rig_now_us) < deadline_us)); do
    if ! rig_alive "$physics"; then
      rig_reap "$physics"
      return 0
    fi
    local any=0
    for name in "$@"; do rig_alive "$name" && any=1; done
    if ((any == 0)); then
      ((all_gone_us == 0)) && all_gone_us=$(rig_now_us)
      if (($(rig_now_us) - all_gone_us > 10000000)); then
        rig_fail "every console has exited and $physics did not end the lift"
        return 1
      fi
    fi
    sleep 0.2
  done
  rig_fail "$physics did not end the lift within $timeout_s s"
  return 1
}

rig_stop() {
  local name="$1" grace="${2:-5}"
  [[ -n "${RIG_PID[$name]:-}" ]] || return 0
  if rig_alive "$name"; then
    kill -INT "${RIG_PID[$name]}" 2>/dev/null || true
    if ! rig_wait "$name" "$grace"; then
      rig_note "$name did not stop within $grace s: SIGKILL"
      kill -KILL "${RIG_PID[$name]}" 2>/dev/null || true
    fi
  fi
  rig_reap "$name"
}

rig_kill9() {
  local name="$1"
  kill -KILL "${RIG_PID[$name]}"
  rig_reap "$name"
}

rig_cleanup() {
  local rc=$? name
  trap - INT TERM HUP
  for name in "${!RIG_PID[@]}"; do
    if rig_alive "$name"; then rig_stop "$name" 3; fi
  done
  [[ -n "$RIG_KEYS" ]] && rm -rf "$RIG_KEYS" "${RIG_OLD_KEYS[@]}"
  if ((RIG_LAN_UP)); then
    "$RIG_LAN" down || true
    RIG_LAN_UP=0
    rig_note "LAN $RIG_LAN_ID down"
  fi
  # Keep the work folder for a post-mortem on failure; on success drop the large session log.
  if ((rc == 0)); then
    rm -f "$RIG_WORK"/*.lcmlog
  else
    rig_note "logs kept in $RIG_WORK"
  fi
  exit "$rc"
}

rig_check() {
  local what="$1" expr="$2" file="${3:-}"
  local out
  if out="$(python3 - "$expr" "$file" <<'PY'
import json, sys
expr, path = sys.argv[1], sys.argv[2]
s = json.load(open(path)) if path else None
ok = bool(eval(expr, {"s": s, "abs": abs, "min": min, "max": max, "len": len, "all": all, "any": any}))
print("ok" if ok else "no")
sys.exit(0 if ok else 1)
PY
)"; then
    rig_note "PASS: $what"
  else
    rig_fail "$what ($expr ${file:+in $file}: $out)"
  fi
}

rig_lcmlog() { python3 "$RIG_SRC/tools/rig_lcmlog.py" "$@"; }

# Asserts on a physics-proc summary that the scripted lift completed.
rig_check_lift_completed() {
  local summary="$1"
  [[ -s "$summary" ]] || { rig_fail "no physics summary $summary"; return; }
  python3 - "$summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
tail = [c for c in s["cranes"] if c["name"] == "tail"]
print(f"  physics: lift_ended={s['lift_ended']} exploded={s['exploded']} sim {s['sim_time_s']:.1f} s "
      f"in {s['wall_time_s']:.1f} s wall, tilt {s['load']['final_tilt_deg']:.2f} deg, "
      f"set-down error {s['load']['set_down_error_m']:.3f} m, tail released at "
      f"{tail[0]['released_at_s'] if tail else 'n/a'} s, collisions {s['collisions']}, overruns {s['overruns']}, "
      f"link losses {s['link_losses']}, rejected packets {s['rejected_packets']}, "
      f"commands rejected {s['commands_rejected']}")
PY
  rig_check "physics-proc ended the lift by itself" 's["lift_ended"] is True' "$summary"
  rig_check "not exploded" 's["exploded"] is False' "$summary"
  rig_check "final tilt within 2 deg of 90" 'abs(s["load"]["final_tilt_deg"] - 90) < 2' "$summary"
  rig_check "set-down error < 0.2 m" 's["load"]["set_down_error_m"] < 0.2' "$summary"
  rig_check "tail crane released its rigging" \
    '([c for c in s["cranes"] if c["name"] == "tail"][0]["released_at_s"] or 0) > 0' "$summary"
}

# rig_check_console STATION RC SUMMARY [PLAN]: asserts that a scripted console ran its plan
# without failing: exit 0 (plan finished), or exit 5 (stopped unfinished) once its plan had
# passed the plan's last `load_supported_above` wait, i.e. the vessel had landed: physics-proc
# ends the lift 1 s (sim) after the vessel stands on its supports, which may come before the
# plan's last steps (pay out, stop, settle), and without world states those never complete.
# Never 4 (plan failed) or a crash.
rig_check_console() {
  local station="$1" rc="$2" summary="$3" plan="${4:-$RIG_PLAN}"
  if [[ ! -s "$summary" ]]; then
    rig_fail "$station console wrote no summary (exit $rc)"
    return
  fi
  local landed
  landed="$(python3 - "$plan" <<'PY'
import re, sys
steps = [line for line in open(sys.argv[1]) if re.match(r"\s*- \{", line)]
print(max((i for i, line in enumerate(steps) if "load_supported_above" in line), default=len(steps) - 1))
PY
)"
  python3 - "$summary" "$landed" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
p = s.get("plan", {})
print(f"  {s['station_id']} console: exit {s['exit_code']} ({s['exit_reason']}), plan step {p.get('next_step')}/"
      f"{p.get('steps')} (landed after step {sys.argv[2]}), commands sent {s['commands_sent']}, world states "
      f"{s['world_states_received']}, rejected packets {s['rejected_packets']}, physics link losses "
      f"{s['physics_link_losses']}")
PY
  rig_check "$station console: plan finished, or stopped after the vessel landed (exit $rc)" \
    "($rc == 0 and s['plan']['finished']) or ($rc == 5 and not s['plan']['failed'] and s['plan']['next_step'] > $landed)" \
    "$summary"
}

rig_finish() {
  if ((RIG_FAILURES > 0)); then
    rig_note "$RIG_FAILURES check(s) failed"
    exit 1
  fi
  rig_note "all checks passed"
  exit 0
}
