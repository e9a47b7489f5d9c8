#!/usr/bin/env python3
"""human_check.py LOG PHASES SCENARIO: the checks of human_keyboard.sh on its session log.

PHASES: lines "NAME DOWN_US UP_US" (wall microseconds, the same clock as lcm-logger's
timestamps: just before the key press, and that plus the hold time xdotool keeps the key down). The axis limits come from physics_summary.json beside the
log (physics-proc writes the limits the session ran with). Every check prints PASS or FAIL with
its figures; exit 1 if any failed. Stdlib only.

Reference for a motion: a stick held at full deflection for D seconds drives an axis whose speed
ramps at `a` toward `v` (AxisController): it accelerates for min(D, v/a), cruises, and after the
release decelerates at `a` to rest. The distance of that trapezoid (or triangle) is what the
joint must travel, within 10 %; D is taken from the commands physics received (first to last
message with the stick over by the consoles' send times, plus one 20 ms period), and D must match the key's held time
within 0.15 s (the key reaches the console's 4 ms poll, and its commands, at once and at 50 Hz,
with jitter).
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import rig_lcmlog  # noqa: E402

COMMAND_PERIOD_S = 0.02
FAILURES = []

# (phase, station, crane index, stick field, axis, joint field, sign of the joint change per
# stick +, stick value held)
MOTIONS = [
    ("main_slew_left", "station-a", 0, "slew_left", "slew", "slew_rad", +1, +1.0),
    ("main_hoist_up", "station-a", 0, "hoist_up", "hoist", "rope_length_m", -1, +1.0),
    ("main_boom_up", "station-a", 0, "boom_up", "luff", "luff_rad", -1, +1.0),
    ("tail_slew_right", "station-b", 1, "slew_left", "slew", "slew_rad", +1, -1.0),
    ("tail_hoist_down", "station-b", 1, "hoist_up", "hoist", "rope_length_m", -1, -1.0),
    ("tail_boom_down", "station-b", 1, "boom_up", "luff", "luff_rad", -1, -1.0),
]
JOINTS = ("travel_m", "slew_rad", "luff_rad", "rope_length_m")


def check(ok, text):
    print(f"{'PASS' if ok else 'FAIL'}: {text}")
    if not ok:
        FAILURES.append(text)


def trapezoid(duration_s, v_max, accel):
    """Distance of an axis driven at full stick for duration_s and then released."""
    t_up = min(duration_s, v_max / accel)
    v_peak = accel * t_up
    return 0.5 * accel * t_up ** 2 + v_peak * (duration_s - t_up) + v_peak ** 2 / (2 * accel)


def limits(summary, crane_index, axis):
    a = summary["cranes"][crane_index]["axes"][axis]
    if axis in ("slew", "luff"):
        return a["max_speed_deg_s"] * 3.141592653589793 / 180, a["max_accel_deg_s2"] * 3.141592653589793 / 180
    return a["max_speed_m_s"], a["max_accel_m_s2"]


def joint_at(states, t_us, crane_index, field):
    """The joint in the last world state logged at or before t_us."""
    best = None
    for ts, ws in states:
        if ts > t_us:
            break
        best = ws
    return None if best is None else best["cranes"][crane_index][field]


def crane_state_at(states, t_us, crane_index):
    best = None
    for ts, ws in states:
        if ts > t_us:
            break
        best = ws
    return None if best is None else best["cranes"][crane_index]


def main():
    log, phases_file, _scenario = sys.argv[1:4]
    summary = json.load(open(os.path.join(os.path.dirname(log), "physics_summary.json")))
    phases = {}
    for line in open(phases_file):
        name, down, up = line.split()
        phases[name] = (int(down), int(up))
    decoder = rig_lcmlog.Decoder()
    states, commands = [], []
    for ts, channel, msg in rig_lcmlog.messages(log, decoder, {"world_state", "operator_command"}):
        (states if channel == "world_state" else commands).append((ts, msg))
    check(len(states) > 1000 and len(commands) > 1000,
          f"the log holds world states ({len(states)}) and operator commands ({len(commands)})")

    for name, station, crane, stick, axis, joint, sign, value in MOTIONS:
        down, up = phases[name]
        # The console's own send time (utime, wall clock, signed with the message), not the
        # logger's receive time: a logger that the display's load delays must not shorten a hold.
        held = [c["utime"] for ts, c in commands
                if c["station_id"] == station and c["crane_index"] == crane and c["dead_man"]
                and abs(c[stick] - value) < 1e-3 and down - 200000 < c["utime"] < up + 1500000]
        if not held:
            check(False, f"{name}: no command from {station} with {stick} = {value:+.0f}")
            continue
        d_cmd = (held[-1] - held[0]) * 1e-6 + COMMAND_PERIOD_S
        d_key = (up - down) * 1e-6
        # A loaded display server hands the key to the window late (0.6 s seen with two software
        # renderers on two cores): the command then starts and ends that much later.
        latency = (held[0] - down) * 1e-6
        check(-0.2 < latency < 1.0, f"{name}: the first command {latency * 1e3:.0f} ms after the key went down "
              "(under 1 s)")
        check(abs(d_cmd - d_key) < 0.15,
              f"{name}: command held {d_cmd:.3f} s for a key held {d_key:.3f} s (within 0.15 s)")
        v_max, accel = limits(summary, crane, axis)
        expected = trapezoid(d_cmd, v_max, accel) * value * sign
        settle_us = held[-1] + int((min(d_cmd * accel, v_max) / accel + 0.6) * 1e6)
        before = joint_at(states, held[0] - 20000, crane, joint)
        after = joint_at(states, settle_us, crane, joint)
        moved = after - before
        check(abs(moved - expected) <= 0.10 * abs(expected),
              f"{name}: {joint} moved {moved:+.5f}, trapezoid for {d_cmd:.3f} s at v {v_max:.5f}, a {accel:.5f} "
              f"gives {expected:+.5f} (within 10 %)")
        rate_field = {"slew_rad": "slew_rate_rad_s", "luff_rad": "luff_rate_rad_s",
                      "rope_length_m": "rope_rate_m_s", "travel_m": "travel_rate_m_s"}[joint]
        check(abs(crane_state_at(states, settle_us, crane)[rate_field]) < 1e-9,
              f"{name}: {joint} at rest once the ramp is over")
        other = 1 - crane
        still = all(abs(joint_at(states, settle_us, other, j) - joint_at(states, held[0] - 20000, other, j)) < 1e-9
                    for j in JOINTS)
        check(still, f"{name}: the other crane ({other}) did not move")

    # 2. Interlock: nothing moves from the re-grip until S is released and pressed again.
    release, _ = phases["main_interlock"][1], None
    regrip, s_up = phases["main_interlock_regrip"]
    stopped = release + 1500000  # the first hoist (1 s) has ramped down by then
    r0 = joint_at(states, stopped, 0, "rope_length_m")
    r1 = joint_at(states, s_up, 0, "rope_length_m")
    check(regrip - release > 1500000, "the dead-man was released for more than 1.5 s")
    check(abs(r1 - r0) < 1e-6, f"interlock: rope {r0:.5f} -> {r1:.5f} m from the re-grip with S held "
                               f"until S was released (no motion)")
    # Up to 0.3 s before the release was timed: the xdotool call itself takes a while.
    masks = [ws["cranes"][0]["interlock_mask"] for ts, ws in states if regrip + 200000 < ts < s_up - 300000]
    check(masks and all(m & (1 << 3) for m in masks), "interlock: the hoist bit was published while S was held")
    down, up = phases["main_after_interlock"]
    r2, r3 = joint_at(states, down, 0, "rope_length_m"), joint_at(states, up + 1500000, 0, "rope_length_m")
    check(r3 - r2 > 0.05, f"after the interlock: S again moves the hoist ({r2:.4f} -> {r3:.4f} m)")

    # 3. E-stop.
    estop, end = phases["main_estop_window"]
    s_hoist, u_hoist = phases["main_estop_hoist"]
    short_down, short_up = phases["main_reset_short"]
    long_down, long_up = phases["main_reset_long"]
    latched = [ws["cranes"][0] for ts, ws in states if estop < ts < long_down + 900000]
    check(latched and all(c["control_state"] == 2 for c in latched),
          f"e-stop latched through a second press, a release and a re-claim ({len(latched)} world states)")
    check(latched and all(c["e_stop_station"] == "station-a" for c in latched), "e-stop shows who pressed it")
    owners = {c["owner_station"] for c in latched}
    check("" in owners and "station-a" in owners, f"the claim was released and taken again meanwhile ({owners})")
    r4, r5 = joint_at(states, s_hoist, 0, "rope_length_m"), joint_at(states, u_hoist + 500000, 0, "rope_length_m")
    check(abs(r5 - r4) < 1e-6, f"e-stop: SPACE + W moved nothing ({r4:.5f} -> {r5:.5f} m)")
    after_short = crane_state_at(states, short_up + 300000, 0)
    check(after_short["control_state"] == 2, "BACKSPACE held 0.5 s did not reset the e-stop")
    after_long = crane_state_at(states, long_up + 300000, 0)
    check(after_long["control_state"] == 1,
          f"BACKSPACE held 1.5 s reset it; the crane is then not armed (control_state {after_long['control_state']})")
    down, up = phases["main_after_reset"]
    r6, r7 = joint_at(states, down, 0, "rope_length_m"), joint_at(states, up + 1500000, 0, "rope_length_m")
    check(r6 - r7 > 0.05, f"after the reset and re-arm W hoists again ({r6:.4f} -> {r7:.4f} m)")

    # 4. Closing station-b releases its claim: its own release message, not the watchdog.
    close, end = phases["tail_closed"]
    events = [(ts, m["text"]) for ts, channel, m in rig_lcmlog.messages(log, decoder, {"events"})
              if close < ts < end + 1000000]
    released = [ts for ts, text in events if text == "station-b released tail"]
    lost = [text for ts, text in events if text.startswith("link to station-b lost")]
    check(bool(released), "closing station-b's console sent the release of the tail crane")
    check(not lost, f"... and the watchdog had nothing to do ({lost})")
    after = [ws["cranes"][1] for ts, ws in states if released and released[0] < ts < end]
    check(after and all(c["owner_station"] == "" and c["control_state"] == 4 for c in after),
          "the tail crane is free once station-b closed")

    # A console whose window loop the display server starved sends neutral sticks (and then waits
    # for the sticks to come back to neutral): say so beside any failure it explains.
    folder = os.path.dirname(log)
    for name in sorted(os.listdir(folder)):
        if name.startswith("console") and name.endswith(".log"):
            for line in open(os.path.join(folder, name), errors="replace"):
                if "window loop" in line:
                    print(f"note: {name}: {line.strip()}")
    print(f"{len(FAILURES)} check(s) failed" if FAILURES else "all checks passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
