#!/usr/bin/env bash
# evidence_debrief: the debrief of a recorded session (tools/rig_debrief.py). One private network
# namespace, a signed session at time scale 12, both scripted consoles running the tailing lift for
# about 16 s of wall time (lift-off through the tailing to near vertical), recorded by lcm-logger.
# Then the debrief of the folder: its numbers (each crane's peak hook load and when, the largest
# tilt, the events and their times) against the log read here with rig_lcmlog; six figures; the
# strip of key moments rendered by render-proc from the log (lift-off, 30 and 60 deg: each at the
# first world state of the log where it is true, each picture showing the orange vessel); the
# page as a headless Chromium shows it (the screenshot stays in the test's folder: page.png) not
# blank; a log damaged in the middle and one cut short each give exit 2, a red banner and a
# report of the part before the damage.
# The statics curve (tools/rig_statics.py, the scenario's drawing): at the quasi-static states
# the recorded main crane's share of the hook loads lies within 0.3 % points of the statics with
# the hoist lines' lean measured from the log (measured over five sessions: 0.06 to 0.08 at worst,
# near the end of the record at 66 deg), within 2.5 % points of the plumb-rope statics (measured:
# 1.76 to 1.91, the leans' effect grows with tilt) and further than 0.3 from it somewhere; the
# statics of a drawing with the CoG 1 m toward the top misses the measured-lean tolerance at every
# quasi-static state (by 2.4 % points or more).
# usage: evidence_debrief.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init evidence_debrief "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
DEBRIEF=/usr/bin/python3  # Debian's, with python3-matplotlib
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" --headless \
    --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s 60 --summary "$w/console_station-$s.json"
done
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 12 --summary "$w/physics_summary.json" $(rig_id physics)
rig_lcmlog wait-sim "$w/session.lcmlog" 190 --timeout-s 60 >/dev/null || rig_fail "sim never reached 190 s"
for name in console_a console_b physics; do rig_stop "$name"; done
rig_stop logger

$DEBRIEF "$RIG_SRC/tools/rig_debrief.py" "$w" -o "$w/debrief" --build-dir "$RIG_BIN" --scenario "$RIG_SCENARIO" \
  >"$w/debrief.log" 2>&1
rc=$?
cat "$w/debrief.log"
rig_check "the debrief of the whole log ends with exit 0" "$rc == 0"
timeout 60 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1200,2600 \
  --screenshot="$w/page.png" "file://$w/debrief/index.html" >"$w/chromium.log" 2>&1 ||
  rig_fail "headless Chromium could not take the page's screenshot (chromium.log)"

# A what-if: the recorded session re-run to sim 40 s (identical), then the main crane's big hoist
# at half the stick (tests/integration/plans/what_if_slow_main.yaml) to the end, headless. The
# shipped lift sets down by about 445 s of sim; hoisting at half the rate must end later.
"$RIG_PHYSICS" --resimulate "$w/session.lcmlog" --scenario "$RIG_SCENARIO" --roster "$RIG_ROSTER" --from 40 \
  --plan "$RIG_SRC/tests/integration/plans/what_if_slow_main.yaml" --summary "$w/what_if.json" --no-progress \
  >"$w/what_if.log" 2>&1
rc=$?
cat "$w/what_if.log"
rig_check "the what-if from sim 40 s completes its plan (exit 0)" "$rc == 0"
grep -q "re-ran identically to sim 40.000 s" "$w/what_if.log" || rig_fail "the what-if did not start from an identical re-run"
python3 - "$w/what_if.json" <<'PY' || rig_fail "what-if summary checks"
import json, sys
s = json.load(open(sys.argv[1]))
ok = s["what_if"]["continued_from_s"] == 40.0 and s["plan"]["completed"]
end = s["sim_time_s"]
print(f"what-if: from {s['what_if']['continued_from_s']} s, ended at sim {end:.1f} s, set-down error {s['load']['set_down_error_m']:.3f} m")
sys.exit(0 if ok and end > 500.0 and s["load"]["set_down_error_m"] < 0.5 else 1)
PY
# The same with a heavier vessel: the re-run diverges before 40 s and no what-if runs (exit 6).
sed -e "s|scene: scenes/|scene: $RIG_SRC/configs/scenes/|" -e "s|mass_kg: 120000.0|mass_kg: 121200.0|" \
  "$RIG_SCENARIO" >"$w/heavier.yaml"
"$RIG_PHYSICS" --resimulate "$w/session.lcmlog" --scenario "$w/heavier.yaml" --roster "$RIG_ROSTER" --from 40 \
  --plan "$RIG_SRC/tests/integration/plans/what_if_slow_main.yaml" --no-progress >"$w/what_if_heavier.log" 2>&1
