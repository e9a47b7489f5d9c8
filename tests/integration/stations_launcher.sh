#!/usr/bin/env bash
# stations_launcher: the launcher tells the truth (tools/rig_launcher.py, headless, one private
# network namespace):
#   - a YAML typo in the scenario: the message with file:line and the key reaches the terminal,
#     naming the process that said it, and the verdict is not OK (exit != 0);
#   - a failed child: a plan with a bad crane name makes both consoles fail at start: each is
#     named with its own words, the verdict is not OK;
#   - two launchers at once with the default folder: two session folders, each with its own log;
#   - a lift that ends off its target (the shipped lift, set down about 0.1 m off, judged against
#     --max-set-down-error-m 0.01): the verdict is FAILED with the reason and the error in m,
#     exit != 0, and the progress lines (sim time, phase, tilt, loads) came during the session.
# usage: stations_launcher.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init stations_launcher "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
launch() {  # launch NAME ARGS...: the launcher, headless, its terminal output in NAME.out
  local name="$1"
  shift
  timeout 120 python3 "$RIG_SRC/tools/rig_launcher.py" --lcm-url "$url" --headless --no-render --no-screenshots \
    --build-dir "$RIG_BIN" --timeout-s 60 "$@" >"$w/$name.out" 2>&1
}

# 1. A typo in the scenario (line 11: rope_piecess).
sed -e "s|scene: scenes/|scene: $RIG_SRC/configs/scenes/|" -e "s|rope_pieces: 10|rope_piecess: 10|" \
  "$RIG_SCENARIO" >"$w/typo.yaml"
line=$(grep -n "rope_piecess" "$w/typo.yaml" | cut -d: -f1)
launch typo --scenario "$w/typo.yaml" --out "$w/typo"
rc=$?
cat "$w/typo.out"
rig_check "a scenario typo: the launcher exits non-zero" "$rc != 0"
# The consoles read the scenario too and fail first; physics-proc may be stopped before it says it.
grep -Eq "(console_station-a|console_station-b|physics-proc) said: .*typo.yaml:$line: .*rope_piecess" "$w/typo.out" &&
  rig_note "PASS: the message (typo.yaml:$line, the key) reaches the terminal, with who said it" ||
  rig_fail "no message with typo.yaml:$line and the key on the terminal"
grep -q "session FAILED" "$w/typo.out" && rig_note "PASS: the verdict says FAILED" || rig_fail "no FAILED verdict"

# 2. A plan naming a crane that does not exist: the consoles fail at start.
sed -e "s|crane: tail, action: tie|crane: boom, action: tie|" "$RIG_PLAN" >"$w/bad_plan.yaml"
launch badplan --plan "$w/bad_plan.yaml" --out "$w/badplan"
rc=$?
cat "$w/badplan.out"
rig_check "a failing console: the launcher exits non-zero" "$rc != 0"
for s in station-a station-b; do
  grep -q "console_$s said: .*bad_plan.yaml" "$w/badplan.out" &&
    rig_note "PASS: console_$s is named with its own words" || rig_fail "console_$s's failure is not on the terminal"
done
grep -q "session OK" "$w/badplan.out" && rig_fail "the verdict says OK with failed consoles"

# 3. Two launchers at once, default session folders (session-<stamp>[-N] under $RIG_OUT_ROOT,
#    a folder of this test's own instead of the checkout's out/).
export RIG_OUT_ROOT="$w/out"
launch twin1 --scenario "$w/typo.yaml" &
p1=$!
launch twin2 --scenario "$w/typo.yaml" &
p2=$!
wait "$p1" "$p2"
new=$(ls -d "$RIG_OUT_ROOT"/session-* 2>/dev/null)
count=$(echo "$new" | grep -c .)
rig_check "two launchers at once: two session folders ($(echo $new))" "$count == 2"
for d in $new; do
  [[ -s "$d/launcher.log" ]] && rig_note "PASS: $d has its own launcher.log" || rig_fail "$d has no launcher.log"
done
unset RIG_OUT_ROOT

# 4. The whole lift, judged against a tighter target than it meets.
launch offtarget --time-scale 12 --timeout-s 100 --max-set-down-error-m 0.01 --out "$w/offtarget"
rc=$?
grep -v "^\[ *[0-9]*%\]" "$w/offtarget.out" | tail -12
rig_check "a lift set down off its target: the launcher exits non-zero" "$rc != 0"
grep -q "lift COMPLETED" "$w/offtarget.out" || rig_fail "the lift itself did not complete (the check needs it to)"
grep -Eq "NOT OK: set-down error 0\.[0-9]{3} m above 0\.01 m" "$w/offtarget.out" &&
  rig_note "PASS: the reason names the set-down error in m against the target" || rig_fail "no set-down reason"
grep -q "session FAILED" "$w/offtarget.out" && rig_note "PASS: the verdict says FAILED" || rig_fail "no FAILED verdict"
grep -q "session OK" "$w/offtarget.out" && rig_fail "the verdict says OK for a lift off its target"
grep -q "NOT OK: set-down error" "$w/offtarget/summary.txt" && grep -q "session FAILED" "$w/offtarget/summary.txt" &&
  rig_note "PASS: summary.txt holds the verdict and its reasons" || rig_fail "summary.txt lacks the verdict"
grep -Eq "progress: sim +[0-9.]+ s .*\| tailing \| tilt from horizontal" "$w/offtarget.out" &&
  rig_note "PASS: progress lines during the session" || rig_fail "no progress line with the tailing phase"
rig_finish
