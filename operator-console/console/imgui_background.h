// The panels' background painted by the frame's clear instead of one blended rectangle per
// Dear ImGui window. Same colour on the screen; on software GL (Mesa llvmpipe) the windows'
// background fills were about a third of a console frame's cost (perf: the blending fragment
// shader run over every pixel of the window, once more per panel), time the 3D views need.
// Windows that must hide what is under them (dialogs, the help) set their own alpha with
// SetNextWindowBgAlpha and still draw theirs.
#pragma once

#include <imgui.h>

namespace rig::console {

// Call after the style is chosen. Returns the clear colour: the style's window background as
// it looked blended over `backdrop` (the clear colour used so far); the style's window
// background becomes transparent, which ImGui skips drawing.
inline ImVec4 UseClearedBackground(const ImVec4& backdrop) {
  ImVec4& bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const float a = bg.w;
  const ImVec4 clear(bg.x * a + backdrop.x * (1.0f - a), bg.y * a + backdrop.y * (1.0f - a),
                     bg.z * a + backdrop.z * (1.0f - a), 1.0f);
  bg.w = 0.0f;
  return clear;
}

}  // namespace rig::console
