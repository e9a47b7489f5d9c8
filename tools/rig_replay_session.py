#!/usr/bin/env python3
"""rig_replay_session.py: a recorded session shown again on the stations' screens.

    rig_replay_session.py SESSION_FOLDER [--speed X] [--start SIM_S] [--loop A,B] [--no-consoles]
                          [--screen WxH] [--duration-s S] [--build-dir DIR] [--dry-run]

SESSION_FOLDER is one the launcher wrote (session.lcmlog and roster.yaml). Inside a private
network namespace of its own (tools/netns/run_private.sh: nothing reaches a real interface) it
starts rig-replay with its window (the timeline, markers and controls) across the bottom of the
screen, and above it one column per station: station-a's and station-b's cab views and the
instructor's orbit view (render-proc --replay), each station's operator console in replay mode
above its view where the console offers one (--no-consoles: views only). Every window is titled
"replay - ..." and tiled so that none overlaps another. The recorded signatures are checked against
the folder's roster; nothing is published but the recording itself, on rig-replay's own group.

It ends when rig-replay's window is closed (or its --duration-s is over, or Ctrl-C): the views
and consoles are stopped then. Exit 0 when every process ended as asked; 1 if one failed (its
last lines are printed, its log is in SESSION_FOLDER/replay/); 2 on bad arguments or no display.
Python 3 standard library only.
"""
import argparse
import os
import re
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import rig_launcher  # noqa: E402  (screen_size, the stations' cranes and cameras)

REPLAY_URL = "udpm://239.255.76.68:7668?ttl=0"  # rig-replay's default group (transport::kReplayLcmUrl)
CONSOLE_MIN = (320, 240)  # the smallest window operator-console opens, pixels
COLUMNS = (  # (column name, crane for its console or None, camera)
    ("station-a", "main", "cab-main"),
    ("station-b", "tail", "cab-tail"),
    ("instructor", None, "orbit"),
)
STOP_GRACE_S = 5.0


