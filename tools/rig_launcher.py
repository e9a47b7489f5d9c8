#!/usr/bin/env python3
"""rig_launcher.py: one command for a whole training session of the dual-crane rig.

Starts, watches and stops the rig's processes and leaves one folder with everything the
session produced:

    lcm-logger        records every channel to OUT/session.lcmlog          (roles all, physics)
    physics-proc      the real-time physics service -> OUT/physics_summary.json  (all, physics)
    operator-console  main crane at station-a, tail crane at station-b
                      -> OUT/console_<station>.json                         (all, station-x)
    render-proc       one per station (cab camera of its crane)             (all, station-x)

Session and trust: every message of the rig is signed (libs/transport/envelope.h). For the
private-namespace rig the launcher makes a fresh session with rig-keys (a new session id and a
key pair per member) in a temporary folder outside the repository (mode 0700, removed at the
end) and keeps the public roster in OUT/roster.yaml; each process gets the roster and its own
key file. For a real LAN give every station the same --roster and a --key-dir holding its own
keys (rig-keys new-session on a trusted machine).

Recording: the launcher watches lcm-logger. If it dies or its log stops growing while physics
runs, the launcher tells every station (a signed session_notice: physics raises it as an alarm
on every console), records what was lost from when, and stops (default), pauses or continues
the session as --on-record-failure says; the session is then not OK.

Network: by default the launcher re-executes itself inside a private network namespace
(tools/netns/run_private.sh: loopback only, multicast routed on lo) and all traffic uses
udpm://239.255.76.67:7667?ttl=0 there: nothing can reach a real interface. With --lcm-url it
joins that network as given (ttl must be 0 or 1); this is how separate station machines, or
the namespaces of tools/netns/lan.sh, run one role each (--role physics | station-a | station-b).

Display: with $DISPLAY set and no --headless, consoles and renderers open windows (consoles
without a script unless --scripted), and the sim runs in real time (--time-scale 1). The windows
are tiled on the screen (one column per station: its console above its renderer; size from
xdpyinfo or --screen) and titled with the station, the crane and the camera. Without --scripted
this is the human session: each trainee claims their crane with C at their own console and
drives it; the session runs until the people end it (Ctrl-C, or both consoles closed) and is
then reported as ended, with what each crane did. Otherwise
headless: scripted trainees run configs/plans/tailing_lift.yaml, the sim runs 8x faster than
the wall clock, each station's renderer takes one live screenshot (sim t = 150 s, mid-tail),
and at the end render-proc replays the recorded log for screenshots from the orbit and both cab
cameras: lying (t = 5 s), mid-tail (150 s), vertical just before the slew and set down at the
end (times found in the log's world states).

The session ends when physics-proc exits (the lift ended: it stops by itself a few sim seconds
after the vessel stands on its foundation) or, for a station role, when its console exits or
physics-proc's heartbeats stop for 3 s (the launcher listens to the heartbeat channel); on
Ctrl-C / SIGTERM; when a console fails its plan; when the log stops growing (a stalled rig);
or at --timeout-s (default 240 s wall headless, screenshots included; 1800 s windowed). Stopping: SIGINT to consoles and
renderers, then physics-proc (so that it writes its summary), then lcm-logger; each group gets
5 s before SIGKILL. A second Ctrl-C skips the waiting.

Exit status: 0 only if physics-proc reports lift_ended and exploded=false (roles all and
physics) or, for a station role, the console's plan ended (exit 0) or had not failed when the
session's physics-proc went away; for a human session, 0 when the people ended it and no
process failed; 1 otherwise; 2 on bad arguments. Python 3 standard library only.
"""
import argparse
import hashlib
import datetime
import json
import math
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import rig_lcmlog  # noqa: E402  (tools/rig_lcmlog.py)
import rig_trust  # noqa: E402  (tools/rig_trust.py)

PRIVATE_URL = "udpm://239.255.76.67:7667?ttl=0"
STATIONS = {  # station -> (crane, render camera)
    "station-a": ("main", "cab-main"),
    "station-b": ("tail", "cab-tail"),
}
DEFAULT_SCREEN = (1920, 1080)  # when xdpyinfo cannot tell


def screen_size(display_spec=None):
    """(width, height) of the X screen in pixels: --screen, else xdpyinfo, else DEFAULT_SCREEN."""
    if display_spec:
        return display_spec
    try:
        out = subprocess.run(["xdpyinfo"], capture_output=True, text=True, timeout=5).stdout
        m = re.search(r"dimensions:\s+(\d+)x(\d+) pixels", out)
        if m:
            return int(m.group(1)), int(m.group(2))
    except (OSError, subprocess.SubprocessError):
        pass
    return DEFAULT_SCREEN


def tile(stations, screen):
    """Window rectangles so that nothing overlaps: one column per station, its console in the
    top half and its renderer in the bottom half. Returns {station: {"console": (x, y, w, h),
    "render": (x, y, w, h)}}."""
    width, height = screen
    columns = max(1, len(stations))
    col_w = width // columns
    top_h = height // 2
    out = {}
    for i, station in enumerate(stations):
        x = i * col_w
        out[station] = {"console": (x, 0, col_w, top_h), "render": (x, top_h, col_w, height - top_h)}
    return out


def child_nice(name):
    """The niceness the launcher gives a child: renderers nicer than the rest, the instructor's
    overview nicer still."""
    if name == "render_instructor":
        return INSTRUCTOR_RENDER_NICE
    return RENDER_NICE if name.startswith("render_") else 0


LIVE_SCREENSHOT_AT_S = 150.0  # mid-tail: the vessel at roughly 45 degrees
REPLAY_CAMERAS = ("orbit", "cab-main", "cab-tail")
STOP_GRACE_S = 5.0            # SIGINT -> SIGKILL
RENDER_NICE = 10              # renderers' niceness: frames may drop, commands and records may not
# The instructor's overview at 32 frames a second (30 and a little for frames that come late;
# render-proc's cap is an average) and 5 nicer than the trainees' views: it watches, it does not
# steer, and the cab views on the same machine get the CPU it leaves (bench/RESULTS.md, input ->
# pixel).
INSTRUCTOR_RENDER_FPS = 32
INSTRUCTOR_RENDER_NICE = RENDER_NICE + 5
POLL_S = 0.1
STALL_S = 15.0                # log not growing this long while physics runs: stalled
RECORD_STALL_S = 5.0          # the log not growing this long while physics runs: recording failed
PROGRESS_S = 10.0             # a progress line (sim time, phase, tilt, loads) this often, wall time
RENDER_KEYS = {"station-a": "render-station-a", "station-b": "render-station-b"}
# After physics-proc ended, consoles get this long to end their plans: without world states a
# plan cannot progress, and physics may end the lift just before a plan's final settle wait.
CONSOLE_GRACE_S = 3.0
PHYSICS_GRACE_S = 15.0        # after both consoles ended, physics gets this long to end the lift


