#!/usr/bin/python3
"""rig_debrief.py: the debrief of a recorded session, as an instructor hands it to the trainees.

    rig_debrief.py SESSION_FOLDER [-o OUT_DIR] [--roster ROSTER] [--log LOG] [--scenario SCENARIO]

(Debian's /usr/bin/python3, which has python3-matplotlib: tools/install_deps.sh; python3-yaml
for the statics curve.)

Reads the session's lcm-logger file (SESSION_FOLDER/session.lcmlog; every message verified
against the session's roster) and, where the folder has them, physics_summary.json (the
assessment) and session.json (scenario, plan, when). Writes OUT_DIR (default
SESSION_FOLDER/debrief) with index.html and, beside it, the figures as PNG (matplotlib):
  loads.png     both cranes' hook loads (kN) and LMI % of chart over time, 90 % and 100 % lines
  tilt.png      the load's tilt from horizontal over time, and the main crane's share of the two
                hook loads against the tilt over the rigid-body statics of the vessel's drawing
                (tools/rig_statics.py): with plumb hoist lines, and with each line's lean (boom
                tip -> hook) measured from the log; below it the recorded share's deviation from
                both at the quasi-static states (rig_statics.QUASI_STATIC_RULE), whose largest
                values the page gives under the figure. The drawing is the scenario's that
                --scenario or the folder's session.json names (the latter only while its SHA-256
                is the recorded one); without one the report says why there is no curve.
  cables.png    each hoist line's angle from vertical over time (side load on the booms)
  mismatch.png  the difference of the two hoist rope rates over time
  plan.png      site plan (top view): both hook paths, the load's path, the crane bases
  timeline.png  events over time: alarms, clashes, instructor actions, faults, backtracks
  strip_*.png   the key moments rendered by render-proc from the log (offscreen, orbit camera):
                lift-off, 30 deg, 60 deg, tail release, set-down (those the session reached)
and data.json with the numbers behind them (peaks and their times, events, the key moments, the
statics: its curves' points and largest deviations), which the tests check against the log. --build-dir (default build/, or $RIG_BUILD_DIR) finds render-proc;
without it the report says the strip is missing. After a backtrack each epoch is drawn on its own (later epochs dashed).

A damaged or truncated log (a broken event, or this session's messages that no longer verify):
the report of what could be read, a red banner saying where the log ends or breaks, and exit 2. Exit 1 when nothing could be read, 0 otherwise. A progress bar on
stderr while reading (when it is a terminal).
"""
import argparse
import hashlib
import html
import subprocess
import json
import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rig_lcmlog  # noqa: E402
import rig_statics  # noqa: E402
import rig_trust  # noqa: E402

G = 9.80665
EPOCH_STYLES = ["-", "--", ":", "-."]


def read(path, decoder, progress):
    """(states, events, problem): the verified world states and events of the log, and None or
    the reason the log could not be read to its end."""
    size = os.path.getsize(path)
    states, events = [], []
    problem = None
    damaged = 0  # this session's messages that do not verify: damaged on the way or on the disk
    envelope_fp = decoder.fingerprints[rig_trust.ENVELOPE_TYPE]
    session = decoder.roster.session_id if decoder.roster is not None else None
    bar = progress and sys.stderr.isatty()
    with open(path, "rb") as f:
        offset, shown = 0, -1
        while True:
            head = f.read(rig_lcmlog.EVENT_HEADER.size)
            if not head:
                break
            if len(head) < rig_lcmlog.EVENT_HEADER.size:
                problem = f"the log is truncated at byte {offset} of {size} (an event header cut short)"
                break
            sync, _n, utime, clen, dlen = rig_lcmlog.EVENT_HEADER.unpack(head)
            if sync != rig_lcmlog.SYNC or clen > 4096 or dlen > rig_lcmlog.MAX_FIELD_BYTES:
                problem = f"the log is damaged at byte {offset} of {size} (no event starts there)"
                break
            channel, data = f.read(clen), f.read(dlen)
            if len(channel) < clen or len(data) < dlen:
                problem = f"the log is truncated at byte {offset} of {size} (its last event is cut short)"
                break
            offset += rig_lcmlog.EVENT_HEADER.size + clen + dlen
            name = channel.decode("utf-8", "replace")
            if name in rig_lcmlog.CHANNEL_TYPES:  # every rig channel: damage anywhere is reported
                m = decoder.decode_channel(name, data)
                if m is None:
                    env = rig_trust.parse_envelope(data, envelope_fp)
                    # Another session's traffic on the same group is not damage; ours that fails is.
                    if env is None or env[0] == session:
                        damaged += 1
                if m is not None and m.get("_sender") == "physics" and \
                        name in ("world_state", "events", "instructor_events", "input_journal"):
                    if name == "world_state":
                        states.append(m)
                    else:
                        events.append((name, m))
            if bar and offset * 50 // max(1, size) != shown:
                shown = offset * 50 // max(1, size)
                sys.stderr.write(f"\rrig_debrief: reading [{'#' * shown}{'.' * (50 - shown)}] {100 * offset // size:3d} %")
    if bar:
        sys.stderr.write("\n")
    if damaged:
        what = f"{damaged} of this session's messages are damaged (they do not decode or verify) and were left out"
        problem = f"{problem}; {what}" if problem else what
    return states, events, problem


