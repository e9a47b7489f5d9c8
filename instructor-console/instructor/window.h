// The instructor's window: SDL2 + OpenGL 3 + Dear ImGui around the panels (panels.h). Actions
// asked for in the panels go through ParseAction (the command line's parser) and the Link's
// non-blocking Begin / Tick, so the window never stalls on a confirmation.
#pragma once

#include <string>

#include "instructor/link.h"

namespace rig::instructor {

struct WindowOptions {
  int width = 1440, height = 900;  // pixels
  int x = -1, y = -1;              // top-left corner on the screen; -1: centred
  std::string title;               // empty: "instructor-console - <station>"
  std::string screenshot_file;     // if set, the last frame is written there (PNG) at exit
  double duration_s = 0.0;         // > 0: close after this many wall seconds (tests)
  double confirm_s = 3.0;          // how long an action waits for physics' confirmation
  int max_fps = 20;                // frames per second: the panels read as live, and software GL
                                   // leaves the 3D views their CPU (the link is served between)
};

// Runs the window until it is closed (or duration_s). Returns 0, or 1 with a message on stderr if
// SDL, the GL context or the screenshot fail.
int RunWindow(Link* link, const std::string& station, const WindowOptions& options);

}  // namespace rig::instructor
