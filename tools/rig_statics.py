#!/usr/bin/python3
"""rig_statics.py: the main crane's share of the two hook loads that rigid-body statics predicts
for the tandem tailing lift, from the vessel's drawing; the debrief's reference (tilt.png).

    rig_statics.py SCENARIO.yaml [--tilt-deg T ...]   the plumb-rope shares at each tilt

The model (as in tests/physics/tailing_statics_test.cc). Off its supports, the vessel with its
hook blocks and spreader is one free body. On it act the vessel's weight W at its centre of mass
G (the drawing's CoG in the load frame), each crane's rigging weight (hook block and spreader
bar) and half its hoist rope's weight, and each rope's pull T_c along its boom tip -> hook chord,
passed to the vessel at the crane's lugs (P_c: the mean of the crane's lugs; the main crane's two
trunnions lie symmetrically about the lift plane, so their mean point carries their moment). In
the lift plane (the vertical plane through the vessel's axis; s horizontal toward the vessel's
top, v up), with rope c's unit direction e_c = (sin lean_c, cos lean_c), R_c = rigging_c +
rope_c / 2 and d = P_main - P_tail, moments about the tail lug give

    T_main (d_s cos lean_main - d_v sin lean_main) = R_main d_s + W (G_s - P_tail_s)

and moments about the main lugs give T_tail the same way (main and tail swapped). Each hook load
(the rope's tension at the boom tip, what the LMI reads) is |T_c e_c + rope_c / 2 up|, and the
main crane's share is H_main / (H_main + H_tail). With plumb ropes this is lever arms alone: the
main crane carries W (G_s - P_tail_s) / (P_main_s - P_tail_s) of the vessel, plus its rigging
and rope. The third equation (vertical balance) is not used; 1 - the two vessel shares' sum
(Shares.closure) checks that the leans fit together.

Assumptions: a rigid vessel, moving slowly enough that inertia is negligible (only quasi-static
states are compared, see quasi_static); no wind; the vessel tilts about the horizontal axis
across its lift plane without rolling about its own axis (the load frame of the scenario files:
z along the axis tail -> top, x straight down when it lies at tilt 0); each rope a straight line
along its chord plus half its weight hung at the hook (tests/physics/fidelity_helpers.h: first
order in rope weight / tension). Inputs are the scenario file and what a world state reports
(tilt, boom tip and hook positions, rope paid out, the vessel's pose): nothing of the simulation.
The statics needs PyYAML to read a scenario (Debian: python3-yaml); the rest is stdlib.
"""
import argparse
import bisect
import math
import sys

G_DEFAULT = 9.80665  # m/s^2, the scenario's default (libs/physics/scenario.h)
MAIN, TAIL = 0, 1  # crane indices: the scenario's order, the world state's cranes[]

# Quasi-static states (quasi_static): all of these hold in every world state within
# QUASI_STATIC_WINDOW_S either side. The CoG's acceleration is taken from central differences of
# the logged positions over ACCEL_BASE_S either side; 0.01 m/s^2 is an inertial force of 0.1 % of
# the weight. The window keeps out a bounce's turning points, where a lone state reads still.
QUASI_STATIC_WINDOW_S = 1.0
ACCEL_BASE_S = 0.5
MAX_COG_ACCEL_M_S2 = 0.01
MAX_SUPPORTED_FRACTION = 1e-3  # of the vessel's weight on its saddles or foundation
QUASI_STATIC_RULE = (f"both cranes' slings all tied, under {100 * MAX_SUPPORTED_FRACTION:g} % of the vessel's weight on "
                     f"its supports and its centre of mass accelerating at under {MAX_COG_ACCEL_M_S2:g} m/s^2 (from "
                     f"the logged positions over +-{ACCEL_BASE_S:g} s), in every world state within "
                     f"+-{QUASI_STATIC_WINDOW_S:g} s")