def epochs(states):
    out = {}
    for s in states:
        out.setdefault(s["epoch"], []).append(s)
    return out


def series(states, f):
    return [s["utime"] * 1e-6 for s in states], [f(s) for s in states]


def figure_loads(plt, by_epoch, names, path):
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    colors = ["tab:blue", "tab:orange"]
    for e, states in by_epoch.items():
        style = EPOCH_STYLES[e % len(EPOCH_STYLES)]
        for i, name in enumerate(names):
            t, load = series(states, lambda s, i=i: s["cranes"][i]["hook_load_n"] / 1000.0)
            ax1.plot(t, load, style, color=colors[i % 2], label=f"{name}" + (f" (epoch {e})" if e else ""))
            t, pct = series(states, lambda s, i=i: min(s["cranes"][i]["capacity_pct"], 150.0) if s["cranes"][i]["lmi_rated"] else math.nan)
            ax2.plot(t, pct, style, color=colors[i % 2], label=f"{name}" + (f" (epoch {e})" if e else ""))
    for level, color in ((90, "goldenrod"), (100, "red")):
        ax2.axhline(level, color=color, lw=1, ls="--")
        ax2.text(0, level + 1, f"{level} % of chart", color=color, fontsize=8)
    ax1.set_ylabel("hook load (kN)")
    ax2.set_ylabel("LMI reading (% of chart)")
    ax2.set_xlabel("sim time (s)")
    ax1.set_title("Hook loads and % of rated capacity")
    ax1.legend(loc="upper right", fontsize=8)
    ax1.grid(alpha=0.3)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _broken(points, key, scale=1.0, gap_s=1.0):
    """(tilts, values) of statics points with None where the record of quasi-static states has a
    gap over gap_s, so that a line is not drawn across it."""
    xs, ys, last = [], [], None
    for p in points:
        if last is not None and p["sim_time_s"] - last > gap_s:
            xs.append(None)
            ys.append(None)
        xs.append(p["tilt_deg"])
        ys.append(key(p) * scale)
        last = p["sim_time_s"]
    return [math.nan if x is None else x for x in xs], [math.nan if y is None else y for y in ys]


