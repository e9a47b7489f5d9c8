#!/usr/bin/python3
"""Unit tests of tools/rig_statics.py (the debrief's statics curve) against hand-worked cases, and
of how tools/rig_debrief.py finds the scenario of a session folder.

    rig_statics_test.py        (ctest: tools_rig_statics_test, label evidence)

Lever arms by hand (plumb ropes): the main crane carries W (G_s - P_tail_s) / (P_main_s -
P_tail_s) of the vessel, s the horizontal coordinate along the lift plane (s = z cos(tilt) +
x sin(tilt) of a load-frame point). Leaning ropes by the three-force theorem: the two rope
lines and the weight's vertical meet in one point. Each case fails if the statics move by more
than 1e-9 (closed forms) or 1e-6 (numbers worked to that many digits).
"""
import hashlib
import json
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import rig_statics as rs  # noqa: E402

try:
    import yaml  # noqa: F401
    HAVE_YAML = True
except ImportError:
    HAVE_YAML = False

G = 9.80665
SIN30, COS30 = 0.5, math.sqrt(3) / 2


def shipped(cog=(0.0, 0.0, 0.0), rigging=(11000.0, 3000.0)):
    """configs/tailing_lift.yaml's vessel: 120 t, trunnions' mean on the axis 13.5 m toward the
    top, the tail lug 14 m toward the tail on a stand-off 3.25 m from the axis (load x = -3.25)."""
    return rs.Drawing(120000.0, cog, [(0.0, 0.0, 13.5), (-3.25, 0.0, -14.0)], rigging, (30.0, 15.0), (2, 1))


class PlumbRopes(unittest.TestCase):
    def test_horizontal_cog_midway_between_lugs_is_half(self):
        d = rs.Drawing(80000.0, (0.0, 0.0, 2.0), [(0.0, 0.0, 12.0), (0.0, 0.0, -8.0)], (0.0, 0.0))
        r = rs.statics(d, 0.0)
        self.assertEqual(r.share, 0.5)
        self.assertAlmostEqual(r.vessel_share[rs.MAIN], 0.5, delta=1e-12)
        self.assertAlmostEqual(r.closure, 0.0, delta=1e-12)
        self.assertAlmostEqual(r.hook_load_n[rs.TAIL], 40000.0 * G, delta=1e-6)

    def test_horizontal_lug_standoff_has_no_lever(self):
        # Lying, the tail lug's 3.25 m stand-off points straight up: s = z, the stand-off is not
        # an arm. The shipped vessel: 14 / 27.5 of it on the main crane.
        r = rs.statics(shipped(rigging=(0.0, 0.0)), 0.0)
        self.assertAlmostEqual(r.share, 14.0 / 27.5, delta=1e-12)

    def test_upright_main_carries_all(self):
        # Upright, the trunnions stand over the CoG (both on the axis): the main crane carries the
        # whole vessel and the tail crane only its own rigging.
        r = rs.statics(shipped(rigging=(0.0, 0.0)), math.pi / 2)
        self.assertAlmostEqual(r.share, 1.0, delta=1e-12)
        self.assertAlmostEqual(r.vessel_share[rs.TAIL], 0.0, delta=1e-12)
        r = rs.statics(shipped(), math.pi / 2)
        self.assertAlmostEqual(r.share, (120.0 + 11.0) / (120.0 + 11.0 + 3.0), delta=1e-12)

    def test_cog_moved_toward_the_top_by_hand(self):
        # Lying, CoG 1 m toward the top: arms 15 m and 27.5 m; with the riggings (11 t, 3 t).
        r = rs.statics(shipped(cog=(0.0, 0.0, 1.0)), 0.0)
        self.assertAlmostEqual(r.vessel_share[rs.MAIN], 15.0 / 27.5, delta=1e-12)
        self.assertAlmostEqual(r.share, (120.0 * 15.0 / 27.5 + 11.0) / 134.0, delta=1e-12)
        self.assertAlmostEqual(r.share, 0.570556, delta=1e-6)  # worked to six digits
        self.assertGreater(r.share - rs.statics(shipped(), 0.0).share, 0.025)

    def test_cog_off_the_axis_at_30_deg_by_hand(self):
        # 30 deg, CoG 0.3 m off the axis toward the underside (+x): s_cog = 0.3 sin 30,
        # s_tail = -14 cos 30 - 3.25 sin 30, s_main = 13.5 cos 30.
        r = rs.statics(shipped(cog=(0.3, 0.0, 0.0), rigging=(0.0, 0.0)), math.radians(30))
        expect = (0.3 * SIN30 + 14 * COS30 + 3.25 * SIN30) / (13.5 * COS30 + 14 * COS30 + 3.25 * SIN30)
        self.assertAlmostEqual(r.share, expect, delta=1e-12)
        self.assertAlmostEqual(r.share, 0.546343, delta=1e-6)
        self.assertAlmostEqual(r.share - rs.statics(shipped(rigging=(0.0, 0.0)), math.radians(30)).share,
                               0.3 * SIN30 / (13.5 * COS30 + 14 * COS30 + 3.25 * SIN30), delta=1e-12)

    def test_rope_weight_by_hand(self):
        # Each hook load carries its rigging and its whole rope: 10 m at 30 and 15 kg/m.
        d = rs.Drawing(100000.0, (0.0, 0.0, 0.0), [(0.0, 0.0, 10.0), (0.0, 0.0, -10.0)], (5000.0, 2000.0), (30.0, 15.0))
        r = rs.statics(d, 0.0, rope_length_m=(10.0, 10.0))
        self.assertAlmostEqual(r.hook_load_n[rs.MAIN], (50000.0 + 5000.0 + 300.0) * G, delta=1e-6)
        self.assertAlmostEqual(r.share, 55300.0 / (55300.0 + 52150.0), delta=1e-12)