class Drawing:
    """What the statics needs of a scenario: the vessel's drawing and the riggings' masses.

    vessel_mass_kg: the vessel alone. cog_load_m and lug_load_m[c] (the mean of crane c's lugs):
    load frame, m. lug_count[c]: crane c's slings (a state with fewer tied is not compared).
    rigging_mass_kg[c]: hook block + spreader bar. rope_kg_per_m[c]: all falls of the hoist line.
    Index MAIN (0) is the main crane, TAIL (1) the tail crane."""

    def __init__(self, vessel_mass_kg, cog_load_m, lug_load_m, rigging_mass_kg, rope_kg_per_m=(0.0, 0.0),
                 lug_count=(1, 1), gravity_m_s2=G_DEFAULT):
        self.vessel_mass_kg = float(vessel_mass_kg)
        self.cog_load_m = tuple(float(v) for v in cog_load_m)
        self.lug_load_m = tuple(tuple(float(v) for v in p) for p in lug_load_m)
        self.rigging_mass_kg = tuple(float(m) for m in rigging_mass_kg)
        self.rope_kg_per_m = tuple(float(m) for m in rope_kg_per_m)
        self.lug_count = tuple(int(n) for n in lug_count)
        self.gravity_m_s2 = float(gravity_m_s2)
        if self.vessel_mass_kg <= 0 or len(self.cog_load_m) != 3 or len(self.lug_load_m) != 2 or \
                any(len(p) != 3 for p in self.lug_load_m) or len(self.rigging_mass_kg) != 2:
            raise ValueError("a drawing needs a positive vessel mass, a 3-vector CoG and two cranes' lugs and riggings")

    def moved(self, cog_load_m=None, lug_load_m=None):
        """A copy with another CoG or other lugs (load frame, m): a deliberately wrong drawing."""
        return Drawing(self.vessel_mass_kg, cog_load_m or self.cog_load_m, lug_load_m or self.lug_load_m,
                       self.rigging_mass_kg, self.rope_kg_per_m, self.lug_count, self.gravity_m_s2)

    def as_json(self):
        return {"vessel_mass_kg": self.vessel_mass_kg, "cog_load_m": list(self.cog_load_m),
                "lug_load_m": {"main": list(self.lug_load_m[MAIN]), "tail": list(self.lug_load_m[TAIL])},
                "rigging_mass_kg": list(self.rigging_mass_kg), "rope_kg_per_m": list(self.rope_kg_per_m)}


def drawing_from_scenario(path):
    """The Drawing of scenario file `path` (configs/*.yaml; its cranes[0] the main crane). Raises
    ValueError naming the file and the field when something it needs is missing, ImportError
    without PyYAML, OSError when the file cannot be read."""
    import yaml
    with open(path) as f:
        doc = yaml.safe_load(f)
    try:
        s = doc["scenario"]
        load = s["load"]
        lugs = {lug["name"]: lug["position_m"] for lug in load["lugs"]}
        cranes = s["cranes"]
        if len(cranes) != 2:
            raise ValueError(f"{path}: scenario.cranes: the statics of a tandem lift needs two cranes, found {len(cranes)}")
        mean, rigging, rope, count = [], [], [], []
        for i, c in enumerate(cranes):
            names = c["rigging"]["lugs"]
            if not names or any(n not in lugs for n in names):
                raise ValueError(f"{path}: scenario.cranes[{i}].rigging.lugs: {names} are not all among the load's lugs "
                                 f"({', '.join(lugs)})")
            mean.append([sum(lugs[n][k] for n in names) / len(names) for k in range(3)])
            rigging.append(c["hook_block_mass_kg"] + c["rigging"].get("spreader_mass_kg", 0.0))
            rope.append(c["rope_mass_kg_per_m"])
            count.append(len(names))
        return Drawing(load["mass_kg"], load.get("cog_m", [0.0, 0.0, 0.0]), mean, rigging, rope, count,
                       (s.get("sim") or {}).get("gravity_m_s2", G_DEFAULT))
    except (KeyError, TypeError) as e:
        raise ValueError(f"{path}: not a scenario with a load, its lugs and two cranes' rigging (no {e})") from None