def layout(screen, consoles):
    """{name: (x, y, w, h)}: one column per station above rig-replay's strip; a station's console
    in the top half of its column when consoles are shown."""
    width, height = screen
    timeline_h = max(200, min(300, height // 4))  # rig-replay's window across the bottom
    top = height - timeline_h
    col_w = width // len(COLUMNS)
    out = {"timeline": (0, top, width, timeline_h)}
    for i, (name, crane, _camera) in enumerate(COLUMNS):
        x = i * col_w
        if consoles and crane is not None:
            out[f"console_{name}"] = (x, 0, col_w, top // 2)
            out[f"render_{name}"] = (x, top // 2, col_w, top - top // 2)
        else:
            out[f"render_{name}"] = (x, 0, col_w, top)
    return out


def console_has_replay(binary):
    try:
        help_text = subprocess.run([binary, "--help"], capture_output=True, text=True, timeout=10)
        return "--replay" in help_text.stdout + help_text.stderr
    except (OSError, subprocess.SubprocessError):
        return False


def commands(a, screen):
    """[(name, argv)] in start order: the listeners first, the player last."""
    b = a.build_dir
    roster = os.path.join(a.folder, "roster.yaml")
    consoles = not a.no_consoles and console_has_replay(os.path.join(b, "operator-console", "operator-console"))
    win = layout(screen, consoles)
    if consoles and any(win[k][2] < CONSOLE_MIN[0] or win[k][3] < CONSOLE_MIN[1] for k in win if k.startswith("console_")):
        print(f"rig_replay_session: the screen ({screen[0]}x{screen[1]}) is too small for the consoles too: views only")
        consoles = False
        win = layout(screen, consoles)
    out = []
    for name, crane, camera in COLUMNS:
        if consoles and crane is not None:
            x, y, w, h = win[f"console_{name}"]
            out.append((f"console_{name}", [
                os.path.join(b, "operator-console", "operator-console"), "--replay", "--crane", crane, "--roster", roster,
                "--lcm-url", REPLAY_URL, "--window", f"{w}x{h}", "--window-pos", f"{x},{y}"]))
        x, y, w, h = win[f"render_{name}"]
        out.append((f"render_{name}", [
            os.path.join(b, "render-proc", "render-proc"), "--replay", "--roster", roster, "--lcm-url", REPLAY_URL,
            "--camera", camera, "--station", name, "--title", f"replay - {name} - {camera} view",
            "--window-pos", f"{x},{y}", "--width", str(w), "--height", str(h)]))
    x, y, w, h = win["timeline"]
    player = [os.path.join(b, "replay", "rig-replay"), os.path.join(a.folder, "session.lcmlog"), "--lcm-url", REPLAY_URL,
              "--window", "--title", f"replay - {os.path.basename(a.folder.rstrip('/'))}", "--window-pos", f"{x},{y}",
              "--width", str(w), "--height", str(h), "--speed", str(a.speed)]
    if a.start is not None:
        player += ["--start", str(a.start)]
    if a.loop:
        player += ["--loop", a.loop]
    if a.duration_s:
        player += ["--duration-s", str(a.duration_s)]
    out.append(("player", player))
    return out


def last_lines(path, count=4):
    try:
        with open(path, errors="replace") as f:
            return [line.rstrip() for line in f.readlines()[-count:]]
    except OSError:
        return []


def run(a):
    screen = rig_launcher.screen_size(a.screen)
    logs = os.path.join(a.folder, "replay")
    os.makedirs(logs, exist_ok=True)
    procs = {}
    stopping = []
    signal.signal(signal.SIGINT, lambda *_: stopping.append(1))
    signal.signal(signal.SIGTERM, lambda *_: stopping.append(1))
    for name, argv in commands(a, screen):
        log = open(os.path.join(logs, f"{name}.log"), "w")
        procs[name] = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        print(f"rig_replay_session: started {name}")
        if name != "player":
            time.sleep(0.2)
    time.sleep(0.5)  # the listeners subscribe before the player's first packets
    player = procs["player"]
    failed = []
    while player.poll() is None and not stopping:
        for name, p in procs.items():
            if name != "player" and p.poll() is not None and name not in failed:
                failed.append(name)
                print(f"rig_replay_session: {name} exited with {p.returncode} while the replay ran")
        time.sleep(0.2)
    for p in procs.values():
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    deadline = time.monotonic() + STOP_GRACE_S
    for p in procs.values():
        try:
            p.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
    for name, p in procs.items():
        if name not in failed and p.returncode not in (0, -signal.SIGINT) and not (name == "player" and stopping):
            failed.append(name)
    for name in failed:
        print(f"rig_replay_session: {name} FAILED (exit {procs[name].returncode}); its last lines "
              f"({os.path.join(logs, name + '.log')}):")
        for line in last_lines(os.path.join(logs, f"{name}.log")):
            print(f"    {line}")
    print("rig_replay_session: replay ended" + (" OK" if not failed else f"; {len(failed)} process(es) failed"))
    return 1 if failed else 0


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folder", help="a session folder the launcher wrote (session.lcmlog, roster.yaml)")
    p.add_argument("--speed", type=float, default=1.0, help="0.1 to 10 (1: as recorded)")
    p.add_argument("--start", type=float, help="sim time to start from, s")
    p.add_argument("--loop", help="A,B: loop sim times A to B, s")
    p.add_argument("--no-consoles", action="store_true", help="the 3D views and the timeline only")
    p.add_argument("--screen", help="WIDTHxHEIGHT for tiling (default: xdpyinfo)")
    p.add_argument("--duration-s", type=float, help="end after this long, wall seconds (scripts)")
    p.add_argument("--build-dir", default=os.environ.get("RIG_BUILD_DIR", os.path.join(REPO, "build")))
    p.add_argument("--dry-run", action="store_true", help="print the commands and exit")
    p.add_argument("--private-netns-inner", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    a.folder = os.path.abspath(a.folder)
    a.build_dir = os.path.abspath(a.build_dir)
    for f in ("session.lcmlog", "roster.yaml"):
        if not os.path.isfile(os.path.join(a.folder, f)):
            p.error(f"{a.folder} has no {f}: give a session folder the launcher wrote")
    if not 0.1 <= a.speed <= 10.0:
        p.error(f"--speed {a.speed}: from 0.1 to 10")
    if a.loop and not re.fullmatch(r"\d+(\.\d+)?,\d+(\.\d+)?", a.loop):
        p.error(f"--loop {a.loop}: expected A,B in sim seconds")
    if a.screen is not None:
        m = re.fullmatch(r"(\d+)x(\d+)", a.screen)
        if not m or int(m.group(1)) < 640 or int(m.group(2)) < 480:
            p.error(f"--screen {a.screen}: expected WIDTHxHEIGHT, at least 640x480")
        a.screen = (int(m.group(1)), int(m.group(2)))
    for rel in ("replay/rig-replay", "render-proc/render-proc"):
        if not os.access(os.path.join(a.build_dir, rel), os.X_OK) and not a.dry_run:
            p.error(f"{os.path.join(a.build_dir, rel)} is not built (cmake --build {a.build_dir} --target "
                    "rig-replay render-proc operator-console)")
    return a


def main(argv):
    a = parse_args(argv)
    if a.dry_run:
        for name, cmd in commands(a, rig_launcher.screen_size(a.screen)):
            print(f"{name}: {' '.join(cmd)}")
        return 0
    if not os.environ.get("DISPLAY"):
        print("rig_replay_session: no display ($DISPLAY is not set): the replay is shown in windows. Without a "
              "display, /usr/bin/python3 tools/rig_debrief.py FOLDER writes the debrief (with rendered key moments), "
              "and render-proc --log FOLDER/session.lcmlog --headless --screenshot F.png --at T takes pictures.",
              file=sys.stderr)
        return 2
    if not a.private_netns_inner:
        runner = os.path.join(HERE, "netns", "run_private.sh")
        if subprocess.run([runner, "true"], capture_output=True).returncode != 0:
            print("rig_replay_session: cannot make a private network namespace (run as root, or allow unprivileged "
                  "user namespaces)", file=sys.stderr)
            return 1
        sys.stdout.flush()
        os.execv(runner, [runner, sys.executable, os.path.abspath(__file__)] + argv + ["--private-netns-inner"])
    return run(a)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