class LeaningRopes(unittest.TestCase):
    def test_three_forces_meet_above_the_cog(self):
        # Lying, main lug at (s, v) = (10, 2), tail lug at (-10, -2), CoG at the origin; both
        # ropes point at Q = (0, 100) on the weight's vertical. Horizontal balance gives T_c /
        # |Q - P_c| = k for both, vertical balance k (98 + 102) = W: the main crane lifts 0.49 W
        # and its hook reads W sqrt(10^2 + 98^2) / 200.
        d = rs.Drawing(100000.0, (0.0, 0.0, 0.0), [(-2.0, 0.0, 10.0), (2.0, 0.0, -10.0)], (0.0, 0.0))
        lean = (math.atan2(-10.0, 98.0), math.atan2(10.0, 102.0))
        r = rs.statics(d, 0.0, lean)
        w = 100000.0 * G
        self.assertAlmostEqual(r.vessel_share[rs.MAIN], 0.49, delta=1e-12)
        self.assertAlmostEqual(r.vessel_share[rs.TAIL], 0.51, delta=1e-12)
        self.assertAlmostEqual(r.closure, 0.0, delta=1e-12)
        self.assertAlmostEqual(r.horizontal, 0.0, delta=1e-12)
        self.assertAlmostEqual(r.hook_load_n[rs.MAIN], w * math.hypot(10, 98) / 200, delta=1e-6)
        self.assertAlmostEqual(r.share, math.hypot(10, 98) / (math.hypot(10, 98) + math.hypot(10, 102)), delta=1e-12)
        self.assertAlmostEqual(r.share, 0.490099, delta=1e-6)
        self.assertEqual(rs.statics(d, 0.0).share, 0.5)  # plumb: lever arms only

    def test_leans_that_do_not_balance_show_in_the_closure(self):
        # Upright shipped vessel, the main rope leaning 1 deg toward the top, the tail plumb:
        # nothing balances the main rope's horizontal pull.
        r = rs.statics(shipped(rigging=(0.0, 0.0)), math.pi / 2, (math.radians(1.0), 0.0))
        self.assertGreater(abs(r.closure), 0.1)
        self.assertGreater(r.horizontal, 0.01)

    def test_no_lever_arm_is_an_error(self):
        d = rs.Drawing(1000.0, (0.0, 0.0, 0.0), [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)], (0.0, 0.0))
        with self.assertRaisesRegex(ValueError, "no lever arm at tilt 90.00 deg"):
            rs.statics(d, math.pi / 2)


