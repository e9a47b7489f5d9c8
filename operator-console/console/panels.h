// The console's Dear ImGui panels, drawn from a FrameView alone (no SDL, no GL): banners across
// the top; own crane (full figures and the LMI bar), partner crane (compact), load, link,
// sticks, and the recent events. Call between ImGui::NewFrame and ImGui::Render.
#pragma once

#include "console/console_app.h"

namespace rig::console {

// width_px, height_px: the display size the panels are laid out on.
void DrawPanels(const FrameView& view, float width_px, float height_px);

}  // namespace rig::console
