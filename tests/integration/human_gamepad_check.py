#!/usr/bin/env python3
"""human_gamepad_check.py LOG MAPPING PHYSICS_SUMMARY: the checks of human_gamepad.sh.

The expected stick values are computed here from the mapping file's numbers with the shaping
of operator-console/console/input_mapping.h (deadzone rescale, then expo y = (1-e) x + e x^3,
then the sign), written out again rather than taken from the console: a console that shaped or
signed an axis wrongly, or a mapping that SDL's game-controller layer did not honour, fails.
The mapping's axis lines are read with a pattern (flow maps, one axis a line, as shipped):
stdlib only.
"""
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import rig_lcmlog  # noqa: E402

FAILURES = []


def check(ok, text):
    print(f"{'PASS' if ok else 'FAIL'}: {text}")
    if not ok:
        FAILURES.append(text)


def read_mapping(path):
    axes = {}
    for line in open(path):
        m = re.match(r"\s*(\w+):\s*\{control:\s*(\w+),\s*sign:\s*(-?1),\s*deadzone:\s*([\d.]+),\s*expo:\s*([\d.]+)\}",
                     line)
        if m:
            axes[m.group(1)] = {"control": m.group(2), "sign": int(m.group(3)), "deadzone": float(m.group(4)),
                                "expo": float(m.group(5))}
    return axes


def shaped(raw, binding):
    raw = round(raw * 32767) / 32767.0  # SDL carries the axis as a 16-bit value
    dz, expo = binding["deadzone"], binding["expo"]
    if abs(raw) <= dz:
        return 0.0
    x = (abs(raw) - dz) / (1 - dz) * (1 if raw > 0 else -1)
    return binding["sign"] * ((1 - expo) * x + expo * x ** 3)


def trapezoid(duration_s, v_max, accel):
    t_up = min(duration_s, v_max / accel)
    v_peak = accel * t_up
    return 0.5 * accel * t_up ** 2 + v_peak * (duration_s - t_up) + v_peak ** 2 / (2 * accel)


def runs(commands, field):
    """Maximal runs of equal non-zero `field` values: [(value, first_ts, last_ts, [commands])]."""
    out = []
    for ts, c in commands:
        v = c[field]
        if out and out[-1][0] == v and v != 0:
            out[-1][2] = ts
            out[-1][3].append((ts, c))
        elif v != 0:
            out.append([v, ts, ts, [(ts, c)]])
    return out


def joint_at(states, t_us, field):
    best = None
    for ts, ws in states:
        if ts > t_us:
            break
        best = ws
    return best["cranes"][0][field]


