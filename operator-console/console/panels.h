// The console's Dear ImGui panels, drawn from a FrameView and the window's own state alone (no
// SDL, no GL): banners across the top; own crane (full figures, the LMI bar, load share, the
// tandem-derated capacity and its margin), motion (each axis: stick, what physics applies,
// measured rate, where it will stop), partner crane (the same figures plus its hoist speed, two
// pairs a row where the panel is wide), load and session (tilt, heights above ground and target,
// distance to the target, the physics link in words), a top view of the site, recent events; a
// footer with the keyboard focus and the main keys; the help overlay and the close confirmation
// on top.
// Call between ImGui::NewFrame and ImGui::Render.
#pragma once

#include <string>
#include <vector>

#include "console/console_app.h"
#include "console/input_mapping.h"

namespace rig::console {

// What the window itself knows and the panels show.
struct WindowState {
  std::string station;             // "station-a"
  std::string crane;               // "main"
  bool focused = true;             // this window has the keyboard
  bool help = false;               // the help overlay is open (F1)
  bool confirm_close = false;      // Esc was pressed: asking before closing
  std::string gamepad;             // name of the open gamepad, empty if none
  const GamepadMapping* mapping = nullptr;
  bool replay = false;             // a replay console: it shows a recording and sends nothing
};

// The text one frame of the panels drew, a line per item in drawing order:
// "PANEL | LABEL | TEXT", label and text exactly as drawn (a table's label as shown, brief on a
// narrow panel; the value with its unit; a line break inside the text written \n). Panels: frame (the world state drawn: "world_state |
// utime_us U step S epoch E boot B", the station, the size), banner, own, motion, partner, load,
// top view, events, footer. For --dump-figures: checks of what a trainee saw against the world
// state it came from.
using DrawnText = std::vector<std::string>;

// width_px, height_px: the display size the panels are laid out on. drawn: if not null, the
// frame's text is appended to it.
void DrawPanels(const FrameView& view, const WindowState& window, float width_px, float height_px,
                DrawnText* drawn = nullptr);

// The help text (keys and gamepad controls), also printed by --help. replay: the help of a
// replay console (it is a replay; only F1 and Esc do anything).
std::string KeyHelpText(const GamepadMapping* mapping, bool replay = false);

}  // namespace rig::console
