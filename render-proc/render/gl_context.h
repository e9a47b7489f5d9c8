// OpenGL 3.3 core contexts: headless (EGL on Mesa's surfaceless platform, rendering into a
// framebuffer object; deterministic and needs no X server) or an SDL2 window.
// A context is created and used on one thread only.
#pragma once

#include <memory>
#include <string>

namespace rig::render {

// Input gathered since the last poll (windowed mode only).
struct InputEvents {
  bool quit = false;
  int select_camera = -1;   // a CameraMode from the number keys 1..7 (6 free, 7 set-down), -1 none
  float drag_dx_px = 0.0f;  // mouse movement with the left button held
  float drag_dy_px = 0.0f;
  float wheel = 0.0f;  // + = away from the user (zoom in)
  // Free camera: keys held now, -1..1 each (W/S forward, D/A right, E/Q up).
  float move_forward = 0.0f;
  float move_right = 0.0f;
  float move_up = 0.0f;
  // Cab look-around: J/L (left +), I/K (up +) held, -1..1; O centres the view again.
  float look_left = 0.0f;
  float look_up = 0.0f;
  bool look_centre = false;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual int width() const = 0;  // pixels of the drawable
  virtual int height() const = 0;
  virtual bool headless() const = 0;
  // Binds the framebuffer to draw the next frame into and sets the viewport.
  virtual void BeginFrame() = 0;
  // Headless: flushes the frame to the rasteriser; window: swaps buffers.
  virtual void EndFrame() = 0;
  virtual void PollInput(InputEvents* events) { *events = InputEvents(); }
};

// EGL_PLATFORM_SURFACELESS_MESA display, a 3.3 core context without any surface, and an FBO
// with RGBA8 colour and 24-bit depth of width x height. Null with *error on failure.
std::unique_ptr<GlContext> CreateHeadlessContext(int width, int height, std::string* error);

// Where and how the window opens: x, y top-left corner in screen pixels (-1: let SDL choose).
struct WindowPlacement {
  std::string title = "render-proc";
  int x = -1, y = -1;
};

// An SDL2 window with a 3.3 core context. vsync: swap interval 1, else 0 (benchmarks).
std::unique_ptr<GlContext> CreateWindowContext(int width, int height, bool vsync, const WindowPlacement& placement,
                                               std::string* error);

}  // namespace rig::render