def main():
    log, mapping_file, summary_file = sys.argv[1:4]
    mapping = read_mapping(mapping_file)
    check(set(mapping) >= {"hoist_up", "slew_left"}, f"mapping axes read: {sorted(mapping)}")
    summary = json.load(open(summary_file))
    axes = summary["cranes"][0]["axes"]
    decoder = rig_lcmlog.Decoder()
    states, commands = [], []
    for ts, channel, msg in rig_lcmlog.messages(log, decoder, {"world_state", "operator_command"}):
        if channel == "world_state":
            states.append((ts, msg))
        elif msg["station_id"] == "station-a":
            commands.append((ts, msg))
    check(commands and states, f"{len(commands)} commands and {len(states)} world states logged")
    first_claim = next((i for i, (_, c) in enumerate(commands) if c["claim"]), None)
    check(first_claim is not None and first_claim > 10,
          f"the console claimed only when y was pressed (first claim in command {first_claim})")

    hoist = runs(commands, "hoist_up")
    slew = runs(commands, "slew_left")
    want_up = shaped(0.8, mapping["hoist_up"])
    want_down = shaped(-0.8, mapping["hoist_up"])
    want_after = shaped(-0.5, mapping["hoist_up"])
    want_slew = shaped(-1.0, mapping["slew_left"])
    values = [round(r[0], 4) for r in hoist]
    check(len(hoist) == 3, f"three hoist deflections ({values}): up, down under the e-stop, down after the reset")
    if len(hoist) != 3 or len(slew) != 1:
        check(False, f"slew deflections: {[round(r[0], 4) for r in slew]}")
        return finish()
    check(abs(hoist[0][0] - want_up) < 1e-4, f"left stick back 0.8 -> hoist_up {hoist[0][0]:+.4f} "
                                             f"(mapping gives {want_up:+.4f})")
    check(abs(slew[0][0] - want_slew) < 1e-4, f"left stick left 1.0 -> slew_left {slew[0][0]:+.4f} "
                                              f"(mapping gives {want_slew:+.4f}: sign -1)")
    check(abs(hoist[1][0] - want_down) < 1e-4, f"left stick forward 0.8 -> hoist_up {hoist[1][0]:+.4f} "
                                               f"(mapping gives {want_down:+.4f})")
    check(abs(hoist[2][0] - want_after) < 1e-4, f"left stick forward 0.5 -> hoist_up {hoist[2][0]:+.4f} "
                                                f"(mapping gives {want_after:+.4f})")
    check(all(c["dead_man"] for _, c in hoist[0][3] + slew[0][3]), "the right shoulder held the dead-man")

    # Motions: the joint travels the ramp's distance for the fraction of full speed commanded.
    for name, run, field, v_max, accel, sign in (
            ("hoist up", hoist[0], "rope_length_m", axes["hoist"]["max_speed_m_s"], axes["hoist"]["max_accel_m_s2"], -1),
            ("slew left", slew[0], "slew_rad", axes["slew"]["max_speed_deg_s"] * 3.141592653589793 / 180,
             axes["slew"]["max_accel_deg_s2"] * 3.141592653589793 / 180, +1)):
        value, first, last, _ = run
        d = (last - first) * 1e-6 + 0.02
        check(abs(d - 2.0) < 0.15, f"{name}: the stick was over for {d:.3f} s (timeline: 2.0 s, within 0.15 s)")
        speed = abs(value) * v_max
        expected = sign * (1 if value > 0 else -1) * trapezoid(d, speed, accel)
        settle = last + int((speed / accel + 0.6) * 1e6)
        moved = joint_at(states, settle, field) - joint_at(states, first - 20000, field)
        check(abs(moved - expected) <= 0.10 * abs(expected),
              f"{name}: {field} moved {moved:+.5f}, ramp at {abs(value):.4f} of full speed gives {expected:+.5f} "
              f"(within 10 %)")

    # E-stop from the back button holds the crane against the stick; start held resets it.
    estop = [ts for ts, c in commands if c["e_stop"]]
    check(bool(estop), "the back button sent the e-stop")
    _, first, last, _ = hoist[1]
    states_in = [ws["cranes"][0] for ts, ws in states if first < ts < last]
    check(states_in and all(c["control_state"] == 2 for c in states_in), "e-stop latched while the stick was over")
    r0, r1 = joint_at(states, first, "rope_length_m"), joint_at(states, last + 500000, "rope_length_m")
    check(abs(r1 - r0) < 1e-6, f"under the e-stop the stick moved nothing ({r0:.5f} -> {r1:.5f} m)")
    resets = [ts for ts, c in commands if c["e_stop_reset"]]
    check(bool(resets) and resets[0] > last + 1200000,
          "a 0.3 s press of start reset nothing; held 1.5 s it sent the e-stop reset")
    _, first, last, _ = hoist[2]
    r2, r3 = joint_at(states, first - 20000, "rope_length_m"), joint_at(states, last + 1000000, "rope_length_m")
    check(r3 - r2 > 0.05, f"after the reset the stick hoists down again ({r2:.4f} -> {r3:.4f} m)")
    return finish()


def finish():
    print(f"{len(FAILURES)} check(s) failed" if FAILURES else "all checks passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