PHYSICS_SILENT_S = 3.0        # station roles: physics-proc heartbeats stopped this long: it is gone



def lmi_peak_pct(crane):
    """The peak of the reading the LMI judged (% of chart): the quasi-static (filtered) one."""
    q = crane.get("quasi_static_peak") or {}
    return q.get("capacity_pct", crane.get("max_capacity_pct", 0.0))


def peaks(crane):
    """'LMI peak 57.5 % of chart (1297 kN), dynamic 57.6 % (1298 kN)'."""
    q, d = crane.get("quasi_static_peak") or {}, crane.get("dynamic_peak") or {}
    return (f"LMI peak {lmi_peak_pct(crane):.1f} % of chart ({q.get('hook_load_kN', 0):.0f} kN), "
            f"dynamic {d.get('capacity_pct', crane.get('max_capacity_pct', 0)):.1f} % "
            f"({d.get('hook_load_kN', crane.get('max_hook_load_kN', 0)):.0f} kN)")


# The precision launcher_summary.json writes a number to, by its key's unit: the rows of
# libs/assessment/summary_precision.h that the launcher's own keys use (physics-proc and the
# consoles round their summaries there, in C++); other floats to 4 significant digits.
SUMMARY_DECIMALS = (("_m", 3), ("_deg", 2), ("_s", 3), ("_pct", 2), ("score", 1))
SUMMARY_SIGNIFICANT = 4


def round_half_away(x, decimals):
    """x to `decimals` after the point, halves away from zero (0.125 -> 0.13, -0.125 -> -0.13), as
    summary_precision.h rounds; -0.0 comes back 0.0. Python's round() would round halves to even."""
    scaled = abs(x) * 10 ** decimals if decimals >= 0 else abs(x) / 10 ** -decimals
    if not math.isfinite(scaled) or scaled >= 2 ** 52:
        return x
    whole = math.floor(scaled)
    whole += 1 if scaled - whole >= 0.5 else 0
    if whole == 0:
        return 0.0
    return math.copysign(whole / 10 ** decimals if decimals >= 0 else float(whole * 10 ** -decimals), x)


def for_people(value, key=""):
    """A copy of `value` (JSON data) with every float rounded to its key's precision
    (SUMMARY_DECIMALS); ints, strings, booleans and None as they are."""
    if isinstance(value, dict):
        return {k: for_people(v, k) for k, v in value.items()}
    if isinstance(value, list):
        return [for_people(v, key) for v in value]
    if not isinstance(value, float) or not math.isfinite(value):
        return value
    if value == 0.0:
        return 0.0  # also -0.0
    for suffix, decimals in SUMMARY_DECIMALS:
        if key.endswith(suffix):
            return round_half_away(value, decimals)
    return round_half_away(value, SUMMARY_SIGNIFICANT - 1 - math.floor(math.log10(abs(value))))

class HeartbeatWatch:
    """Listens (receive only) to the heartbeat channel of a udpm LCM network, so that a station
    launcher, which has no physics-proc of its own to wait for, sees when the session is over.
    LCM's small-message datagram: uint32 magic "LC02", uint32 sequence, channel name + NUL,
    payload. Heartbeats are small; fragmented ("LC03") datagrams are other channels and ignored."""

    def __init__(self, url, decoder):
        m = re.match(r"udpm://([0-9.]+):(\d+)", url)
        if not m:
            raise ValueError(f"not a udpm URL: {url}")
        group, port = m.group(1), int(m.group(2))
        self.decoder = decoder
        self.last_seen = {}  # "process/station" -> time.monotonic()
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        if hasattr(socket, "SO_REUSEPORT"):
            self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
        self.sock.bind(("", port))
        membership = struct.pack("4s4s", socket.inet_aton(group), socket.inet_aton("0.0.0.0"))
        self.sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, membership)
        self.sock.setblocking(False)

    def poll(self, max_datagrams=2000):
        for _ in range(max_datagrams):
            try:
                data = self.sock.recv(65536)
            except (BlockingIOError, InterruptedError):
                return
            if len(data) < 9 or data[:4] != b"LC02":
                continue
            end = data.find(b"\0", 8)
            if end < 0 or data[8:end] != b"heartbeat":
                continue
            msg = self.decoder.decode_channel("heartbeat", data[end + 1:])
            if msg is not None and (msg.get("_sender") == "physics" or msg["process"] != "physics-proc"):
                self.last_seen[f"{msg['process']}/{msg['station_id']}"] = time.monotonic()

    def physics_silent_s(self):
        """Seconds since the last physics-proc heartbeat; None if none was ever seen."""
        seen = [t for k, t in self.last_seen.items() if k.startswith("physics-proc/")]
        return time.monotonic() - max(seen) if seen else None