rc=$?
cat "$w/what_if_heavier.log"
rig_check "a what-if on a session that does not re-run identically stops at the divergence (exit 6)" "$rc == 6"

# Damaged copies: 64 bytes overwritten at 60 % of the log; the log cut at half its length.
size=$(stat -c %s "$w/session.lcmlog")
mkdir -p "$w/damaged" "$w/truncated"
cp "$w/session.lcmlog" "$w/damaged/session.lcmlog"
printf 'X%.0s' $(seq 64) | dd of="$w/damaged/session.lcmlog" bs=1 seek=$((size * 6 / 10)) conv=notrunc status=none
head -c $((size / 2)) "$w/session.lcmlog" >"$w/truncated/session.lcmlog"
for d in damaged truncated; do
  cp "$w/roster.yaml" "$w/$d/"
  $DEBRIEF "$RIG_SRC/tools/rig_debrief.py" "$w/$d" >"$w/$d/debrief.log" 2>&1
  echo "$d: exit $? ($(tail -n 1 "$w/$d/debrief.log"))" >>"$w/damage.txt"
done
cat "$w/damage.txt"

$DEBRIEF - "$RIG_SRC/tools" "$w" "$RIG_SCENARIO" >"$w/debrief_check.txt" 2>&1 <<'PY'
import json, math, os, sys
sys.path.insert(0, sys.argv[1])
import matplotlib.image
import rig_lcmlog, rig_statics, rig_trust
w = sys.argv[2]
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
data = json.load(open(w + "/debrief/data.json"))
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(w + "/roster.yaml"))
states, events = [], []
for ts, ch, m in rig_lcmlog.messages(w + "/session.lcmlog", d, {"world_state", "events"}):
    if m.get("_sender") != "physics":
        continue
    (states if ch == "world_state" else events).append(m)
states = [s for s in states if s["run_state"] in (0, 1, 2)]
for i, c in enumerate(data["cranes"]):
    peak = max(states, key=lambda s: s["cranes"][i]["hook_load_n"])
    check(abs(c["peak_hook_load_kN"] - peak["cranes"][i]["hook_load_n"] / 1000) < 1e-9 and
          abs(c["peak_hook_load_sim_s"] - peak["utime"] * 1e-6) < 1e-9,
          f"{c['name']}: peak hook load {c['peak_hook_load_kN']:.1f} kN at {c['peak_hook_load_sim_s']:.2f} s, as in the log")
check(abs(data["max_tilt_deg"] - max(math.degrees(s["load_tilt_rad"]) for s in states)) < 1e-9,
      f"largest tilt {data['max_tilt_deg']:.2f} deg, as in the log")
check(data["max_tilt_deg"] > 60, "the session recorded the tailing (tilt above 60 deg)")
reported = {(round(e["sim_time_s"], 6), e["text"]) for e in data["events"]}
logged = {(round(e["utime"] * 1e-6, 6), e["text"]) for e in events}
check(logged and logged <= reported, f"all {len(logged)} events of the log are in the report with their times")
for name in ("loads", "tilt", "cables", "mismatch", "plan", "timeline"):
    path = f"{w}/debrief/{name}.png"
    check(os.path.isfile(path) and os.path.getsize(path) > 5000, f"{name}.png written ({os.path.getsize(path) if os.path.isfile(path) else 0} bytes)")
page = matplotlib.image.imread(w + "/page.png")
rgb = (page[:, :, :3] * 255).astype(int)
colours = len({tuple(p) for p in rgb[::7, ::7].reshape(-1, 3)})
check(page.shape[0] >= 2000 and colours > 200, f"Chromium's screenshot {page.shape[1]}x{page.shape[0]} shows the plots ({colours} colours)")
html = open(w + "/debrief/index.html").read()
check(all(f"{n}.png" in html for n in ("loads", "tilt", "cables", "mismatch", "plan", "timeline")), "the page shows every figure")
strip = {m["label"]: m for m in data["snapshots"]}
tied = lambda s: all(c["rigging_attached"] > 0 for c in s["cranes"])
first = {"lift-off": next((s for s in states if tied(s) and s["load_supported_fraction"] < 0.1), None),
         "30 deg": next((s for s in states if math.degrees(s["load_tilt_rad"]) >= 30), None),
         "60 deg": next((s for s in states if math.degrees(s["load_tilt_rad"]) >= 60), None)}