def lift_plane(tilt_rad, p_load):
    """(s, v), m: load-frame point p_load of a vessel tilted tilt_rad above the horizontal, in
    the lift plane from the load frame's origin (s horizontal toward the top, v up)."""
    x, _, z = p_load
    c, s = math.cos(tilt_rad), math.sin(tilt_rad)
    return z * c + x * s, z * s - x * c


class Shares:
    """What statics() finds. share: the main crane's share of the two hook loads. hook_load_n[c]:
    rope c's tension at its boom tip, N. vessel_share[c]: the vertical pull of crane c's slings on
    its lugs / the vessel's weight. horizontal: |the ropes' horizontal pulls' sum| / the weight."""

    def __init__(self, share, hook_load_n, vessel_share, horizontal):
        self.share, self.hook_load_n, self.vessel_share, self.horizontal = share, hook_load_n, vessel_share, horizontal

    @property
    def closure(self):
        """The vessel shares' sum - 1: 0 when the leans fit vertical balance."""
        return self.vessel_share[MAIN] + self.vessel_share[TAIL] - 1.0


def statics(drawing, tilt_rad, lean_rad=(0.0, 0.0), rope_length_m=(0.0, 0.0)):
    """The statics of the header for `drawing` at tilt tilt_rad (0 lying, pi/2 upright).
    lean_rad[c]: rope c's chord (hook -> boom tip) from vertical in the lift plane, + leaning
    toward the vessel's top; (0, 0) = plumb ropes. rope_length_m[c]: rope paid out (its weight;
    0 leaves the rope's weight out). Raises ValueError when a rope has no lever arm about the
    other crane's lugs (the lugs in line along it)."""
    g = drawing.gravity_m_s2
    weight = drawing.vessel_mass_kg * g
    cog = lift_plane(tilt_rad, drawing.cog_load_m)
    lug = [lift_plane(tilt_rad, p) for p in drawing.lug_load_m]
    rope_n = [drawing.rope_kg_per_m[c] * rope_length_m[c] * g for c in (MAIN, TAIL)]
    hung = [drawing.rigging_mass_kg[c] * g + 0.5 * rope_n[c] for c in (MAIN, TAIL)]
    tension = [0.0, 0.0]
    for c in (MAIN, TAIL):
        o = 1 - c
        d_s, d_v = lug[c][0] - lug[o][0], lug[c][1] - lug[o][1]
        arm = d_s * math.cos(lean_rad[c]) - d_v * math.sin(lean_rad[c])  # d x e_c
        if abs(arm) < 1e-9 * (abs(d_s) + abs(d_v) + 1.0):
            raise ValueError(f"crane {c}'s rope has no lever arm at tilt {math.degrees(tilt_rad):.2f} deg")
        tension[c] = (hung[c] * d_s + weight * (cog[0] - lug[o][0])) / arm
    hook = [math.hypot(tension[c] * math.sin(lean_rad[c]), tension[c] * math.cos(lean_rad[c]) + 0.5 * rope_n[c])
            for c in (MAIN, TAIL)]
    vessel = [(tension[c] * math.cos(lean_rad[c]) - hung[c]) / weight for c in (MAIN, TAIL)]
    horizontal = abs(tension[MAIN] * math.sin(lean_rad[MAIN]) + tension[TAIL] * math.sin(lean_rad[TAIL])) / weight
    return Shares(hook[MAIN] / (hook[MAIN] + hook[TAIL]), hook, vessel, horizontal)


# ---------------------------------------------------------------- from the log's world states
# States are rig_lcmlog's decoded lcmt_world_state dicts (cranes[0] the main crane).

