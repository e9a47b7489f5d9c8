// Draws the HUD (render/hud.h) with Dear ImGui's OpenGL3 back end into the bound framebuffer,
// after the scene and before EndFrame, so screenshots read it back. Works headless (EGL, FBO)
// and in the SDL2 window alike: the display size and frame time are set here, ImGui gets no
// input (the HUD takes no clicks). Top-left panel, semi-transparent; a centred banner while the
// session is paused, finished or stopped.
// Colours keep clear of the load's orange (render/palette.h): tests find the vessel by hue.
// One HudOverlay per process (it owns the ImGui context); its GL context must be current for
// Initialize, Draw and the destructor, all on that context's thread.
#pragma once

#include <string>

#include "render/hud.h"

struct ImFont;

namespace rig::render {

class HudOverlay {
 public:
  HudOverlay() = default;
  ~HudOverlay();
  HudOverlay(const HudOverlay&) = delete;
  HudOverlay& operator=(const HudOverlay&) = delete;

  // Creates the ImGui context and the back end's GL objects. Fonts are ImGui's built-in one at
  // 13 px (the panel) and 39 px (the banner), times a whole-number scale for tall framebuffers
  // (height / 720, at least 1). False with *error if the back end does not start.
  bool Initialize(int framebuffer_height_px, std::string* error);

  // Draws `hud` over a width x height framebuffer; dt_s is the wall time since the last frame
  // (0: 1/60 s).
  void Draw(const HudLines& hud, int width_px, int height_px, double dt_s);

 private:
  void BuildPanel(const HudLines& hud) const;
  void BuildBanner(const std::string& banner, int width_px, int height_px) const;

  bool context_ = false;
  bool backend_ = false;
  bool first_frame_ = true;
  ImFont* panel_font_ = nullptr;
  ImFont* banner_font_ = nullptr;
};

}  // namespace rig::render
