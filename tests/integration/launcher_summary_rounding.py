#!/usr/bin/env python3
"""launcher_summary_rounding.py SOURCE_DIR: the launcher's launcher_summary.json is for people,
like physics-proc's and the consoles' summaries (libs/assessment/summary_precision.h): each float
to its key's unit (_m 0.001, _deg 0.01, _s 0.001, _pct 0.01, score 0.1), halves away from zero,
no -0.0, None ("never") and the rest as they are. Exit 0 pass, 1 fail."""
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
import rig_launcher  # noqa: E402

failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1


r = rig_launcher.round_half_away
check(r(0.125, 2) == 0.13 and r(-0.125, 2) == -0.13, "0.125 -> 0.13, -0.125 -> -0.13 (Python's round() gives 0.12)")
check(r(2.5, 0) == 3.0 and r(-2.5, 0) == -3.0, "2.5 -> 3 (not to even)")
check(r(0.49999999999999994, 0) == 0.0, "just under a half rounds down")
check(r(15.999999999999995, 3) == 16.0, "15.999999999999995 -> 16.0")
check(r(123456.0, -2) == 123500.0, "to hundreds")

# What Launcher.report() writes (its keys), from raw figures.
result = {"stop_reason": "lift ended", "role": "all", "children": {"physics-proc": 0, "console_station-a": 0},
          "physics": {"lift_ended": True, "exploded": False, "final_tilt_deg": 89.98765432,
                      "set_down_error_m": 0.10712345678, "assessment_score": 87.25, "sim_time_s": 458.49900000000002,
                      "not_ok": []},
          "recording_failure": {"wall_s": 12.3, "recorded_until_sim_s": 40.016999999999996, "reason": "x",
                                "action": "continue"},
          "peak_main_share": None, "slew_deg": -1.4e-14, "ok": True}
people = rig_launcher.for_people(result)
p = people["physics"]
check(p["final_tilt_deg"] == 89.99 and p["set_down_error_m"] == 0.107 and p["sim_time_s"] == 458.499,
      f"deg to 0.01, m to 0.001, s to 0.001: {p['final_tilt_deg']}, {p['set_down_error_m']}, {p['sim_time_s']}")
check(p["assessment_score"] == 87.3, f"score to 0.1, half away from zero: {p['assessment_score']}")
check(people["recording_failure"]["recorded_until_sim_s"] == 40.017, "the recording's end to 1 ms")
check(people["peak_main_share"] is None and people["ok"] is True and people["children"] == result["children"],
      "None, booleans and integers as they are")
text = json.dumps(people, indent=1)
check("-0.0" not in text, "no signed zero")
long = re.findall(r"-?\d+\.\d{4,}", text)
check(not long, f"no number with 4 or more decimals in the written text: {long}")
check(result["physics"]["final_tilt_deg"] == 89.98765432, "the launcher's own figures are not changed")
sys.exit(1 if failures else 0)