class Launcher:
    def __init__(self, args):
        self.args = args
        self.out = args.out
        self.children = []          # Child, in start order
        self.stop_reason = None
        self.signals = 0
        self.start = time.monotonic()
        # A human session has no deadline unless one is given (--timeout-s 0 = none).
        self.deadline = self.start + args.timeout_s if args.timeout_s > 0 else float("inf")
        self.log_file = None
        self.report_lines = None  # while the report is written: its lines, for summary.txt
        self.physics_gone = False   # station roles: the session's physics-proc stopped
        self.roster = None
        self.roster_file = self.key_dir = None
        self.temp_keys = False
        self.record_failure = None  # {"wall_s", "sim_s", "reason", "action"} once recording failed
        self.notice_sender = None
        self.human = not args.headless and not args.scripted
        stations = [st for st in STATIONS if args.role in ("all", st)]
        if args.instructor_station:
            stations.append("instructor")  # a third column: its window above, its orbit view below
        self.windows = tile(stations, screen_size(args.screen)) if not args.headless else {}

    # ------------------------------------------------------------ logging

    def log(self, text):
        line = f"[{time.monotonic() - self.start:7.2f} s] {text}"
        print(line, flush=True)
        if self.report_lines is not None:
            self.report_lines.append(text)
        if self.log_file:
            try:
                self.log_file.write(line + "\n")
                self.log_file.flush()
            except OSError as e:  # a full disk: say so once, keep going on the terminal
                self.log_file = None
                print(f"[{time.monotonic() - self.start:7.2f} s] cannot write launcher.log ({e}): "
                      f"this terminal is the only record from here on", flush=True)

    # ------------------------------------------------------------ processes

    def spawn(self, name, argv, group, nice=0):
        """Starts one child in its own session (a terminal's Ctrl-C reaches only the launcher,
        which then stops the children in order). Output goes to OUT/<name>.log. nice > 0 lowers
        its priority (any user may): the renderers yield the CPU to physics, the consoles and the
        logger, so that a busy machine drops frames rather than commands or records."""
        out = open(os.path.join(self.out, name + ".log"), "wb")
        self.log(f"start {name}: {' '.join(argv)}")
        proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                start_new_session=True, cwd=REPO,
                                preexec_fn=(lambda: os.nice(nice)) if nice > 0 else None)
        out.close()
        child = Child(name, argv, proc, group)
        self.children.append(child)
        return child

    def stop_group(self, group):
        procs = [c for c in self.children if c.group == group and c.proc.poll() is None]
        if not procs:
            return
        for c in procs:
            self.log(f"stop {c.name} (SIGINT)")
            c.stopped_by_us = True
            try:
                c.proc.send_signal(signal.SIGINT)
            except ProcessLookupError:
                pass
        end = time.monotonic() + STOP_GRACE_S
        signals_before = self.signals
        while time.monotonic() < end and any(c.proc.poll() is None for c in procs):
            if self.signals >= 2 and self.signals > signals_before:
                break  # a second Ctrl-C: no more waiting
            time.sleep(0.05)
        for c in procs:
            if c.proc.poll() is None:
                self.log(f"{c.name} still running after {STOP_GRACE_S:.0f} s: SIGKILL")
                c.proc.kill()
                c.proc.wait()

    def stop_all(self):
        for group in ("instructor", "station", "physics", "logger"):
            if group == "logger":
                time.sleep(0.3)  # let the last messages reach the logger
            self.stop_group(group)
        for c in self.children:
            if c.reported is False:
                c.reported = True
                self.log(f"{c.name} exited with {c.proc.returncode}")
                if c.proc.returncode not in (0, None) and not c.stopped_by_us:
                    self.log(f"  {c.name} said: {self.last_lines(c.name, 3)}")

    def on_signal(self, signum, _frame):
        self.signals += 1
        if self.stop_reason is None:
            self.stop_reason = f"signal {signal.Signals(signum).name}"

    # ------------------------------------------------------------ commands

    # ------------------------------------------------------------ session and keys

    def make_session(self):
        """A fresh session (private-namespace rig) or the given roster and key folder (LAN)."""
        a = self.args
        if a.roster:
            self.roster_file, self.key_dir = os.path.abspath(a.roster), os.path.abspath(a.key_dir)
        else:
            self.key_dir = tempfile.mkdtemp(prefix="crane-rig-keys-")
            self.temp_keys = True
            r = subprocess.run([self.binary("libs/transport/tools/rig-keys"), "new-session", "--out", self.key_dir,
                                "--lcm-url", a.lcm_url], capture_output=True, text=True)
            if r.returncode != 0:
                raise SystemExit(f"rig_launcher: rig-keys failed: {r.stderr.strip()}")
            self.roster_file = os.path.join(self.out, "roster.yaml")
            shutil.copyfile(os.path.join(self.key_dir, "roster.yaml"), self.roster_file)
        self.roster = rig_trust.Roster(self.roster_file)
        self.log(f"session {self.roster.session_id}: roster {self.roster_file}, keys in {self.key_dir}")

    def write_metadata(self):
        """OUT/session.json: what re-running the session needs besides its log (scenario and plan
        with their SHA-256, the roster, the software, when it started). physics-proc --resimulate
        reads it."""
        a = self.args

        def file_entry(path):
            try:
                with open(path, "rb") as f:
                    digest = hashlib.sha256(f.read()).hexdigest()
            except OSError as e:
                return {"path": os.path.abspath(path), "sha256": None, "error": str(e)}
            return {"path": os.path.abspath(path), "sha256": digest}

        try:
            version = subprocess.run(["git", "-C", REPO, "describe", "--always", "--dirty"], capture_output=True,
                                     text=True, timeout=5).stdout.strip() or "unknown"
        except (OSError, subprocess.SubprocessError):
            version = "unknown"
        meta = {"session_id": self.roster.session_id, "roster": os.path.abspath(self.roster_file),
                "scenario": file_entry(a.scenario), "plan": file_entry(a.plan),
                "lesson": file_entry(a.lesson) if a.lesson else None,
                "tailing_curve": file_entry(self.tailing_curve()) if self.tailing_curve() else None,
                "software_version": version, "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                "lcm_url": a.lcm_url, "time_scale": a.time_scale, "role": a.role,
                "log": os.path.join(os.path.abspath(self.out), "session.lcmlog")}
        path = os.path.join(self.out, "session.json")
        try:
            with open(path, "w") as f:
                json.dump(meta, f, indent=1)
        except OSError as e:
            self.log(f"cannot write {path} ({e}): the session cannot be re-run from its folder alone")

    def key(self, member):
        return os.path.join(self.key_dir or "KEYS", f"{member}.key")

    def identity(self, member):
        if self.roster_file is None:  # --dry-run: no session is made
            return ["--roster", "ROSTER", "--key", f"KEYS/{member}.key"]
        return ["--roster", self.roster_file, "--key", self.key(member)]

    def drop_keys(self):
        if self.temp_keys:
            shutil.rmtree(self.key_dir, ignore_errors=True)

    def binary(self, relpath):
        path = os.path.join(self.args.build_dir, relpath)
        if not os.access(path, os.X_OK):
            raise SystemExit(f"rig_launcher: {path} is not built (cmake --build {self.args.build_dir})")
        return path

    def physics_argv(self):
        a = self.args
        return [self.binary("physics-proc/physics-proc"), "--scenario", a.scenario, "--lcm-url", a.lcm_url,
                "--watchdog-ms", str(a.watchdog_ms), "--time-scale", str(a.time_scale),
                "--end-after-set-down-s", str(a.end_after_set_down_s),
                "--summary", os.path.join(self.out, "physics_summary.json")] + self.identity("physics") + \
            (["--tailing-curve", self.tailing_curve()] if self.tailing_curve() else [])

    def tailing_curve(self):
        """The planned tailing curve the assessment compares the tilt with: --tailing-curve, else
        the plan's own (PLAN_curve.yaml beside it) where there is one."""
        if self.args.tailing_curve:
            return self.args.tailing_curve
        sibling = os.path.splitext(self.args.plan)[0] + "_curve.yaml"
        return sibling if os.path.exists(sibling) else None

    def console_argv(self, station):
        a = self.args
        crane, _ = STATIONS[station]
        # The scenario always: with a script it names the plan's cranes, without one it gives the
        # motion panel its axis limits.
        argv = [self.binary("operator-console/operator-console"), "--crane", crane, "--lcm-url", a.lcm_url,
                "--scenario", a.scenario, "--summary", os.path.join(self.out, f"console_{station}.json")]
        argv += self.identity(station)
        if a.headless:
            argv += ["--headless", "--script", a.plan, "--duration-s", str(int(a.timeout_s))]
            return argv
        if a.scripted:
            argv += ["--script", a.plan]
        x, y, w, h = self.windows[station]["console"]
        argv += ["--window", f"{w}x{h}", "--window-pos", f"{x},{y}",
                 "--gamepad-index", str(list(STATIONS).index(station))]
        return argv

    def render_argv(self, station):
        a = self.args
        _, camera = STATIONS[station]
        argv = [self.binary("render-proc/render-proc"), "--lcm-url", a.lcm_url, "--camera", camera]
        argv += self.identity(RENDER_KEYS[station])
        if a.headless:
            shot = os.path.join(self.out, f"live_{station}_{camera}_t{LIVE_SCREENSHOT_AT_S:.0f}.png")
            argv += ["--headless", "--screenshot", shot, "--at", str(LIVE_SCREENSHOT_AT_S),
                     "--timeout-s", str(int(a.timeout_s)), "--width", "960", "--height", "540"]
        else:
            crane, _ = STATIONS[station]
            x, y, w, h = self.windows[station]["render"]
            argv += ["--station", station, "--title", f"{station} - {crane} crane - {camera} view", "--window-pos", f"{x},{y}",
                     "--width", str(w), "--height", str(h)]
        return argv

    def instructor_argv(self):
        """The instructor's station running a lesson script (instructor-console lesson FILE)."""
        return [self.binary("instructor-console/instructor-console"), "--lcm-url", self.args.lcm_url] + \
            self.identity("instructor") + ["lesson", os.path.abspath(self.args.lesson)]

    def instructor_station_argv(self):
        """The instructor's window (instructor-console window) and an orbit render-proc for the
        instructor, in the third column of the tiling."""
        x, y, w, h = self.windows["instructor"]["console"]
        window = [self.binary("instructor-console/instructor-console"), "--lcm-url", self.args.lcm_url] + \
            self.identity("instructor") + ["window", "--x", str(x), "--y", str(y), "--width", str(max(320, w)),
                                           "--height", str(max(240, h)), "--title", "instructor - site overview and controls",
                                           "--screenshot", os.path.join(self.out, "instructor_window.png")]
        x, y, w, h = self.windows["instructor"]["render"]
        render = [self.binary("render-proc/render-proc"), "--lcm-url", self.args.lcm_url, "--camera", "orbit",
                  "--station", "instructor"] + self.identity("render-instructor") + \
            ["--title", "instructor - orbit view", "--window-pos", f"{x},{y}", "--width", str(w), "--height", str(h),
             "--max-fps", str(INSTRUCTOR_RENDER_FPS)]
        return window, render

    def logger_argv(self):
        lcm_logger = shutil.which("lcm-logger")
        if not lcm_logger:
            raise SystemExit("rig_launcher: lcm-logger not found (Debian package liblcm-bin)")
        return [lcm_logger, f"--lcm-url={self.args.lcm_url}", "-q", os.path.join(self.out, "session.lcmlog")]

    def plan_commands(self):
        """(name, argv, group) in start order: the logger first so that it records everything,
        physics-proc last so that every station sees the first world states. (A scripted console
        that joins after the plan's first relative goto, at sim 2 s, follows its partner's goto
        from another starting point and its plan-wide `reached` wait never comes true.)"""
        role = self.args.role
        cmds = []
        if role in ("all", "physics"):
            cmds.append(("lcm-logger", self.logger_argv(), "logger"))
        for station in STATIONS:
            if role in ("all", station):
                cmds.append((f"console_{station}", self.console_argv(station), "station"))
                if not self.args.no_render:
                    cmds.append((f"render_{station}", self.render_argv(station), "station"))
        if role in ("all", "physics"):
            cmds.append(("physics-proc", self.physics_argv(), "physics"))
            if self.args.lesson:
                cmds.append(("instructor", self.instructor_argv(), "instructor"))
            if self.args.instructor_station:
                window, render = self.instructor_station_argv()
                cmds.append(("instructor_window", window, "instructor"))
                if not self.args.no_render:
                    cmds.append(("render_instructor", render, "instructor"))
        return cmds

    # ------------------------------------------------------------ watching

    def child(self, name):
        return next((c for c in self.children if c.name == name), None)

    def watch(self):
        physics = self.child("physics-proc")
        logger = self.child("lcm-logger")
        consoles = [c for c in self.children if c.name.startswith("console_")]
        log_path = os.path.join(self.out, "session.lcmlog")
        last_size, last_growth = -1, time.monotonic()
        physics_ended_at = consoles_ended_at = None
        watch = None
        if physics is None and consoles:
            try:
                watch = HeartbeatWatch(self.args.lcm_url, rig_lcmlog.Decoder(roster=self.roster))
            except (OSError, ValueError) as e:
                self.log(f"cannot watch heartbeats ({e}): the session ends with the console or --timeout-s")
        follower = rig_lcmlog.LogFollower(log_path, rig_lcmlog.Decoder(roster=self.roster)) \
            if logger is not None and physics is not None else None
        next_progress = time.monotonic() + PROGRESS_S
        while self.stop_reason is None:
            if follower is not None and time.monotonic() >= next_progress:
                next_progress += PROGRESS_S
                self.progress(follower)
            if watch is not None:
                watch.poll()
                silent = watch.physics_silent_s()
                if silent is not None and silent > PHYSICS_SILENT_S:
                    self.physics_gone = True
                    self.stop_reason = f"physics-proc gone (no heartbeat for {PHYSICS_SILENT_S:.0f} s)"
                    break
            now = time.monotonic()
            if now > self.deadline:
                self.stop_reason = f"timeout ({self.args.timeout_s:.0f} s)"
                break
            for c in self.children:
                rc = c.proc.poll()
                if rc is not None and c.reported is False:
                    c.reported = True
                    self.log(f"{c.name} exited with {rc}")
                    if rc != 0 and not c.stopped_by_us:
                        # Its own words reach the terminal, not only its log file.
                        self.log(f"  {c.name} said: {self.last_lines(c.name, 3)}")
                        self.log(f"  (all of it in {os.path.join(self.out, c.name + '.log')})")
            if physics is not None and physics.proc.poll() is not None:
                if physics_ended_at is None:
                    physics_ended_at = now
                if all(c.proc.poll() is not None for c in consoles) or now - physics_ended_at > CONSOLE_GRACE_S:
                    self.stop_reason = f"physics-proc ended ({physics.proc.returncode})"
                    break
            for c in consoles:
                rc = c.proc.poll()
                if rc is not None and rc != 0 and physics_ended_at is None:
                    self.stop_reason = f"{c.name} failed ({rc})"
                if rc == 0 and self.human and not c.closed_noted:
                    # One trainee closing their console ends nothing for the other one.
                    c.closed_noted = True
                    self.log(f"{c.name} closed by its operator")
            if self.human and consoles and all(c.proc.poll() == 0 for c in consoles):
                self.stop_reason = "the operators closed their consoles"
            if self.stop_reason:
                break
            if not self.human and consoles and all(c.proc.poll() is not None for c in consoles):
                if physics is None:
                    self.stop_reason = "console ended"
                    break
                consoles_ended_at = consoles_ended_at or now
                if now - consoles_ended_at > PHYSICS_GRACE_S:
                    self.stop_reason = "consoles ended their plans; physics-proc did not end the lift"
                    break
            if logger is not None and physics is not None and physics.proc.poll() is None and \
                    self.record_failure is None:
                size = os.path.getsize(log_path) if os.path.exists(log_path) else 0
                if size != last_size:
                    last_size, last_growth = size, now
                rc = logger.proc.poll()
                if rc is not None:
                    logger.reported = True
                    self.recording_failed(f"lcm-logger exited with {rc} ({self.last_lines('lcm-logger', 1)})")
                elif now - last_growth > RECORD_STALL_S:
                    self.recording_failed(f"{log_path} did not grow for {RECORD_STALL_S:.0f} s")
                if self.record_failure and self.args.on_record_failure == "stop":
                    self.stop_reason = f"recording failed: {self.record_failure['reason']}"
                    break
            time.sleep(POLL_S)
        self.log(f"session ends: {self.stop_reason}")

    def progress(self, follower):
        """One line of how the lift goes, from the newest world state in the log."""
        try:
            w = follower.poll()
        except (OSError, ValueError) as e:
            self.log(f"progress: cannot read the log ({e})")
            return
        if w is not None:
            self.log("progress: " + rig_lcmlog.progress_line(w))

    # ------------------------------------------------------------ recording

    def last_lines(self, name, count=3):
        """The last lines of a child's output (its log in OUT), for the terminal."""
        try:
            with open(os.path.join(self.out, name + ".log"), errors="replace") as f:
                lines = [line.rstrip() for line in f if line.strip()]
            return " | ".join(rig_lcmlog.printable(line) for line in lines[-count:]) or "no output"
        except OSError as e:
            return f"its log is unreadable: {e}"

    def recorded_until_s(self):
        """Sim time of the last world state in the session log, or None."""
        last = None
        try:
            for _, channel, data in rig_lcmlog.read_log(os.path.join(self.out, "session.lcmlog"), {"world_state"}):
                last = data
        except (OSError, ValueError):
            pass
        msg = rig_lcmlog.Decoder().decode_channel("world_state", last) if last is not None else None
        return msg["utime"] * 1e-6 if msg else None

    def recording_failed(self, reason):
        """Tells every station (a signed session_notice that physics turns into an alarm), notes
        what was lost from when, and leaves the policy to the caller."""
        wall_s = time.monotonic() - self.start
        sim_s = self.recorded_until_s()
        action = {"continue": 0, "pause": 1, "stop": 2}[self.args.on_record_failure]
        since = f"sim t = {sim_s:.1f} s" if sim_s is not None else "the start"
        text = f"{reason}; nothing is recorded after {since}"
        self.record_failure = {"wall_s": round(wall_s, 1), "recorded_until_sim_s": sim_s, "reason": reason,
                               "action": self.args.on_record_failure}
        self.log(f"RECORDING FAILED at {wall_s:.1f} s wall: {reason}; nothing is recorded after {since}; "
                 f"the stations are told; policy: {self.args.on_record_failure}")
        try:
            self.publish_notice(text[:250], action)
            self.record_failure["stations_told"] = True
        except (OSError, rig_trust.TrustError, ValueError) as e:
            self.log(f"  cannot tell the stations: {e}")
            self.record_failure["stations_told"] = False

    def publish_notice(self, text, action):
        """One lcmt_session_notice, signed with the launcher's key, sent twice (same sequence)."""
        decoder = rig_lcmlog.Decoder()
        if self.notice_sender is None:
            self.notice_sender = rig_trust.Signer(self.roster, self.key("launcher"),
                                                  decoder.fingerprints[rig_trust.ENVELOPE_TYPE])
        raw = rig_lcmlog.printable(text).encode() + b"\0"
        payload = (struct.pack(">Qqqbb", decoder.fingerprints["lcmt_session_notice"], int(time.time() * 1e6),
                               self.notice_sender.counter, 1, action) + struct.pack(">i", len(raw)) + raw)
        # Twice, one notice sequence, each copy sealed anew (its own counter: not a replay).
        for _ in range(2):
            rig_lcmlog.publish_udpm(self.args.lcm_url, "session_notice", self.notice_sender.seal("session_notice", payload))
            time.sleep(0.5)

    # ------------------------------------------------------------ after the session

    def screenshots(self):
        log_path = os.path.join(self.out, "session.lcmlog")
        if not os.path.exists(log_path) or os.path.getsize(log_path) == 0:
            self.log("no session log: no screenshots")
            return []
        try:
            line = rig_lcmlog.timeline(log_path, rig_lcmlog.Decoder())
        except (OSError, ValueError) as e:
            self.log(f"cannot read {log_path}: {e}")
            return []
        self.log(f"timeline (sim s): {json.dumps(line)}")
        try:
            with open(os.path.join(self.out, "timeline.json"), "w") as f:
                json.dump(line, f, indent=1)
        except OSError as e:
            self.log(f"cannot write timeline.json ({e})")
        if line["first"] is None:
            return []
        first, last = line["first"], line["last"]
        times = [("lying", 5.0), ("mid-tail", 150.0)]
        if line["before_slew"] is not None:
            times.append(("vertical", line["before_slew"]))
        times.append(("set-down", last - 0.5))
        render = self.binary("render-proc/render-proc")
        shots = []
        for label, t in times:
            t = min(max(t, first + 0.2), last - 0.2)
            for camera in REPLAY_CAMERAS:
                if self.signals:
                    self.log("interrupted: no more screenshots")
                    return shots
                remaining = self.deadline - time.monotonic()
                if remaining < 5:
                    self.log(f"out of time (--timeout-s): screenshot {label} {camera} skipped")
                    continue
                png = os.path.join(self.out, f"shot_{camera}_{t:.0f}.png")
                argv = [render, "--log", log_path, "--roster", self.roster_file, "--headless", "--screenshot", png,
                        "--at", f"{t:.3f}",
                        "--camera", camera, "--timeout-s", str(int(min(60, remaining)))]
                try:
                    r = subprocess.run(argv, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                       timeout=min(90, remaining), cwd=REPO)
                    ok = r.returncode == 0 and os.path.exists(png)
                    detail = r.stderr.strip().splitlines()[-1:] if r.stderr else []
                except subprocess.TimeoutExpired:
                    ok, detail = False, ["timed out"]
                self.log(f"screenshot {label} t={t:.1f} s {camera}: {'ok ' + png if ok else 'FAILED'} "
                         f"{' '.join(detail)}")
                if ok:
                    shots.append(png)
        return shots

    def report_lift(self, s, result):
        """The scripted lift's figures; True if it completed."""
        ended, exploded = bool(s.get("lift_ended")), bool(s.get("exploded"))
        load = s.get("load", {})
        self.log(f"lift {'COMPLETED' if ended else 'NOT completed'}: {s.get('sim_time_s', 0):.1f} s sim in "
                 f"{s.get('wall_time_s', 0):.1f} s wall (time scale {s.get('time_scale', '?')}), "
                 f"exploded={exploded}, collisions {s.get('collisions')}")
        self.log(f"  load: final tilt {load.get('final_tilt_deg', float('nan')):.2f} deg, "
                 f"set-down error {load.get('set_down_error_m', float('nan')):.3f} m")
        for c in s.get("cranes", []):
            released = c.get("released_at_s")
            self.log(f"  {c.get('name'):>5}: {peaks(c)}, " +
                     (f"rigging released at sim {released:.1f} s" if released is not None else "rigging never released"))
        self.log(f"  link losses {s.get('link_losses')}, overruns {s.get('overruns')}, "
                 f"rejected packets {s.get('rejected_packets')}, commands rejected {s.get('commands_rejected')}")
        result["physics"] = {"lift_ended": ended, "exploded": exploded,
                             "final_tilt_deg": load.get("final_tilt_deg"),
                             "set_down_error_m": load.get("set_down_error_m")}
        # The figures decide, not only "ended": a lift that ends away from its target is no success.
        reasons = []
        if not ended:
            reasons.append(f"the lift did not end ({s.get('end_reason')})")
        if exploded:
            reasons.append(f"the simulation was stopped: {s.get('stop_reason')}")
        err = load.get("set_down_error_m")
        if err is None:
            reasons.append("no set-down error in the summary")
        elif err > self.args.max_set_down_error_m:
            reasons.append(f"set-down error {err:.3f} m above {self.args.max_set_down_error_m} m")
        tilt = load.get("final_tilt_deg")
        if tilt is None:
            reasons.append("no final tilt in the summary")
        elif abs(tilt - 90.0) > self.args.max_tilt_error_deg:
            reasons.append(f"final tilt {tilt:.2f} deg more than {self.args.max_tilt_error_deg} deg off vertical")
        for c in s.get("cranes", []):
            # The LMI judges the filtered reading (a snatch it rightly ignored is no overload).
            pct = lmi_peak_pct(c)
            if pct > 100.0:
                reasons.append(f"{c.get('name')} overloaded: LMI reading peaked at {pct:.1f} % of chart")
        a = s.get("assessment")
        if a:
            worst = sorted((i for i in a.get("breakdown", []) if i.get("penalty", 0) > 0),
                           key=lambda i: -i["penalty"])[:3]
            costs = ", ".join(f"{i['figure']} ({i['who']}) {i['value']:.3g} {i['unit']}: -{i['penalty']:.1f}"
                              for i in worst)
            self.log(f"  assessment: score {a.get('score', 0):.1f}/100" + (f"; cost most: {costs}" if costs else ""))
            result["physics"]["assessment_score"] = a.get("score")
        lesson = self.child("instructor")
        if lesson is not None:
            if lesson.proc.returncode == 0:
                self.log(f"  lesson {self.args.lesson}: every step taken")
            else:
                reasons.append(f"the lesson {self.args.lesson} stopped (instructor-console exit {lesson.proc.returncode}): "
                               f"{self.last_lines('instructor', 1)}")
        for r in reasons:
            self.log(f"  NOT OK: {r}")
        result["physics"]["not_ok"] = reasons
        return not reasons

    def report_human(self, s, result):
        """A session people drove and ended: what each crane did. True unless something failed
        (the simulation's guard stopped it, or a process crashed: judged by the caller too)."""
        exploded = bool(s.get("exploded"))
        by_people = self.stop_reason is not None and (self.stop_reason.startswith("signal") or
                                                      self.stop_reason.startswith("the operators"))
        if s.get("lift_ended"):  # the trainees completed the lift: physics ended it, a normal end
            by_people = True
            self.log("the trainees completed the lift: the vessel stands set down")
        self.log(f"session ended by the operators ({self.stop_reason}) after {s.get('sim_time_s', 0):.1f} s of sim "
                 f"time" if by_people else f"session ended: {self.stop_reason}")
        for c in s.get("cranes", []):
            a, b = c.get("initial_joints") or {}, c.get("final_joints") or {}
            moved = ", ".join(f"{key[:-2] if key.endswith('_m') else key[:-4]} {a.get(key, 0):.2f} -> {b.get(key, 0):.2f}"
                              f" {'m' if key.endswith('_m') else 'deg'}"
                              for key in ("travel_m", "slew_deg", "boom_angle_deg", "rope_length_m")
                              if abs(b.get(key, 0) - a.get(key, 0)) > 1e-3)
            self.log(f"  {c.get('name'):>5}: {moved or 'not moved'}; {peaks(c)}, "
                     f"rigging tied {c.get('final_tied_slings')}")
        self.log(f"  collisions {s.get('collisions')}, link losses {s.get('link_losses')}, "
                 f"commands rejected {s.get('commands_rejected')}")
        if exploded:
            self.log(f"  the simulation was stopped: {s.get('stop_reason')}")
        result["physics"] = {"ended_by_people": by_people, "exploded": exploded, "sim_time_s": s.get("sim_time_s")}
        failed = [c.name for c in self.children
                  if c.proc.returncode not in (0, None) and not (c.group == "logger" and c.stopped_by_us)]
        if failed:
            self.log(f"  failed: {', '.join(f'{n} ({self.child(n).proc.returncode})' for n in failed)}")
        return by_people and not exploded and not failed

    def report(self):
        """Prints the human summary (and writes it to summary.txt); returns the exit status."""
        self.report_lines = []
        summary_path = os.path.join(self.out, "physics_summary.json")
        result = {"stop_reason": self.stop_reason, "role": self.args.role, "out": self.out,
                  "children": {c.name: c.proc.returncode for c in self.children}}
        ok = True
        lift_ended = False  # physics-proc ended the lift itself (the load stands set down)
        if self.args.role in ("all", "physics"):
            try:
                s = json.load(open(summary_path))
                lift_ended = bool(s.get("lift_ended"))
            except FileNotFoundError:
                physics = self.child("physics-proc")
                why = " (it ended before it could write one: its message is above)" if physics is not None and \
                    physics.proc.returncode not in (0, None) else ""
                self.log(f"no physics summary{why}")
                s = None
            except (OSError, ValueError) as e:
                self.log(f"physics summary unreadable ({e})")
                s = None
            if s is None:
                ok = False
            elif self.human:
                ok = self.report_human(s, result)
            else:
                ok = self.report_lift(s, result)
        for station in STATIONS:
            c = self.child(f"console_{station}")
            if c is None:
                continue
            detail = ""
            cs = {}
            try:
                cs = json.load(open(os.path.join(self.out, f"console_{station}.json")))
                plan = cs.get("plan") or {}
                detail = (f" ({cs.get('exit_reason')}; plan step {plan.get('next_step')}/{plan.get('steps')}, "
                          f"rejected packets {cs.get('rejected_packets')})")
            except (OSError, ValueError):
                pass
            # A plan may still wait for its final settle when physics-proc ends the lift.
            plan = cs.get("plan") or {}
            physics_ended = self.physics_gone or bool(lift_ended)
            ended_with_physics = physics_ended and plan and not plan.get("failed", True)
            if c.stopped_by_us and ended_with_physics:
                self.log(f"  {station} console: stopped by the launcher once physics-proc had ended the lift (its "
                         f"plan at step {plan.get('next_step')}/{plan.get('steps')}, not failed; rejected packets "
                         f"{cs.get('rejected_packets')})")
            else:
                self.log(f"  {station} console exited with {c.proc.returncode}{detail}")
            if self.args.role == station:
                ok = c.proc.returncode == 0 or bool(ended_with_physics)
                # Any other process of this station that failed (a renderer that crashed) counts too.
                for other in self.children:
                    if other is not c and other.group == "station" and other.proc.returncode not in (0, None) \
                            and not other.stopped_by_us:
                        self.log(f"  {other.name} failed ({other.proc.returncode})")
                        ok = False
        if self.record_failure is not None:
            result["recording_failure"] = self.record_failure
            self.log(f"  RECORDING FAILED: {self.record_failure['reason']}; recorded until sim t = "
                     f"{self.record_failure['recorded_until_sim_s']} s; stations told: "
                     f"{self.record_failure.get('stations_told')}")
            ok = False
        result["ok"] = ok
        try:
            with open(os.path.join(self.out, "launcher_summary.json"), "w") as f:
                json.dump(for_people(result), f, indent=1)
        except OSError as e:
            self.log(f"cannot write launcher_summary.json ({e}); the summary above is the record")
        self.log(f"session {'OK' if ok else 'FAILED'}; everything is in {self.out}/")
        lines, self.report_lines = self.report_lines, None
        try:
            with open(os.path.join(self.out, "summary.txt"), "w") as f:
                f.write(f"Session {self.roster.session_id if self.roster else '?'} ({self.out})\n")
                f.write("\n".join(lines) + "\n")
        except OSError as e:
            self.log(f"cannot write summary.txt ({e}); the summary above is the record")
        return 0 if ok else 1

    def run(self):
        os.makedirs(self.out, exist_ok=True)
        self.log_file = open(os.path.join(self.out, "launcher.log"), "a")
        a = self.args
        self.log(f"rig_launcher: role {a.role}, {'headless' if a.headless else 'windowed'}, url {a.lcm_url}"
                 f"{' (private network namespace)' if a.private_netns_inner else ''}, time scale {a.time_scale}")
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(sig, self.on_signal)
        try:
            self.make_session()
            self.write_metadata()
            for name, argv, group in self.plan_commands():
                if self.stop_reason:
                    break
                if group == "physics" and len(self.children) > 1:
                    time.sleep(1.5)  # the stations and the logger subscribe first
                self.spawn(name, argv, group, nice=child_nice(name))
            self.watch()
        finally:
            self.stop_all()
            self.drop_keys()
        if a.headless and a.role in ("all", "physics") and not a.no_screenshots:
            self.screenshots()
        return self.report()


