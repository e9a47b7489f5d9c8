#!/usr/bin/env python3
"""console_figures_check.py SOURCE_DIR WORK_DIR: the checks of tests/integration/console_figures.sh.

WORK_DIR holds what the test ran: session.lcmlog (every world state rig-figures-feed published,
signed as physics), roster.yaml, scenario.yaml (the console's --scenario), and the console's
console_figures.png (--screenshot) and console_figures.txt (--dump-figures: the text of the same
frame, "PANEL | LABEL | TEXT", the world state's utime and step first).

(1) The world state the frame names is found in the log, and every figure the frame drew is
    computed here again from that world state and the scenario, from the message definitions
    (lcmtypes/*.lcm) and the console's documented rules (operator-console/README.md), not from
    the console's code: each number must equal the recomputed one to the digits shown (within
    half a unit of its last digit). Each figure must be there, under its full label or the
    brief one of a narrow panel. The check must tell the frame's world state from the ones just
    before and after it (the feed changes every state, its load speed by at least 2 mm/s): it is
    run on those too and must fail.
(2) The screenshot is the window's size, not blank, and the panels hold text pixels (near white)
    and the colours of what the figures say: the tail's negative tandem margin and EXCEEDED in
    red, its LMI warning bar amber, the own crane's LMI bar and claim green.
Prints one line per check and writes figures_check.json; exit 0 pass, 1 fail.
"""
import json
import math
import os
import re
import sys

import yaml

SRC, WORK = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SRC, "tools"))
sys.path.insert(0, os.path.join(SRC, "tests", "integration"))
import rig_lcmlog  # noqa: E402
import rig_trust  # noqa: E402
from png_vessel import read_png  # noqa: E402

G = 9.80665  # the console shows tonnes of mass at standard gravity
CONTROL = {0: "running", 1: "not armed", 2: "e-stop", 3: "held: link lost", 4: "free", 5: "dead-man released"}
RUN = {0: "running", 1: "paused", 2: "finished", 3: "stopped by the guard"}
NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?")

failures = 0
results = []


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    results.append({"ok": bool(ok), "check": what})
    failures += 0 if ok else 1


def deg(rad):
    return rad * 180.0 / math.pi


def tonnes(n):
    return n / G / 1000.0


