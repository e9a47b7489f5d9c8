// The windowed front end: an SDL2 window with an OpenGL 3 context, Dear ImGui panels
// (panels.h), keyboard and SDL GameController input.
//
// Keyboard: W/S hoist up/down, A/D slew left/right, Up/Down boom up/down, Left/Right travel
// back/forward, Shift held = fine (30 % sticks), Space held = dead-man, E = e-stop (latches),
// Backspace held 1 s = e-stop reset, C = claim, X = release the claim, T = tie, R = release
// rigging, F1 = help, Esc (or the window's close button) asks before closing: Y closes, N or Esc
// stays. The keyboard counts only while the window has the keyboard focus (shown by a green
// frame); a click into the window takes the focus (also without a window manager).
// A gamepad (the gamepad_index-th game controller SDL finds, hot-plugged) adds its shaped axes
// to the keys' values (clamped to -1..1) and its buttons per the GamepadMapping; it counts with
// or without focus (it is the station's own device).
// virtual_gamepad_file (tests): attaches an SDL virtual game controller and plays the file's
// timeline on it, so the whole gamepad path (SDL, mapping, shaping) runs without hardware:
//   virtual_gamepad:
//     - {at_s: 1.0, buttons: {y: 1}}                          # seconds after the window opened
//     - {at_s: 2.0, axes: {lefty: -0.8}, buttons: {rightshoulder: 1}}
// Axis values -1..1 (SDL's raw axis / 32767); buttons 0 or 1; a value holds until changed.
// Replay mode (settings.replay): the title follows the replayed sim time ("REPLAY sim 23 s -
// main crane - operator console", once a second of sim time at most), the panels say REPLAY and
// the help names only the window's keys; Poll still reads every key, which the loop ignores.
// Every call on the thread that created it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "console/console_app.h"
#include "console/input_mapping.h"
#include "console/operator_controls.h"

namespace rig::console {

struct WindowSettings {
  int width = 1280, height = 720;  // pixels
  int x = -1, y = -1;              // top-left corner on the screen; -1: centred
  std::string title;
  std::string station, crane;      // shown in the footer and the close prompt
  int gamepad_index = 0;           // which game controller (0 = first)
  std::string virtual_gamepad_file;
  // If not empty, the frame is read back every 0.5 s and the last one is written there as a PNG
  // by WriteScreenshot().
  std::string screenshot_file;
  // If not empty, the text of the same frames (DrawnText, panels.h) is kept and the last one is
  // written there by WriteFigures(): what the screenshot shows, as text.
  std::string figures_file;
  bool replay = false;  // a replay console (see above)
};

class WindowFrontEnd : public FrontEnd {
 public:
  // Opens the window. Null with *error if SDL, the window, the GL context or the virtual gamepad
  // file fail.
  static std::unique_ptr<WindowFrontEnd> Create(const WindowSettings& settings, const GamepadMapping& mapping,
                                                std::string* error);
  ~WindowFrontEnd() override;

  bool Poll(RawControls* raw) override;
  void Draw(const FrameView& view) override;
  bool Present() override;

  // Writes the last captured frame. False with *error if none was captured or writing failed.
  bool WriteScreenshot(std::string* error) const;
  // Writes the text of the last captured frame (the one WriteScreenshot writes), a header line
  // naming it, then one DrawnText line a line. False with *error if none was captured or
  // writing failed.
  bool WriteFigures(std::string* error) const;

 private:
  struct Impl;
  explicit WindowFrontEnd(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rig::console