class Child:
    def __init__(self, name, argv, proc, group):
        self.name, self.argv, self.proc, self.group = name, argv, proc, group
        self.stopped_by_us = False
        self.reported = False
        self.closed_noted = False


def url_ttl(url):
    m = re.search(r"[?&]ttl=(\d+)", url)
    return int(m.group(1)) if m else 0  # LCM's udpm default ttl is 0


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="See the header of tools/rig_launcher.py for the details.")
    p.add_argument("--role", choices=("all", "physics", "station-a", "station-b"), default="all")
    p.add_argument("--lcm-url", help="join this LCM network (ttl 0 or 1) instead of a private namespace")
    p.add_argument("--headless", action="store_true", help="no windows even with $DISPLAY")
    p.add_argument("--scripted", action="store_true", help="windowed consoles run the plan too")
    p.add_argument("--time-scale", type=float, help="sim seconds per wall second (8 headless, 1 windowed)")
    p.add_argument("--timeout-s", type=float,
                   help="bound on the whole run, wall seconds (240 headless; 1800 windowed scripted, where "
                        "the lift runs in real time, ~7 min; none for a human session: 0 = none)")
    p.add_argument("--screen", help="screen size WIDTHxHEIGHT for tiling the windows (default: xdpyinfo)")
    p.add_argument("--out", help="session folder (default out/session-<timestamp>, or under $RIG_OUT_ROOT)")
    p.add_argument("--build-dir", default=os.environ.get("RIG_BUILD_DIR", os.path.join(REPO, "build")))
    p.add_argument("--scenario", default="configs/tailing_lift.yaml")
    p.add_argument("--plan", default="configs/plans/tailing_lift.yaml")
    p.add_argument("--watchdog-ms", type=float, default=500.0)
    # 1 s, not longer: physics-proc counts the vessel as standing while more than 90 % of its
    # weight is on supports, and after the plan's last stop the vessel rocks on its foundation
    # with the main rope just taut, so that share flickers (0.4 .. 1.0) and runs of "standing"
    # last 0.1 .. 2 s (measured from a session log); a 5 s window was never met.
    p.add_argument("--end-after-set-down-s", type=float, default=1.0,
                   help="physics-proc ends the lift this long (sim) after the vessel stands set down")
    p.add_argument("--no-render", action="store_true", help="start no render-proc")
    p.add_argument("--lesson", help="run this lesson script from the instructor's station "
                   "(configs/lessons/*.yaml); with --role all or physics")
    p.add_argument("--tailing-curve", help="the planned tailing curve for the assessment (default: the plan's "
                   "PLAN_curve.yaml where it exists; make one with physics-proc --headless --write-tailing-curve)")
    p.add_argument("--instructor-station", action="store_true",
                   help="windowed sessions: also the instructor's station (its window and an orbit view), "
                        "tiled as a third column; with --role all or physics")
    p.add_argument("--roster", help="the session roster (a real LAN; default: a fresh session)")
    p.add_argument("--key-dir", help="with --roster: the folder of this host's member keys")
    p.add_argument("--max-set-down-error-m", type=float, default=0.2,
                   help="a lift is OK only if the vessel ends this close to its foundation's centre")
    p.add_argument("--max-tilt-error-deg", type=float, default=2.0,
                   help="... and this close to vertical")
    p.add_argument("--on-record-failure", choices=("stop", "pause", "continue"), default="stop",
                   help="what the session does when the recording fails (default stop)")
    p.add_argument("--no-screenshots", action="store_true", help="no replay screenshots at the end")
    p.add_argument("--dry-run", action="store_true", help="print the commands and exit")
    p.add_argument("--private-netns-inner", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    if not a.headless and not os.environ.get("DISPLAY"):
        a.headless = True
    if a.time_scale is None:
        a.time_scale = 8.0 if a.headless else 1.0
    if a.timeout_s is None:
        a.timeout_s = 240.0 if a.headless else (1800.0 if a.scripted else 0.0)
    if a.screen is not None:
        m = re.fullmatch(r"(\d+)x(\d+)", a.screen)
        if not m or not (640 <= int(m.group(1)) <= 16384 and 480 <= int(m.group(2)) <= 16384):
            p.error(f"--screen {a.screen}: expected WIDTHxHEIGHT within 640x480 .. 16384x16384")
        a.screen = (int(m.group(1)), int(m.group(2)))
    if not (0.01 <= a.time_scale <= 100):
        p.error("--time-scale must be in [0.01, 100]")
    if a.timeout_s < 0 or (a.timeout_s == 0 and (a.headless or a.scripted)):
        p.error("--timeout-s must be > 0 (0 = no deadline, for a human session only)")
    if a.instructor_station and (a.headless or a.lesson or a.role not in ("all", "physics")):
        p.error("--instructor-station needs a display, --role all or physics, and no --lesson "
                "(one instructor key signs from one process at a time)")
    if bool(a.roster) != bool(a.key_dir):
        p.error("--roster and --key-dir go together")
    if a.lcm_url is not None and url_ttl(a.lcm_url) > 1:
        p.error(f"--lcm-url {a.lcm_url}: ttl must be 0 or 1 (the rig stays on its own LAN)")
    a.build_dir = os.path.abspath(a.build_dir)
    if a.tailing_curve:
        a.tailing_curve = os.path.abspath(a.tailing_curve)
    for name in ("scenario", "plan"):
        path = getattr(a, name)
        if not os.path.isabs(path) and not os.path.exists(path) and os.path.exists(os.path.join(REPO, path)):
            setattr(a, name, os.path.join(REPO, path))
        setattr(a, name, os.path.abspath(getattr(a, name)))
    if a.private_netns_inner or a.dry_run:
        a.out = os.path.abspath(a.out or os.path.join(REPO, "out", "session-dry-run"))
        return a  # the outer launcher has claimed the folder
    if a.out is None:
        # A folder of its own, claimed atomically: two launchers started in the same second get
        # session-<stamp> and session-<stamp>-2.
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        base = os.path.join(os.environ.get("RIG_OUT_ROOT") or os.path.join(REPO, "out"), f"session-{stamp}")
        try:
            os.makedirs(os.path.dirname(base), exist_ok=True)
        except OSError as e:
            p.error(f"cannot make the session folder's parent {os.path.dirname(base)}: {e} (give --out)")
        for n in range(1, 1000):
            candidate = base if n == 1 else f"{base}-{n}"
            try:
                os.mkdir(candidate)
                a.out = candidate
                break
            except FileExistsError:
                continue
            except OSError as e:
                p.error(f"cannot make the session folder {candidate}: {e} (give --out)")
        else:
            p.error(f"no free session folder beside {base}")
    else:
        a.out = os.path.abspath(a.out)
        if os.path.isdir(a.out) and os.listdir(a.out):
            p.error(f"--out {a.out} already holds files (another session?): give a new folder")
        os.makedirs(a.out, exist_ok=True)
    a.out = os.path.abspath(a.out)
    return a


def main(argv):
    args = parse_args(argv)
    if args.lcm_url is None and not args.dry_run:
        # Re-exec inside a private network namespace; the launcher keeps its pid (unshare
        # without --fork), so Ctrl-C and SIGTERM still reach it.
        runner = os.path.join(HERE, "netns", "run_private.sh")
        probe = subprocess.run([runner, "true"], capture_output=True, text=True)
        if probe.returncode != 0:
            who = "root" if os.geteuid() == 0 else f"user {os.getuid()}"
            raise SystemExit(
                f"rig_launcher: cannot make a private network namespace as {who} "
                f"({probe.stderr.strip() or 'unshare failed'}): run as root, or allow unprivileged user "
                "namespaces (sysctl kernel.unprivileged_userns_clone=1), or give --lcm-url for a real LAN")
        inner = [sys.executable, os.path.abspath(__file__)] + argv + [
            "--lcm-url", PRIVATE_URL, "--private-netns-inner", "--out", args.out]
        if args.headless and "--headless" not in argv:
            inner.append("--headless")
        sys.stdout.flush()
        os.execv(runner, [runner] + inner)
    if args.lcm_url is None:
        args.lcm_url = PRIVATE_URL
    launcher = Launcher(args)
    if args.dry_run:
        for name, cmd, _ in launcher.plan_commands():
            print(f"{name}: {' '.join(cmd)}")
        return 0
    return launcher.run()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