def recorded_share(state):
    """The main crane's share of the two hook loads in a world state (None when both are 0)."""
    a, b = state["cranes"][MAIN]["hook_load_n"], state["cranes"][TAIL]["hook_load_n"]
    return a / (a + b) if a + b > 0 else None


def lift_direction(state):
    """Unit (x, y): the lift plane's horizontal direction toward the vessel's top, from the reported
    pose of the vessel's body (kind 3) and the tilt: the horizontal part of cos(tilt) z_load +
    sin(tilt) x_load, defined lying and upright alike; the tail hook -> main hook direction where
    the state has no vessel body."""
    tilt = state["load_tilt_rad"]
    for b in state.get("bodies", []):
        if b["kind"] == 3:
            w, x, y, z = b["quaternion_wxyz"]
            # The body -> world rotation's first (x_load) and third (z_load) columns, their x and y.
            ux = math.cos(tilt) * 2 * (x * z + w * y) + math.sin(tilt) * (1 - 2 * (y * y + z * z))
            uy = math.cos(tilt) * 2 * (y * z - w * x) + math.sin(tilt) * 2 * (x * y + w * z)
            if math.hypot(ux, uy) > 0.5:
                return ux / math.hypot(ux, uy), uy / math.hypot(ux, uy)
    m, t = state["cranes"][MAIN]["hook_world_m"], state["cranes"][TAIL]["hook_world_m"]
    dx, dy = m[0] - t[0], m[1] - t[1]
    n = math.hypot(dx, dy) or 1.0
    return dx / n, dy / n


def rope_leans(state):
    """(main, tail) rad: each hoist rope's boom tip -> hook chord from vertical, in the lift plane
    (+ leaning toward the vessel's top at the boom tip), from the logged positions."""
    ux, uy = lift_direction(state)
    out = []
    for c in (MAIN, TAIL):
        tip, hook = state["cranes"][c]["boom_tip_world_m"], state["cranes"][c]["hook_world_m"]
        out.append(math.atan2((tip[0] - hook[0]) * ux + (tip[1] - hook[1]) * uy, tip[2] - hook[2]))
    return tuple(out)


def _cog_accel(times, cogs, i):
    """|CoG acceleration| m/s^2 at state i from the states ACCEL_BASE_S before and after; None at
    the ends of the record or across a gap in it."""
    j = bisect.bisect_right(times, times[i] - ACCEL_BASE_S) - 1
    k = bisect.bisect_left(times, times[i] + ACCEL_BASE_S)
    if j < 0 or k >= len(times) or times[k] - times[j] > 3 * ACCEL_BASE_S:
        return None
    v1 = [(cogs[i][n] - cogs[j][n]) / (times[i] - times[j]) for n in range(3)]
    v2 = [(cogs[k][n] - cogs[i][n]) / (times[k] - times[i]) for n in range(3)]
    return math.sqrt(sum((v2[n] - v1[n]) ** 2 for n in range(3))) / (0.5 * (times[k] - times[j]))


def quasi_static(states, drawing):
    """[state, ...]: the quasi-static states of a session (QUASI_STATIC_RULE), epoch by epoch in
    time order. Each epoch (a backtrack starts one) is judged on its own; a paused state repeats
    its sim time and counts once."""
    out = []
    by_epoch = {}
    for s in states:
        runs = by_epoch.setdefault(s.get("epoch", 0), [])
        if not runs or s["utime"] > runs[-1]["utime"]:
            runs.append(s)
    for runs in by_epoch.values():
        times = [s["utime"] * 1e-6 for s in runs]
        cogs = [s["load_cog_world_m"] for s in runs]
        bad = []  # times of states that are not still
        for i, s in enumerate(runs):
            tied = all(s["cranes"][c]["rigging_attached"] >= drawing.lug_count[c] for c in (MAIN, TAIL))
            a = _cog_accel(times, cogs, i)
            if not tied or recorded_share(s) is None or s["load_supported_fraction"] > MAX_SUPPORTED_FRACTION or \
                    a is None or a > MAX_COG_ACCEL_M_S2:
                bad.append(times[i])
        # The first and last ACCEL_BASE_S of an epoch have no acceleration and are not still, so
        # a window reaching past the record's ends is never clear.
        for i, s in enumerate(runs):
            n = bisect.bisect_left(bad, times[i] - QUASI_STATIC_WINDOW_S)
            if n == len(bad) or bad[n] > times[i] + QUASI_STATIC_WINDOW_S:
                out.append(s)
    return out