def pose(tilt_rad, heading_rad):
    """quaternion_wxyz of the vessel at a tilt and heading: about world z by the heading, after
    about y by 90 deg - tilt (lying: load z along world x, load x down)."""
    a, h = math.pi / 2 - tilt_rad, heading_rad
    qy = (math.cos(a / 2), 0.0, math.sin(a / 2), 0.0)
    qz = (math.cos(h / 2), 0.0, 0.0, math.sin(h / 2))
    w1, x1, y1, z1 = qz
    w2, x2, y2, z2 = qy
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def world_state(t_s, drawing, tilt_rad, heading_rad=0.0, lean=(0.0, 0.0), ropes=(20.0, 20.0), cog_z=5.0, share=None,
                supported=0.0, tied=(2, 1), epoch=0):
    """A world state as rig_lcmlog decodes it, with what the statics reads: hooks 5 m above their
    lugs' lift-plane positions, tips along the leans, hook loads from rig_statics (or `share`)."""
    u = (math.cos(heading_rad), math.sin(heading_rad))
    cranes = []
    r = rs.statics(drawing, tilt_rad, lean, ropes)
    for c in (rs.MAIN, rs.TAIL):
        s, v = rs.lift_plane(tilt_rad, drawing.lug_load_m[c])
        hook = [u[0] * s, u[1] * s, cog_z + v + 5.0]
        tip = [hook[0] + u[0] * ropes[c] * math.sin(lean[c]), hook[1] + u[1] * ropes[c] * math.sin(lean[c]),
               hook[2] + ropes[c] * math.cos(lean[c])]
        load = r.hook_load_n[c] if share is None else (share if c == rs.MAIN else 1 - share)
        cranes.append({"hook_load_n": load, "rigging_attached": tied[c], "rope_length_m": ropes[c],
                       "boom_tip_world_m": tip, "hook_world_m": hook})
    return {"utime": int(round(t_s * 1e6)), "epoch": epoch, "load_tilt_rad": tilt_rad, "cranes": cranes,
            "load_cog_world_m": [0.0, 0.0, cog_z], "load_supported_fraction": supported,
            "bodies": [{"kind": 0, "quaternion_wxyz": [1, 0, 0, 0]}, {"kind": 3, "quaternion_wxyz": pose(tilt_rad, heading_rad)}]}


class FromTheLog(unittest.TestCase):
    def test_lift_direction_from_the_pose(self):
        for heading in (0.0, 0.5, -2.0):
            for tilt in (0.0, 0.7, math.pi / 2):
                s = world_state(0.0, shipped(), tilt, heading)
                ux, uy = rs.lift_direction(s)
                self.assertAlmostEqual(ux, math.cos(heading), delta=1e-9, msg=f"tilt {tilt}, heading {heading}")
                self.assertAlmostEqual(uy, math.sin(heading), delta=1e-9, msg=f"tilt {tilt}, heading {heading}")

    def test_rope_leans_signed_toward_the_top(self):
        lean = (math.radians(0.8), math.radians(-1.3))
        s = world_state(0.0, shipped(), math.radians(40), 2.5, lean)
        got = rs.rope_leans(s)
        self.assertAlmostEqual(got[0], lean[0], delta=1e-9)
        self.assertAlmostEqual(got[1], lean[1], delta=1e-9)
        del s["bodies"][1]  # no vessel body: the direction from the tail hook to the main hook
        self.assertAlmostEqual(rs.rope_leans(s)[1], lean[1], delta=1e-9)

    def lift(self, drawing, n=101, dt=0.1, **kw):
        return [world_state(i * dt, drawing, math.radians(0.5 * i), cog_z=5.0 + 0.01 * i, **kw) for i in range(n)]

    def test_quasi_static_keeps_steady_motion_and_drops_the_rest(self):
        d = shipped()
        states = self.lift(d)  # 10 s at 10 Hz, the CoG rising at 0.1 m/s steadily
        kept = {round(s["utime"] * 1e-6, 3) for s in rs.quasi_static(states, d)}
        # Not the first and last 1.5 s: the acceleration needs 0.5 s either side, the window 1 s.
        self.assertEqual(kept, {round(i * 0.1, 3) for i in range(15, 86)})
        states[40]["load_cog_world_m"][2] += 0.02  # a jolt at 4 s: 0.08 to 0.16 m/s^2 at 3.5, 4, 4.5 s
        states[70]["load_supported_fraction"] = 0.01  # touching a saddle at 7 s
        states[20]["cranes"][rs.MAIN]["rigging_attached"] = 1  # one trunnion sling off at 2 s
        kept = {round(s["utime"] * 1e-6, 3) for s in rs.quasi_static(states + states[50:52], d)}  # + a pause's repeats
        expect = {round(i * 0.1, 3) for i in range(15, 86)
                  if abs(i - 20) > 10 and not 25 <= i <= 55 and abs(i - 70) > 10}
        self.assertEqual(kept, expect)

    def test_compare_finds_no_deviation_from_its_own_statics(self):
        d = shipped()
        lean = (math.radians(0.4), math.radians(-0.6))
        states = self.lift(d, lean=lean, ropes=(40.0, 25.0))
        out = rs.compare(states, d)
        self.assertEqual(out["quasi_static_states"], 71)  # 1.5 s to 8.5 s
        self.assertLess(abs(out["largest_deviation"]["leaning"]["share"]), 1e-12)
        plumb = out["largest_deviation"]["plumb"]
        self.assertGreater(abs(plumb["share"]), 1e-3)  # the leans matter
        self.assertAlmostEqual(out["plumb_curve"][0][0], 7.5, delta=1e-9)  # the tilts of the first and last
        self.assertAlmostEqual(out["plumb_curve"][-1][0], 42.5, delta=1e-9)
        self.assertEqual(len(out["plumb_curve"]), 36)  # every 1 deg
        self.assertAlmostEqual(out["plumb_curve"][-1][1], rs.statics(d, math.radians(42.5), rope_length_m=(40, 25)).share,
                               delta=1e-12)
        wrong = rs.compare(states, d.moved(cog_load_m=(0.0, 0.0, 1.0)))
        self.assertGreater(min(abs(p["recorded"] - p["leaning"]) for p in wrong["points"]), 0.02)

    def test_compare_with_nothing_quasi_static(self):
        d = shipped()
        out = rs.compare(self.lift(d, supported=0.5), d)
        self.assertEqual(out["quasi_static_states"], 0)
        self.assertIsNone(out["largest_deviation"]["leaning"])


