# tests/integration/x_display.sh: a virtual X display (Xvfb) and keyboard injection for the
# windowed tests. Source it after lib.sh.
#
#   rig_x_up [WxH] [NAME]        Xvfb on a free display number (1920x1080 by default), exports
#                                DISPLAY; exit 77 (skip) without Xvfb or xdotool. Stopped by
#                                the cleanup trap (RIG_PID[NAME], default xvfb: a second display
#                                needs another NAME).
#   rig_x_window NAME TIMEOUT_S  prints the X window id whose title is exactly NAME (waits)
#   rig_x_focus WID              gives WID the keyboard focus (no window manager: XSetInputFocus)
#   rig_x_hold WID KEY SECONDS   focus WID, press KEY, hold it SECONDS, release (one xdotool
#                                run times the hold itself); prints the wall times (microseconds)
#                                just before the press and SECONDS later, on one line
#   rig_x_tap WID KEY            press and release KEY in WID
#   rig_x_shot WID FILE.png      a screenshot of the window as the X server shows it
# Key names are X keysyms as xdotool takes them: c, space, a, w, Up, BackSpace, Escape, F1.

rig_x_up() {
  local size="${1:-1920x1080}" name="${2:-xvfb}" n
  command -v Xvfb >/dev/null || { echo "SKIP: no Xvfb"; exit 77; }
  command -v xdotool >/dev/null || { echo "SKIP: no xdotool"; exit 77; }
  for n in $(seq 70 99); do
    [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] || break
  done
  rig_start "$name" - Xvfb ":$n" -screen 0 "${size}x24" -nolisten tcp -noreset
  export DISPLAY=":$n"
  local i
  for i in $(seq 50); do
    xdpyinfo >/dev/null 2>&1 && { rig_note "X display $DISPLAY up ($size)"; return 0; }
    sleep 0.1
  done
  rig_fail "Xvfb on $DISPLAY did not start"
  exit 1
}

rig_x_window() {
  local name="$1" timeout_s="$2" wid
  wid="$(timeout "$timeout_s" xdotool search --sync --onlyvisible --name "^${name}\$" 2>/dev/null | head -1)"
  [[ -n "$wid" ]] || return 1
  echo "$wid"
}

rig_x_focus() {
  xdotool windowfocus --sync "$1" 2>/dev/null || xdotool windowfocus "$1"
  sleep 0.2  # SDL reads the FocusIn before the next key
}

rig_x_hold() {
  local wid="$1" key="$2" seconds="$3" down
  rig_x_focus "$wid"
  down=$(rig_now_us)
  xdotool keydown "$key" sleep "$seconds" keyup "$key"
  echo "$down $(awk -v d="$down" -v s="$seconds" 'BEGIN { printf "%.0f", d + s * 1e6 }')"
}

rig_x_tap() {
  xdotool keydown "$2"
  sleep 0.15
  xdotool keyup "$2"
}

rig_x_shot() {
  import -window "$1" "$2" 2>/dev/null || xwd -id "$1" -silent | convert xwd:- "$2"
}