def compare(states, drawing, curve_step_deg=1.0):
    """The recorded share against the statics over a session's world states, for the debrief.

    Returns {"rule", "quasi_static_states", "points": [{sim_time_s, epoch, tilt_deg, recorded,
    plumb, leaning}] for each quasi-static state (leaning: with the ropes' leans and lengths of
    that state, plumb: plumb ropes with that state's rope lengths), "plumb_curve": [[tilt_deg,
    share]] at most curve_step_deg apart over the tilts the quasi-static states span (the ropes' weight at
    the lengths paid out when the session passed that tilt), "largest_deviation": {"plumb",
    "leaning"}: {recorded - statics (share, signed), sim_time_s, tilt_deg} at the largest |.|, or
    None}. Shares are fractions of the two hook loads (0..1)."""
    points = []
    for s in quasi_static(states, drawing):
        c = s["cranes"]
        tilt, ropes = s["load_tilt_rad"], (c[MAIN]["rope_length_m"], c[TAIL]["rope_length_m"])
        points.append({"sim_time_s": s["utime"] * 1e-6, "epoch": s.get("epoch", 0), "tilt_deg": math.degrees(tilt),
                       "recorded": recorded_share(s), "plumb": statics(drawing, tilt, rope_length_m=ropes).share,
                       "leaning": statics(drawing, tilt, rope_leans(s), ropes).share,
                       "rope_length_m": list(ropes)})
    out = {"rule": QUASI_STATIC_RULE, "quasi_static_states": len(points), "points": points, "plumb_curve": [],
           "largest_deviation": {"plumb": None, "leaning": None}}
    if not points:
        return out
    for kind in ("plumb", "leaning"):
        worst = max(points, key=lambda p: abs(p["recorded"] - p[kind]))
        out["largest_deviation"][kind] = {"share": worst["recorded"] - worst[kind], "sim_time_s": worst["sim_time_s"],
                                          "tilt_deg": worst["tilt_deg"]}
    by_tilt = sorted(points, key=lambda p: p["tilt_deg"])
    tilts = [p["tilt_deg"] for p in by_tilt]
    lo, hi = tilts[0], tilts[-1]
    n = max(1, int(math.ceil((hi - lo) / curve_step_deg)))
    for k in range(n + 1):
        t = lo + (hi - lo) * k / n
        i = min(bisect.bisect_left(tilts, t), len(tilts) - 1)  # the first quasi-static state at or past t
        out["plumb_curve"].append([t, statics(drawing, math.radians(t), rope_length_m=by_tilt[i]["rope_length_m"]).share])
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenario", help="a scenario file (configs/*.yaml)")
    p.add_argument("--tilt-deg", type=float, nargs="+", default=[0, 15, 30, 45, 60, 75, 90])
    a = p.parse_args(argv)
    try:
        d = drawing_from_scenario(a.scenario)
    except (OSError, ValueError, ImportError) as e:
        print(f"rig_statics: {e}", file=sys.stderr)
        return 1
    print("tilt deg, main's share of the vessel, main's share of the hook loads (plumb ropes, their weight left out)")
    for t in a.tilt_deg:
        r = statics(d, math.radians(t))
        print(f"{t:6.1f}, {r.vessel_share[MAIN]:.4f}, {r.share:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