def figure_tilt(plt, by_epoch, path, statics=None):
    """Left: tilt over time. Right: the main crane's share against tilt with, where `statics`
    (rig_statics.compare) has points, the statics curves of the drawing over it and below it the
    recorded share's deviation from each at the quasi-static states."""
    fig = plt.figure(figsize=(10, 5.6))
    grid = fig.add_gridspec(2, 2, width_ratios=[1, 1.3], height_ratios=[2.1, 1])
    ax1 = fig.add_subplot(grid[:, 0])
    ax2 = fig.add_subplot(grid[0, 1])
    ax3 = fig.add_subplot(grid[1, 1], sharex=ax2)
    points = (statics or {}).get("points") or []
    for e, states in by_epoch.items():
        style = EPOCH_STYLES[e % len(EPOCH_STYLES)]
        tag = f" (epoch {e})" if len(by_epoch) > 1 else ""
        t, tilt = series(states, lambda s: math.degrees(s["load_tilt_rad"]))
        ax1.plot(t, tilt, style, color="tab:green", label=f"epoch {e}")
        tilt_l, share = [], []
        for s in states:
            a, b = s["cranes"][0]["hook_load_n"], s["cranes"][1]["hook_load_n"]
            if s["cranes"][0]["rigging_attached"] and s["cranes"][1]["rigging_attached"] and a + b > 0:
                tilt_l.append(math.degrees(s["load_tilt_rad"]))
                share.append(a / (a + b))
        ax2.plot(tilt_l, share, style, color="tab:purple", lw=2.5, alpha=0.6, label="recorded (hook loads)" + tag)
        mine = [p for p in points if p["epoch"] == e]
        if mine:
            ax2.plot(*_broken(mine, lambda p: p["leaning"]), color="black", lw=1, ls=style,
                     label="statics, measured rope lean" + tag)
            ax3.plot(*_broken(mine, lambda p: p["recorded"] - p["plumb"], 100), color="tab:gray", lw=1.5, ls=style,
                     label="from plumb-rope statics" + tag)
            ax3.plot(*_broken(mine, lambda p: p["recorded"] - p["leaning"], 100), color="black", lw=1, ls=style,
                     label="from statics with lean" + tag)
    if statics and statics.get("plumb_curve"):
        x, y = zip(*statics["plumb_curve"])
        ax2.plot(x, y, "--", color="tab:gray", lw=1.5, label="statics, plumb ropes")
    ax1.set_xlabel("sim time (s)")
    ax1.set_ylabel("tilt from horizontal (deg)")
    ax1.set_title("Load tilt")
    ax2.set_ylabel("main crane's share of the hook loads")
    ax2.set_title("Main crane's share against tilt (both tied)")
    ax2.tick_params(labelbottom=False)
    ax2.legend(loc="upper left", fontsize=8)
    ax3.set_xlabel("tilt from horizontal (deg)")
    ax3.set_ylabel("recorded - statics\n(% points)")
    if points:
        ax3.axhline(0, color="black", lw=0.5)
        ax3.legend(loc="upper left", fontsize=7)
        ax3.set_title("at the quasi-static states", fontsize=9)
    else:
        ax3.text(0.5, 0.5, "No statics curve: " + ((statics or {}).get("error") or "no quasi-static state"),
                 ha="center", va="center", transform=ax3.transAxes, fontsize=8, wrap=True)
        ax3.set_yticks([])
    for ax in (ax1, ax2, ax3):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def figure_lines(plt, by_epoch, names, key, scale, ylabel, title, path, difference=False):
    fig, ax = plt.subplots(figsize=(10, 3.5))
    colors = ["tab:blue", "tab:orange"]
    for e, states in by_epoch.items():
        style = EPOCH_STYLES[e % len(EPOCH_STYLES)]
        if difference:
            t, d = series(states, lambda s: (s["cranes"][0][key] - s["cranes"][1][key]) * scale)
            ax.plot(t, d, style, color="tab:red", label=f"{names[0]} - {names[1]}" + (f" (epoch {e})" if e else ""))
        else:
            for i, name in enumerate(names):
                t, v = series(states, lambda s, i=i: s["cranes"][i][key] * scale)
                ax.plot(t, v, style, color=colors[i % 2], label=name + (f" (epoch {e})" if e else ""))
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def figure_plan(plt, states, names, target, path):
    fig, ax = plt.subplots(figsize=(7, 7))
    colors = ["tab:blue", "tab:orange"]
    for i, name in enumerate(names):
        xs = [s["cranes"][i]["hook_world_m"][0] for s in states]
        ys = [s["cranes"][i]["hook_world_m"][1] for s in states]
        ax.plot(xs, ys, color=colors[i % 2], lw=2, zorder=3, label=f"{name} hook")
        base = states[0]["cranes"][i]["base_world_m"]
        ax.plot(base[0], base[1], "s", color=colors[i % 2], ms=9)
        ax.annotate(f"{name} crane", (base[0], base[1]), textcoords="offset points", xytext=(6, 6), fontsize=8)
    ax.plot([s["load_cog_world_m"][0] for s in states], [s["load_cog_world_m"][1] for s in states], color="tab:green",
            lw=1.5, ls="--", zorder=4, label="load (centre of mass)")
    if target:
        ax.plot(target[0], target[1], "x", color="red", ms=12, mew=2, label="load's bottom at the end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Site plan (top view)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def session_scenario(meta, override=None):
    """(path, None) of the scenario the session ran: `override` (--scenario) when given, else the
    one session.json names (tools/rig_launcher.py), which must still have the recorded SHA-256 (as
    physics-proc --resimulate checks); (None, why) when there is none to trust."""
    if override:
        return override, None
    entry = (meta or {}).get("scenario") or {}
    path, recorded = entry.get("path"), entry.get("sha256")
    if not path:
        return None, "the session folder has no session.json naming its scenario (give --scenario)"
    if not recorded:
        return None, f"session.json records no SHA-256 of the scenario {path} (give --scenario)"
    try:
        with open(path, "rb") as f:
            now = hashlib.sha256(f.read()).hexdigest()
    except OSError as e:
        return None, f"the session's scenario {path} cannot be read ({e.strerror}; give --scenario)"
    if now != recorded:
        return None, (f"the scenario {path} changed since the session (sha256 {now[:12]}, recorded {recorded[:12]}): "
                      "give --scenario")
    return path, None


def statics_numbers(states, scenario, problem):
    """data.json's "statics": the recorded share against rig_statics' curves for the scenario's
    drawing (see rig_statics.compare), or {"error": why} without one. "points" (every
    quasi-static state) is for the figure; data.json keeps "leaning_curve", at most 300 of them."""
    out = {"scenario": scenario, "error": problem}
    if problem:
        return out
    try:
        drawing = rig_statics.drawing_from_scenario(scenario)
    except ImportError:
        out["error"] = f"PyYAML is missing from {sys.executable} (Debian: python3-yaml): the scenario cannot be read"
        return out
    except (OSError, ValueError) as e:
        out["error"] = str(e)
        return out
    out["drawing"] = drawing.as_json()
    try:
        out.update(rig_statics.compare(states, drawing))
    except ValueError as e:  # a drawing without lever arms
        out["error"] = f"{scenario}: {e}"
        return out
    points = out["points"]
    if not points:
        out["error"] = "no world state of the session was quasi-static (" + rig_statics.QUASI_STATIC_RULE + ")"
        return out
    out["tilt_range_deg"] = [min(p["tilt_deg"] for p in points), max(p["tilt_deg"] for p in points)]
    every = -(-len(points) // 300)
    out["leaning_curve"] = [[p["tilt_deg"], p["leaning"], p["sim_time_s"]] for p in points[::every]]
    return out


def statics_line(st):
    """The line of text under tilt.png: how far the recorded share came from the statics."""
    if st.get("error"):
        return f"No statics curve: {st['error']}."
    d = st["largest_deviation"]

    def at(w):
        return f"{100 * w['share']:+.2f} % points (at tilt {w['tilt_deg']:.1f} deg, sim {w['sim_time_s']:.1f} s)"
    lo, hi = st["tilt_range_deg"]
    return (f"Statics of the vessel's drawing ({st['scenario']}): at the {st['quasi_static_states']} quasi-static "
            f"states (tilt {lo:.1f} to {hi:.1f} deg) the main crane's recorded share of the hook loads differs from the "
            f"plumb-rope curve by at most {at(d['plumb'])} and from the curve with the hoist lines' measured lean by at "
            f"most {at(d['leaning'])}. Quasi-static: {st['rule']}.")


def event_rows(events):
    rows = []
    for channel, m in events:
        if channel == "input_journal":
            if m["kind"] == 7 and m["applied"]:
                rows.append((m["utime"] * 1e-6, "backtrack", f"to snapshot {m['result']}"))
            continue
        text = m["text"]
        if channel == "instructor_events" and ("automatic" in text or text.startswith(("assessment at sim", "faults:"))):
            continue
        kind = {4: "clash", 2: "LMI block", 1: "LMI warning", 3: "tandem", 5: "link lost", 6: "e-stop", 8: "rigging",
                9: "control", 10: "session", 11: "clearance", 12: "instructor"}.get(m["code"], f"code {m['code']}")
        if "fault" in text and channel == "instructor_events":
            kind = "fault"
        rows.append((m["utime"] * 1e-6, kind, text))
    return sorted(rows, key=lambda r: r[0])


def figure_timeline(plt, rows, path):
    kinds = sorted({k for _, k, _ in rows}) or ["(none)"]
    fig, ax = plt.subplots(figsize=(10, 0.6 + 0.45 * len(kinds)))
    for t, k, _ in rows:
        ax.plot(t, kinds.index(k), "o", color="red" if k in ("clash", "LMI block", "e-stop", "link lost") else "tab:blue")
    ax.set_yticks(range(len(kinds)))
    ax.set_yticklabels(kinds)
    ax.set_xlabel("sim time (s)")
    ax.set_title("Event timeline")
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def numbers(states, names, rows):
    out = {"cranes": [], "events": [{"sim_time_s": t, "kind": k, "text": x} for t, k, x in rows]}
    for i, name in enumerate(names):
        peak = max(states, key=lambda s: s["cranes"][i]["hook_load_n"])
        rated = [s for s in states if s["cranes"][i]["lmi_rated"]]
        pct = max(rated, key=lambda s: s["cranes"][i]["capacity_pct"]) if rated else None
        out["cranes"].append({
            "name": name,
            "peak_hook_load_kN": peak["cranes"][i]["hook_load_n"] / 1000.0,
            "peak_hook_load_t": peak["cranes"][i]["hook_load_n"] / G / 1000.0,
            "peak_hook_load_sim_s": peak["utime"] * 1e-6,
            "peak_capacity_pct": pct["cranes"][i]["capacity_pct"] if pct else None,
            "peak_capacity_sim_s": pct["utime"] * 1e-6 if pct else None,
            "max_cable_angle_deg": max(math.degrees(s["cranes"][i]["cable_angle_rad"]) for s in states),
        })
    out["max_tilt_deg"] = max(math.degrees(s["load_tilt_rad"]) for s in states)
    out["final_tilt_deg"] = math.degrees(states[-1]["load_tilt_rad"])
    out["sim_time_s"] = states[-1]["utime"] * 1e-6
    out["world_states"] = len(states)
    out["epochs"] = sorted({s["epoch"] for s in states})
    return out


def key_moments(states):
    """[(label, sim time s)] of the moments the paper's Fig. 12 shows, first occurrence each:
    lift-off (both slings tied, under 10 % of the load on its supports), the tilt passing 30 and
    60 deg, the tail crane's rigging released, the load set down (over 90 % on supports, above 80 deg)."""
    found, lifted, tail_tied = {}, False, False
    for s in states:
        t, tilt = s["utime"] * 1e-6, math.degrees(s["load_tilt_rad"])
        tied = [c["rigging_attached"] > 0 for c in s["cranes"]]
        supported = s["load_supported_fraction"]
        if all(tied) and supported < 0.1 and "lift-off" not in found:
            found["lift-off"], lifted = t, True
        for deg in (30, 60):
            if tilt >= deg and f"{deg} deg" not in found:
                found[f"{deg} deg"] = t
        if len(tied) > 1:
            if tied[1]:
                tail_tied = True
            elif tail_tied and lifted and "tail release" not in found:
                found["tail release"] = t
        if lifted and supported > 0.9 and tilt > 80 and "set-down" not in found:
            found["set-down"] = t
    order = ["lift-off", "30 deg", "60 deg", "tail release", "set-down"]
    return [(k, found[k]) for k in order if k in found]


def render_strip(moments, log, roster, build_dir, out_dir):
    """Renders each key moment with render-proc from the log; [{label, sim_time_s, file, error}]."""
    render = os.path.join(build_dir, "render-proc", "render-proc")
    out = []
    for label, t in moments:
        name = "strip_" + label.replace(" ", "_") + ".png"
        entry = {"label": label, "sim_time_s": t, "file": None, "error": None}
        if not os.access(render, os.X_OK):
            entry["error"] = f"{render} is not built"
        else:
            argv = [render, "--log", log, "--roster", roster, "--headless", "--camera", "orbit", "--no-hud",
                    "--screenshot", os.path.join(out_dir, name), "--at", f"{t:.3f}", "--width", "480",
                    "--height", "300", "--timeout-s", "60"]
            try:
                r = subprocess.run(argv, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=90)
                if r.returncode == 0 and os.path.exists(os.path.join(out_dir, name)):
                    entry["file"] = name
                else:
                    entry["error"] = (r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1]
            except (OSError, subprocess.TimeoutExpired) as e:
                entry["error"] = str(e)
        out.append(entry)
    return out


def write_html(out_dir, folder, data, summary, meta, problem):
    e = html.escape
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Debrief: tandem lift</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
             "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;font-size:14px}"
             "th{background:#eee}.bad{background:#fdd}.banner{background:#c00;color:#fff;padding:1em;font-weight:bold}"
             "img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}</style></head><body>"]
    parts.append(f"<h1>Debrief of the tandem lift</h1><p>Session folder: <code>{e(folder)}</code>")
    if meta:
        parts.append(f"<br>Session {e(str(meta.get('session_id')))}, started {e(str(meta.get('started_utc')))} (UTC), "
                     f"scenario <code>{e(str(meta.get('scenario', {}).get('path')))}</code>, software {e(str(meta.get('software_version')))}")
    parts.append("</p>")
    if problem:
        parts.append(f"<div class='banner'>The log is damaged or incomplete: {e(problem)}. "
                     f"This report covers what could be read (up to sim {data.get('sim_time_s', 0):.1f} s).</div>")
    a = (summary or {}).get("assessment")
    if a:
        so_far = a.get("score_before_set_down")
        note = "" if a.get("pair", {}).get("set_down") or so_far is None else \
            f" (the load was not set down; before that: {so_far:.1f})"
        parts.append(f"<h2>Assessment: {a['score']:.1f} / 100{e(note)}</h2><table><tr><th>figure</th><th>who</th>"
                     "<th>value</th><th>unit</th><th>points off</th></tr>")
        for i in a["breakdown"]:
            cls = " class='bad'" if i["penalty"] > 0 else ""
            parts.append(f"<tr{cls}><td>{e(i['figure'])}</td><td>{e(i['who'])}</td><td>{i['value']:.3g}</td>"
                         f"<td>{e(i['unit'])}</td><td>{i['penalty']:.1f}</td></tr>")
        parts.append("</table>")
    parts.append("<h2>Key figures</h2><table><tr><th>crane</th><th>peak hook load</th><th>at sim</th>"
                 "<th>peak LMI reading</th><th>at sim</th><th>largest line angle</th></tr>")
    for c in data["cranes"]:
        pct = f"{c['peak_capacity_pct']:.1f} % of chart" if c["peak_capacity_pct"] is not None else "not rated"
        at = f"{c['peak_capacity_sim_s']:.1f} s" if c["peak_capacity_sim_s"] is not None else "-"
        parts.append(f"<tr><td>{e(c['name'])}</td><td>{c['peak_hook_load_kN']:.0f} kN ({c['peak_hook_load_t']:.1f} t)</td>"
                     f"<td>{c['peak_hook_load_sim_s']:.1f} s</td><td>{pct}</td><td>{at}</td>"
                     f"<td>{c['max_cable_angle_deg']:.1f} deg</td></tr>")
    parts.append(f"</table><p>Load tilt from horizontal: largest {data['max_tilt_deg']:.1f} deg, at the end "
                 f"{data['final_tilt_deg']:.1f} deg; {data['world_states']} world states over {data['sim_time_s']:.1f} s "
                 f"of sim time; epochs {data['epochs']} (each backtrack starts a new one).</p>")
    strip = data.get("snapshots", [])
    parts.append("<h2>Key moments (rendered from the log, orbit view)</h2>")
    if not strip:
        parts.append("<p>The session reached none of them (lift-off, 30 deg, 60 deg, tail release, set-down).</p>")
    parts.append("<table><tr>")
    for m in strip:
        cell = f"<img src='{e(m['file'])}' alt='{e(m['label'])}' width='240'>" if m["file"] else \
            f"<i>not rendered: {e(str(m['error']))}</i>"
        parts.append(f"<td style='text-align:center'>{cell}<br>{e(m['label'])} at sim {m['sim_time_s']:.1f} s</td>")
    parts.append("</tr></table>")
    for name, caption in (("loads", "Hook loads and LMI readings"), ("tilt", "Tilt, and the share against tilt"),
                          ("cables", "Hoist line angles from vertical"), ("mismatch", "Hoist speed mismatch"),
                          ("plan", "Site plan"), ("timeline", "Events")):
        parts.append(f"<h2>{caption}</h2><img src='{name}.png' alt='{caption}'>")
        if name == "tilt" and "statics" in data:
            parts.append(f"<p class='statics'>{e(statics_line(data['statics']))}</p>")
    parts.append("<h2>Events</h2><table><tr><th>sim time</th><th>kind</th><th>what</th></tr>")
    for ev in data["events"][:300]:
        parts.append(f"<tr><td>{ev['sim_time_s']:.2f} s</td><td>{e(ev['kind'])}</td><td>{e(ev['text'])}</td></tr>")
    parts.append("</table></body></html>")
    with open(os.path.join(out_dir, "index.html"), "w") as f:
        f.write("\n".join(parts))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder", help="the session folder (session.lcmlog, roster.yaml, summaries)")
    p.add_argument("-o", "--out", help="output folder (default FOLDER/debrief)")
    p.add_argument("--roster", help="the session roster (default FOLDER/roster.yaml)")
    p.add_argument("--log", help="the log (default FOLDER/session.lcmlog)")
    p.add_argument("--build-dir", default=os.environ.get("RIG_BUILD_DIR", os.path.join(os.path.dirname(
        os.path.dirname(os.path.abspath(__file__))), "build")), help="where render-proc is built (the key moments)")
    p.add_argument("--scenario", help="the scenario the session ran, for the statics curve (default: the one the "
                   "folder's session.json names, if unchanged)")
    a = p.parse_args(argv)
    folder = a.folder
    log = a.log or os.path.join(folder, "session.lcmlog")
    roster_path = a.roster or os.path.join(folder, "roster.yaml")
    out_dir = a.out or os.path.join(folder, "debrief")
    for path, what in ((log, "log"), (roster_path, "roster")):
        if not os.path.isfile(path):
            print(f"rig_debrief: no {what} at {path}", file=sys.stderr)
            return 1
    try:
        import matplotlib
    except ImportError:
        print(f"rig_debrief: matplotlib is missing from {sys.executable} (Debian: python3-matplotlib, "
              "tools/install_deps.sh; run this script with /usr/bin/python3)", file=sys.stderr)
        return 1
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    decoder = rig_lcmlog.Decoder(roster=rig_trust.Roster(roster_path))
    states, events, problem = read(log, decoder, progress=True)
    states = [s for s in states if s["run_state"] in (0, 1, 2) and len(s["cranes"]) >= 2]
    if not states:
        print(f"rig_debrief: {log}: no world state from physics could be read" + (f" ({problem})" if problem else ""),
              file=sys.stderr)
        return 1
    os.makedirs(out_dir, exist_ok=True)
    names = [c["name"] for c in states[0]["cranes"]]
    by_epoch = epochs(states)
    summary = meta = None
    for name in ("physics_summary.json", "session.json"):
        try:
            with open(os.path.join(folder, name)) as f:
                if name == "physics_summary.json":
                    summary = json.load(f)
                else:
                    meta = json.load(f)
        except (OSError, ValueError):
            pass
    target = (summary or {}).get("load", {}).get("final_bottom_center_m")
    rows = event_rows(events)
    figure_loads(plt, by_epoch, names, os.path.join(out_dir, "loads.png"))
    statics = statics_numbers(states, *session_scenario(meta, a.scenario))
    figure_tilt(plt, by_epoch, os.path.join(out_dir, "tilt.png"), statics)
    figure_lines(plt, by_epoch, names, "cable_angle_rad", 180 / math.pi, "line from vertical (deg)",
                 "Hoist line angles (side load on the booms)", os.path.join(out_dir, "cables.png"))
    figure_lines(plt, by_epoch, names, "rope_rate_m_s", 100.0, "rope rate difference (cm/s)",
                 "Hoist speed mismatch", os.path.join(out_dir, "mismatch.png"), difference=True)
    figure_plan(plt, states, names, target, os.path.join(out_dir, "plan.png"))
    figure_timeline(plt, rows, os.path.join(out_dir, "timeline.png"))
    data = numbers(states, names, rows)
    data["log_problem"] = problem
    data["statics"] = {k: v for k, v in statics.items() if k != "points"}
    data["snapshots"] = render_strip(key_moments(states), log, roster_path, a.build_dir, out_dir)
    with open(os.path.join(out_dir, "data.json"), "w") as f:
        json.dump(data, f, indent=1)
    write_html(out_dir, folder, data, summary, meta, problem)
    print(f"rig_debrief: {os.path.join(out_dir, 'index.html')} ({len(states)} world states, {len(rows)} events)")
    if problem:
        print(f"rig_debrief: {problem}: the report covers what could be read", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