def rotation(q):
    """Body-to-world matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def crane_figures(c, other, factor, own):
    """(label, brief label, numbers or exact text) of a crane's table; own: the own crane's panel."""
    hook, rated = tonnes(c["hook_load_n"]), tonnes(c["rated_capacity_n"])
    a, b = max(0.0, hook), max(0.0, tonnes(other["hook_load_n"]))
    derated = rated / factor
    margin = derated - hook
    f = [("Load moment indicator", None, [c["capacity_pct"], rated]),
         ("Hook load", None, [hook]),
         ("Load share", None, [100.0 * a / (a + b)]),
         ("Capacity (LMI)", "LMI", [c["capacity_pct"]])]
    if own:
        f.append(("Capacity now", "LMI now", [c["dynamic_capacity_pct"]]))
    f += [(f"Tandem cap. (chart / {factor:g})", "Tandem cap.", [derated]),
          ("Tandem margin", "Margin", [margin, 100.0 * margin / derated]),
          ("Boom angle", "Boom", [deg(c["boom_angle_rad"])]),
          ("Working radius", "Radius", [c["working_radius_m"]]),
          ("Slew", None, [deg(c["slew_rad"])]),
          ("Hook above ground", "Hook height", [c["hook_world_m"][2]]),
          ("Hoist rope", "Rope", [c["rope_length_m"]])]
    if not own:
        up = -c["rope_rate_m_s"]  # rope + pays out
        f.append(("Hoist speed (+ up)", "Hoist (+up)", [up if abs(up) >= 5e-4 else 0.0]))
    f += [("Cable angle from vertical", "Cable angle", [deg(c["cable_angle_rad"])]),
          ("Travel", None, [c["travel_m"]])]
    if own:
        f.append(("Slings tied", "Slings", [c["rigging_attached"]]))
        f.append(("Sling pull", None, [tonnes(x) for x in c["sling_tension_n"][:c["rigging_attached"]]]))
    f += [("Tandem check", "Tandem", "ok" if c["tandem_ok"] else "EXCEEDED"),
          ("Control", None, CONTROL[c["control_state"]]),
          ("Owner", None, c["owner_station"] or "(free)")]
    if c["lmi_blocked_mask"] == 0:
        f.append(("Blocked", None, "none"))
    return f


def nearest(ws, crane):
    """The console's "PART D m from OBSTACLE" for crane's parts (-1: the load), or None."""
    mine = [c for c in ws["clearances"] if c["crane_index"] == crane]
    if not mine:
        return None
    c = min(mine, key=lambda c: c["distance_m"])
    return c["part"].split("/", 1)[-1], c["distance_m"], c["nearest"]


def expected(ws, scenario, own_index):
    """{panel: [(label, brief, numbers | text)]} of the world state `ws`."""
    cranes = {c["crane_index"]: c for c in ws["cranes"]}
    own, partner = cranes[own_index], cranes[1 - own_index]
    factors = [cr["lmi"].get("tandem_factor", 1.2) for cr in scenario["cranes"]]
    out = {"own": crane_figures(own, partner, factors[own_index], True),
           "partner": crane_figures(partner, own, factors[1 - own_index], False)}
    out["own"] += [("crane", None, own["name"]), ("claim", None, "claimed by this station")]
    out["partner"].append(("crane", None, partner["name"]))
    # The load against its target: the foundation's top (centre + half its height), the load's
    # bottom centre (the cylinder's centre = centre of mass - R cog, half a length down its z).
    found = scenario["foundation"]
    top_z = found["center_m"][2] + 0.5 * found["size_m"][2]
    body = next(b for b in ws["bodies"] if b["kind"] == 3)
    r = rotation(body["quaternion_wxyz"])
    cog, half = scenario["load"]["cog_m"], 0.5 * scenario["load"]["length_m"]
    bottom = [body["position_m"][i] - sum(r[i][j] * cog[j] for j in range(3)) - r[i][2] * half for i in range(3)]
    wind = math.hypot(ws["wind_world_m_s"][0], ws["wind_world_m_s"][1])
    toward = deg(math.atan2(ws["wind_world_m_s"][1], ws["wind_world_m_s"][0])) % 360.0
    load = [("Tilt from horizontal", None, [deg(ws["load_tilt_rad"])]),
            ("Load above ground", "Above ground", [ws["load_clearance_m"]]),
            ("Above target (foundation)", "Above target", [ws["load_clearance_m"] - top_z]),
            ("To target (bottom centre)", "To target",
             [math.hypot(bottom[0] - found["center_m"][0], bottom[1] - found["center_m"][1])]),
            ("Load speed", None, [ws["load_speed_m_s"]]),
            ("Wind", None, [wind, toward] if wind >= 0.05 else "calm"),
            ("On supports", None, [100.0 * ws["load_supported_fraction"]]),
            ("Session", None, [ws["utime"] * 1e-6])]
    for label, brief, crane in (("Nearest to own crane", "Near crane", own_index), ("Nearest to load", "Near load", -1)):
        n = nearest(ws, crane)
        load.append((label, brief, ("nearest",) + n if n else "no clearance data"))
    out["load"] = load
    # Motion: operator sense (boom up = luff down, hoist up = rope in), display units, and where
    # each axis stops at its acceleration limit: this console sends no dead-man, so nothing it
    # asks is applied and a moving axis coasts.
    axes = scenario["cranes"][own_index]["axes"]
    motion = []
    for name, plus, unit, rate, key in (("travel", "fwd", "m", own["travel_rate_m_s"], "travel"),
                                        ("slew", "left", "deg", deg(own["slew_rate_rad_s"]), "slew"),
                                        ("boom", "up", "deg", -deg(own["luff_rate_rad_s"]), "luff"),
                                        ("hoist", "up", "m", -own["rope_rate_m_s"], "hoist")):
        a = axes[key]
        per = "m" if unit == "m" else "deg"
        vmax, accel = a[f"max_speed_{per}_s"], a[f"max_accel_{per}_s2"]
        shown = rate if abs(rate) >= 5e-4 else 0.0
        motion.append((f"{name} +{plus} max", None, [vmax]))
        motion.append((f"{name} +{plus} rate", None, [shown]))
        if shown == 0.0:
            motion.append((f"{name} +{plus} stop", None, "stopped"))
        else:
            motion.append((f"{name} +{plus} stop", None, ["COASTS", abs(rate) / accel, rate * abs(rate) / (2 * accel)]))
    out["motion"] = motion
    out["frame"] = [("station", None, f"station-a crane {own_index}")]
    return out


def matches(text, want):
    """'' if the drawn text is the expected figure to its shown digits, else why not."""
    if isinstance(want, str):
        return "" if text == want else f"'{text}', expected '{want}'"
    if want and want[0] == "nearest":
        _, part, dist, obstacle = want
        m = re.fullmatch(r"(\S+) (\d+\.\d+) m from (.+)", text)
        if not m or m[1] != part or m[3] != obstacle:
            return f"'{text}', expected '{part} {dist:.2f} m from {obstacle}'"
        want = [dist]
        text = m[2]
    if want and want[0] == "COASTS":
        if not text.startswith("COASTS "):
            return f"'{text}', expected COASTS"
        want = want[1:]
    shown = NUMBER.findall(text)
    if len(shown) != len(want):
        return f"'{text}': {len(shown)} numbers, expected {len(want)} ({want})"
    for s, x in zip(shown, want):
        decimals = len(s.split(".")[1]) if "." in s else 0
        if abs(float(s) - x) > 0.5 * 10 ** -decimals + 1e-9:
            return f"'{text}': {s} is not {x!r} to {decimals} decimals"
    return ""


def compare(drawn, want_by_panel):
    """[(panel, label, problem)] of every expected figure that is missing or wrong."""
    problems = []
    for panel, figures in want_by_panel.items():
        for label, brief, want in figures:
            text = drawn.get((panel, label), drawn.get((panel, brief)) if brief else None)
            if text is None:
                problems.append((panel, label, "not drawn"))
                continue
            why = matches(text, want)
            if why:
                problems.append((panel, label, why))
    return problems


# ---- the dump
rows = []
for line in open(os.path.join(WORK, "console_figures.txt")):
    if line.startswith("#") or not line.strip():
        continue
    parts = line.rstrip("\n").split(" | ", 2)
    if len(parts) != 3:
        check(False, f"a dump line has PANEL | LABEL | TEXT: {line.strip()[:80]}")
        continue
    rows.append(parts)
drawn = {}
for panel, label, text in rows:
    drawn.setdefault((panel, label), text)
check(len(rows) > 60, f"the dump holds the frame's text ({len(rows)} lines)")
head = re.fullmatch(r"utime_us (\d+) step (\d+) epoch (\d+) boot (-?\d+)", drawn.get(("frame", "world_state"), ""))
check(head is not None, f"the dump names its world state: {drawn.get(('frame', 'world_state'))}")
if head is None:
    sys.exit(1)
utime, step = int(head[1]), int(head[2])

# ---- the log and the scenario
decoder = rig_lcmlog.Decoder(roster=rig_trust.Roster(os.path.join(WORK, "roster.yaml")))
states = [m for _, ch, m in rig_lcmlog.messages(os.path.join(WORK, "session.lcmlog"), decoder, {"world_state"})
          if m.get("_sender") == "physics"]
at = [i for i, s in enumerate(states) if s["utime"] == utime and s["step"] == step]
check(len(at) == 1, f"the log holds that world state (sim {utime * 1e-6:.3f} s, step {step}) once, "
                    f"among {len(states)} signed by physics")
if len(at) != 1:
    sys.exit(1)
i = at[0]
check(0 < i < len(states) - 1, f"it is not the first or last logged state ({i} of {len(states)}): the "
                               "console drew while states kept coming")
scenario = yaml.safe_load(open(os.path.join(WORK, "scenario.yaml")))["scenario"]
factors = [c["lmi"]["tandem_factor"] for c in scenario["cranes"]]
check(factors[0] != factors[1] and scenario["load"]["cog_m"][2] != 0.0,
      f"the test's scenario has a tandem factor per crane {factors} and an off-centre centre of mass "
      f"{scenario['load']['cog_m']}: a mix-up shows")

# ---- (1) the figures against the world state
want = expected(states[i], scenario, 0)
problems = compare(drawn, want)
total = sum(len(f) for f in want.values())
for panel, label, why in problems:
    print(f"     {panel} | {label}: {why}")
check(not problems, f"{total - len(problems)} of {total} figures drawn equal the recomputed ones to their digits")
for j, side in ((i - 1, "before"), (i + 1, "after")):
    wrong = compare(drawn, expected(states[j], scenario, 0)) if 0 <= j < len(states) else []
    check(len(wrong) >= 1, f"the same check on the world state just {side} fails ({len(wrong)} figures differ, "
                           f"e.g. {wrong[0][1] if wrong else '-'}): it tells the drawn state from its neighbours")
active = [t for p, l, t in rows if p == "events" and l == "active"]
check(any(t == f"LMI warning: {a['text']}" for a in states[i]["alarms"] for t in active),
      f"the active alarm is listed: {active}")
views = [t for p, l, t in rows if p == "top view" and l == "crane"]
check(sorted(views) == ["main (own)", "tail"], f"the top view names both cranes, the own one marked: {views}")
check(drawn.get(("frame", "size_px")) == "1280x720", f"the frame is 1280x720: {drawn.get(('frame', 'size_px'))}")

# ---- (2) the screenshot
width, height, channels, pixels = read_png(os.path.join(WORK, "console_figures.png"))
check((width, height) == (1280, 720), f"the screenshot is the window, {width}x{height}")


def count(x0, y0, x1, y1, test):
    n = 0
    for y in range(max(0, y0), min(y1, height)):
        row = pixels[y]
        for x in range(max(0, x0), min(x1, width)):
            p = row[x * channels:x * channels + 3]
            n += test(p[0], p[1], p[2])
    return n


colours = {bytes(pixels[y][x * channels:x * channels + 3]) for y in range(0, height, 8) for x in range(0, width, 8)}
check(len(colours) > 40, f"not blank: {len(colours)} colours on an 8 px grid")
white = lambda r, g, b: min(r, g, b) > 170 and max(r, g, b) - min(r, g, b) < 40  # noqa: E731
left, middle = int(0.3 * width), int(0.7 * width)
for name, box in (("own crane", (0, 40, left, height - 60)), ("partner crane", (left, height // 2, middle, height - 60)),
                  ("load and session", (middle, 0, width, int(0.45 * height)))):
    n = count(*box, white)
    check(n > 800, f"the {name} panel {box} holds text pixels ({n} near white)")
red = count(left, height // 2 - 80, middle, height - 60, lambda r, g, b: r > 190 and g < 70 and b < 70)
check(red > 150, f"the partner's negative tandem margin and EXCEEDED are red ({red} px; its LMI bar's 100 % mark "
                 "alone is about 40)")
amber = count(left, height // 2 - 120, middle, height - 60, lambda r, g, b: r > 220 and 140 < g < 190 and b < 50)
check(amber > 500, f"the partner's LMI bar is amber, a warning ({amber} px)")
green = count(0, 0, left, 200, lambda r, g, b: r < 90 and g > 160 and b < 100)
check(green > 2000, f"the own crane's LMI bar (ok at 63 %) and 'claimed by this station' are green ({green} px)")

json.dump({"world_state": {"utime_us": utime, "step": step, "index": i, "logged": len(states)},
           "problems": problems, "checks": results}, open(os.path.join(WORK, "figures_check.json"), "w"), indent=1)
sys.exit(1 if failures else 0)