for label, s in first.items():
    m = strip.get(label)
    check(m is not None and s is not None and abs(m["sim_time_s"] - s["utime"] * 1e-6) < 1e-9,
          f"key moment {label} at sim {m['sim_time_s'] if m else None} s, the log's first such state "
          f"{s['utime'] * 1e-6 if s else None} s")
    img = matplotlib.image.imread(f"{w}/debrief/{m['file']}") if m and m["file"] else None
    orange = 0 if img is None else int(((img[:, :, 0] > 0.5) & (img[:, :, 1] > 0.25 * img[:, :, 0]) &
                                        (img[:, :, 1] < 0.65 * img[:, :, 0]) & (img[:, :, 2] < 0.25 * img[:, :, 0])).sum())
    check(orange > 200, f"its picture ({m['file'] if m else None}) shows the vessel ({orange} orange px)")
check("tail release" not in strip and "set-down" not in strip, "moments the session never reached are not drawn")
check(all(m["file"] and m["file"] in html for m in data["snapshots"]), "the page shows the strip")
# The statics curve against the recorded share (see the header for the tolerances).
TOL_LEANING, TOL_PLUMB = 0.003, 0.025  # of the share (0.3 and 2.5 % points)
st = data["statics"]
check(st["error"] is None, f"the debrief drew the statics curve of {st['scenario']} ({st['error']})")
if st["error"] is None:
    drawing = rig_statics.drawing_from_scenario(sys.argv[3])
    two = [s for s in states if len(s["cranes"]) >= 2]  # as the debrief reads them
    again = rig_statics.compare(two, drawing)
    check(st["quasi_static_states"] == again["quasi_static_states"] > 300 and st["tilt_range_deg"][0] < 10 and
          st["tilt_range_deg"][1] > 60, f"statics: {st['quasi_static_states']} quasi-static states from tilt "
          f"{st['tilt_range_deg'][0]:.1f} to {st['tilt_range_deg'][1]:.1f} deg, as recomputed from the log")
    worst = {k: max(abs(p["recorded"] - p[k]) for p in again["points"]) for k in ("plumb", "leaning")}
    check(all(abs(abs(st["largest_deviation"][k]["share"]) - worst[k]) < 1e-12 for k in worst),
          f"data.json's largest deviations {[st['largest_deviation'][k]['share'] for k in worst]} are the log's")
    lean = st["largest_deviation"]["leaning"]
    check(worst["leaning"] <= TOL_LEANING, f"recorded share within {100 * TOL_LEANING:g} % points of the statics with "
          f"the measured rope lean: {100 * worst['leaning']:.3f} at worst (tilt {lean['tilt_deg']:.1f} deg, sim "
          f"{lean['sim_time_s']:.1f} s)")
    check(TOL_LEANING < worst["plumb"] <= TOL_PLUMB, f"within {100 * TOL_PLUMB:g} % points of the plumb-rope statics, "
          f"and beyond {100 * TOL_LEANING:g}: {100 * worst['plumb']:.3f} at worst (the leans matter)")
    x, y, z = drawing.cog_load_m
    wrong = rig_statics.compare(two, drawing.moved(cog_load_m=(x, y, z + 1.0)))
    least = min(abs(p["recorded"] - p["leaning"]) for p in wrong["points"])
    check(least > TOL_LEANING, f"a drawing with the CoG 1 m toward the top misses by {100 * least:.2f} % points or "
          f"more at every quasi-static state (tolerance {100 * TOL_LEANING:g})")
    check("Statics of the vessel&#x27;s drawing" in html and f"{100 * lean['share']:+.2f} % points" in html,
          "the page gives the largest deviations under the tilt figure")
full_s = data["sim_time_s"]
for damage in ("damaged", "truncated"):
    line = next(l for l in open(w + "/damage.txt") if l.startswith(damage))
    part = json.load(open(f"{w}/{damage}/debrief/data.json"))
    banner = "The log is damaged or incomplete" in open(f"{w}/{damage}/debrief/index.html").read()
    # Cut short: less sim time. Damaged in the middle: the damaged message is named and left out.
    cut = part["sim_time_s"] < full_s if damage == "truncated" else \
        ("damaged" in (part["log_problem"] or "") and part["world_states"] <= data["world_states"])
    check("exit 2" in line and banner and part["sim_time_s"] > 0 and cut and part["log_problem"],
          f"{damage} log: exit 2, a banner, {part['world_states']} of {data['world_states']} world states up to sim "
          f"{part['sim_time_s']:.1f} s of {full_s:.1f} s ({part['log_problem']})")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/debrief_check.txt"
((status == 0)) || rig_fail "debrief checks failed (debrief_check.txt)"
rig_finish
