#!/usr/bin/env python3
"""replay_check.py: what rig-replay published (re-recorded by lcm-logger) against the recorded
session's own timestamps. Stdlib only.

    replay_check.py ORIGINAL.lcmlog REPLAYED.lcmlog CHECK [ARG...]

Every replayed packet is found in the original by its bytes (a signed envelope is unique: its
counter and signature), which gives its original log time; world states also give their sim time
(the payload's utime). Checks (exit 0 pass, 1 fail, one PASS/FAIL line each):
  speed X A B      the world states replayed cover sim A..B; replay time against original time
                   is a straight line of slope 1/X (least squares) within 5 %, and no state of
                   the original in A..B is missing
  pause GAP_S      one gap between replayed world states of GAP_S +- 0.25 s (the pause), every
                   other gap under 0.25 s, and the states before and after it consecutive in the
                   original (the pause lost and repeated nothing)
  seek_step T0 N T1  the first world state is the one the original shows T0 with (the last at or
                   before T0), then exactly the N states that follow it in the original, then the
                   one for T1
  loop A B MIN [X] at least MIN passes over sim A..B, each pass exactly the original's states from
                   the one showing A to the one showing B (both included), each taking the
                   original's log time / X (within 15 % + 50 ms)
  only CHANNELS    nothing but these channels (comma-separated) was replayed
"""
import hashlib
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../tools"))
import rig_lcmlog  # noqa: E402
import rig_trust  # noqa: E402

FP = rig_lcmlog.Decoder().fingerprints[rig_trust.ENVELOPE_TYPE]
fails = 0


def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok


def sim_us(data):
    env = rig_trust.parse_envelope(data, FP)
    payload = env[3] if env is not None else data
    return struct.unpack_from(">q", payload, 8)[0]


def load(path):
    """[(log_us, channel, sim_us or None, key)] in file order."""
    out = []
    for ts, channel, data in rig_lcmlog.read_log(path):
        key = hashlib.sha1(channel.encode() + b"\0" + data).digest()
        out.append((ts, channel, sim_us(data) if channel == "world_state" else None, key))
    return out


def shown(orig_states, t):
    """Index of the state that shows sim time t: the last at or before it in the first stretch."""
    best = None
    for i, e in enumerate(orig_states):
        if e[2] <= t:
            best = i
        elif best is not None:
            break
    return best


def states(events):
    return [e for e in events if e[1] == "world_state"]


def main(argv):
    original, replayed, check_name = argv[1], argv[2], argv[3]
    args = argv[4:]
    orig = load(original)
    where = {e[3]: i for i, e in enumerate(orig)}
    rep = load(replayed)
    unknown = [e for e in rep if e[3] not in where]
    check(rep and not unknown, f"{len(rep)} packets replayed, every one byte for byte from the original "
                               f"({len(unknown)} not)")
    if not rep:
        return 1
    orig_states = states(orig)
    index_of = {e[3]: i for i, e in enumerate(orig_states)}
    rs = [(e[0], orig_states[index_of[e[3]]][0], e[2], index_of[e[3]]) for e in states(rep) if e[3] in index_of]
    # rs: (replay log us, original log us, sim us, index among the original's states)
    if check_name == "speed":
        x, a, b = float(args[0]), float(args[1]) * 1e6, float(args[2]) * 1e6
        seg = [r for r in rs if a <= r[2] <= b]
        n = len(seg)
        check(n >= 10, f"{n} world states replayed in sim {args[1]}..{args[2]} s")
        if n < 10:
            return 1
        mx = sum(r[1] for r in seg) / n
        my = sum(r[0] for r in seg) / n
        slope = sum((r[1] - mx) * (r[0] - my) for r in seg) / sum((r[1] - mx) ** 2 for r in seg)
        check(abs(slope * x - 1.0) < 0.05, f"replay time / original time = {slope:.4f} (1/{x} = {1 / x:.4f}, within 5 %)")
        idx = [r[3] for r in seg]
        gaps = [j for j in range(1, n) if idx[j] != idx[j - 1] + 1]
        check(not gaps, f"the states are the original's, consecutive ({len(gaps)} gaps)")
    elif check_name == "pause":
        gap_s = float(args[0])
        d = [(rs[j][0] - rs[j - 1][0]) * 1e-6 for j in range(1, len(rs))]
        big = [j for j, g in enumerate(d) if g >= 0.25]
        check(len(big) == 1 and abs(d[big[0]] - gap_s) < 0.25,
              f"one pause of {[round(d[j], 3) for j in big]} s between replayed states (asked {gap_s} s +- 0.25)")
        idx = [r[3] for r in rs]
        jumps = [j for j in range(1, len(idx)) if idx[j] != idx[j - 1] + 1]
        check(not jumps, f"{len(rs)} states before and after the pause, consecutive in the original ({len(jumps)} breaks)")
    elif check_name == "seek_step":
        t0, n, t1 = float(args[0]) * 1e6, int(args[1]), float(args[2]) * 1e6
        i0, i1 = shown(orig_states, t0), shown(orig_states, t1)
        want = [i0 + k for k in range(n + 1)] + [i1]
        got = [r[3] for r in rs]
        check(got == want, f"world states replayed: {got} (original indices; want seek {i0}, {n} steps, seek {i1})")
    elif check_name == "loop":
        a, b, passes_min = float(args[0]) * 1e6, float(args[1]) * 1e6, int(args[2])
        want = list(range(shown(orig_states, a), shown(orig_states, b) + 1))  # the states showing A to B
        passes, cur = [], []
        for r in rs:
            if cur and r[3] < cur[-1][3]:
                passes.append(cur)
                cur = []
            cur.append(r)
        complete = [p for p in passes if [r[3] for r in p] == want]
        check(len(passes) >= passes_min and len(complete) == len(passes),
              f"{len(passes)} passes (at least {passes_min}) of the {len(want)} states from the one showing sim "
              f"{args[0]} s to {args[1]} s; {len(passes) - len(complete)} not exactly those")
        orig_span = (orig_states[want[-1]][0] - orig_states[want[0]][0]) * 1e-6
        spans = [(p[-1][0] - p[0][0]) * 1e-6 for p in complete]
        speed = float(args[3]) if len(args) > 3 else 1.0
        bad = [s for s in spans if abs(s * speed - orig_span) > 0.15 * orig_span + 0.05]
        check(spans and not bad, f"each pass takes {[round(s, 3) for s in spans[:6]]} s at {speed}x; "
                                 f"the original {orig_span:.3f} s")
    elif check_name == "only":
        allowed = set(args[0].split(","))
        seen = {e[1] for e in rep}
        check(seen <= allowed, f"replayed channels {sorted(seen)} (allowed {sorted(allowed)})")
    else:
        print(f"unknown check {check_name}")
        return 1
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