@unittest.skipUnless(HAVE_YAML, "PyYAML (python3-yaml) is missing: the scenario cannot be read")
class Scenario(unittest.TestCase):
    def test_shipped_scenario(self):
        d = rs.drawing_from_scenario(os.path.join(ROOT, "configs", "tailing_lift.yaml"))
        self.assertEqual(d.vessel_mass_kg, 120000.0)
        self.assertEqual(d.cog_load_m, (0.0, 0.0, 0.0))
        self.assertEqual(d.lug_load_m, ((0.0, 0.0, 13.5), (-3.25, 0.0, -14.0)))
        self.assertEqual(d.rigging_mass_kg, (11000.0, 3000.0))
        self.assertEqual(d.rope_kg_per_m, (30.0, 15.0))
        self.assertEqual(d.lug_count, (2, 1))

    def test_errors_name_the_file_and_field(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad.yaml")
            with open(path, "w") as f:
                f.write("scenario:\n  load: {mass_kg: 1000, lugs: [{name: a, position_m: [0, 0, 1]}]}\n"
                        "  cranes:\n  - {hook_block_mass_kg: 1, rope_mass_kg_per_m: 1, rigging: {lugs: [a]}}\n"
                        "  - {hook_block_mass_kg: 1, rope_mass_kg_per_m: 1, rigging: {lugs: [b]}}\n")
            with self.assertRaisesRegex(ValueError, r"bad.yaml: scenario.cranes\[1\].rigging.lugs: \['b'\]"):
                rs.drawing_from_scenario(path)


class SessionScenario(unittest.TestCase):
    def test_session_json_and_its_sha256(self):
        import rig_debrief
        with tempfile.TemporaryDirectory() as tmp:
            scenario = os.path.join(tmp, "s.yaml")
            with open(scenario, "w") as f:
                f.write("scenario: {}\n")
            digest = hashlib.sha256(b"scenario: {}\n").hexdigest()
            meta = json.loads(json.dumps({"scenario": {"path": scenario, "sha256": digest}}))
            self.assertEqual(rig_debrief.session_scenario(meta), (scenario, None))
            self.assertEqual(rig_debrief.session_scenario(meta, "other.yaml"), ("other.yaml", None))
            self.assertRegex(rig_debrief.session_scenario(None)[1], "no session.json naming its scenario")
            self.assertRegex(rig_debrief.session_scenario({"scenario": {"path": scenario, "sha256": None}})[1],
                             "records no SHA-256 of the scenario")
            with open(scenario, "a") as f:
                f.write("# edited\n")
            path, why = rig_debrief.session_scenario(meta)
            self.assertIsNone(path)
            self.assertRegex(why, f"the scenario {scenario} changed since the session .*recorded {digest[:12]}")


if __name__ == "__main__":
    unittest.main(verbosity=2)
