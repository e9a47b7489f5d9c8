// The windowed front end: an SDL2 window with an OpenGL 3 context, Dear ImGui panels
// (panels.h), keyboard and SDL GameController input.
//
// Keyboard: W/S hoist up/down, A/D slew left/right, Up/Down boom up/down, Left/Right travel
// back/forward, Shift held = fine (30 % sticks), Space held = dead-man, E toggles the e-stop
// request, T = tie, R = release, Esc or closing the window quits. A gamepad (the first one SDL
// finds, hot-plugged) adds its shaped axes to the keys' values (clamped to -1..1) and its
// buttons per the GamepadMapping.
// Every call on the thread that created it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "console/console_app.h"
#include "console/input_mapping.h"

namespace rig::console {

class WindowFrontEnd : public FrontEnd {
 public:
  // Opens the window. Null with *error if SDL, the window or the GL context fail.
  // screenshot_file: if not empty, the frame is read back every 0.5 s and the last one is
  // written there as a PNG by WriteScreenshot().
  static std::unique_ptr<WindowFrontEnd> Create(int width, int height, const std::string& title,
                                                const GamepadMapping& mapping, const std::string& screenshot_file,
                                                std::string* error);
  ~WindowFrontEnd() override;

  bool Poll(StickInput* input) override;
  void Draw(const FrameView& view) override;

  // Writes the last captured frame. False with *error if none was captured or writing failed.
  bool WriteScreenshot(std::string* error) const;

 private:
  struct Impl;
  explicit WindowFrontEnd(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rig::console
