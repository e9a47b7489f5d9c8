#include "render/hud_overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "backends/imgui_impl_opengl3.h"

namespace rig::render {
namespace {

constexpr float kPanelFont_px = 13.0f;   // ImGui's built-in font is drawn for 13 px
constexpr float kBannerFont_px = 39.0f;  // three times that: still crisp
constexpr float kPanelAlpha = 0.65f;     // dark enough that text stays legible over the sky
constexpr float kBannerAlpha = 0.6f;
constexpr float kMargin_px = 8.0f;

// Reds keep blue above half the red and yellows keep green near the red, so that no blend of
// them with the scene reads as the load's orange.
ImVec4 ToneColour(HudTone tone) {
  switch (tone) {
    case HudTone::kNormal:
      return ImVec4(0.93f, 0.93f, 0.93f, 1.0f);
    case HudTone::kInfo:
      return ImVec4(0.70f, 0.80f, 0.95f, 1.0f);
    case HudTone::kWarning:
      return ImVec4(1.00f, 0.90f, 0.30f, 1.0f);
    case HudTone::kCritical:
      return ImVec4(1.00f, 0.38f, 0.55f, 1.0f);
  }
  return ImVec4(1.0f, 1.0f, 1.0f, 1.0f);
}

void Line(const HudLine& line) { ImGui::TextColored(ToneColour(line.tone), "%s", line.text.c_str()); }

constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                           ImGuiWindowFlags_NoMove;

}  // namespace

HudOverlay::~HudOverlay() {
  if (backend_) ImGui_ImplOpenGL3_Shutdown();
  if (context_) ImGui::DestroyContext();
}

bool HudOverlay::Initialize(int framebuffer_height_px, std::string* error) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  context_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout: nothing to remember
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  const float scale = static_cast<float>(std::max(1, framebuffer_height_px / 720));
  ImFontConfig panel;
  panel.SizePixels = kPanelFont_px * scale;
  panel_font_ = io.Fonts->AddFontDefault(&panel);
  ImFontConfig banner;
  banner.SizePixels = kBannerFont_px * scale;
  banner_font_ = io.Fonts->AddFontDefault(&banner);
  backend_ = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!backend_) {
    *error = "Dear ImGui OpenGL3 back end failed to start (HUD); --no-hud runs without it";
    return false;
  }
  return true;
}

void HudOverlay::BuildPanel(const HudLines& hud) const {
  ImGui::SetNextWindowPos(ImVec2(kMargin_px, kMargin_px), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(kPanelAlpha);
  ImGui::PushFont(panel_font_);
  if (ImGui::Begin("hud", nullptr, kOverlayFlags)) {
    ImGui::TextUnformatted(hud.title.c_str());
    ImGui::Separator();
    Line(hud.sim_time);
    for (const HudCrane& crane : hud.cranes) Line(crane.line);
    Line(hud.nearest);
    Line(hud.wind);
    if (hud.wind_speed_m_s >= 0.05 && std::isfinite(hud.wind_on_screen_rad)) {
      // An arrow the way the wind blows as this camera sees it (up the screen: away from you).
      ImGui::SameLine();
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const float r = 0.5f * ImGui::GetTextLineHeight();
      const ImVec2 c(at.x + r + 4.0f, at.y + r);
      const float dx = -std::sin(static_cast<float>(hud.wind_on_screen_rad)),
                  dy = -std::cos(static_cast<float>(hud.wind_on_screen_rad));
      const ImVec2 tip(c.x + r * dx, c.y + r * dy), tail(c.x - r * dx, c.y - r * dy);
      ImDrawList* draw = ImGui::GetWindowDrawList();
      const ImU32 colour = IM_COL32(255, 255, 255, 255);
      draw->AddLine(tail, tip, colour, 2.0f);
      draw->AddTriangleFilled(tip, ImVec2(tip.x - 0.5f * r * (dx + dy), tip.y - 0.5f * r * (dy - dx)),
                              ImVec2(tip.x - 0.5f * r * (dx - dy), tip.y - 0.5f * r * (dy + dx)), colour);
      ImGui::Dummy(ImVec2(2.0f * r + 8.0f, 2.0f * r));
    }
    ImGui::Separator();
    if (hud.alarms.empty()) Line({"no active alarms", HudTone::kInfo});
    for (const HudLine& alarm : hud.alarms) Line(alarm);
  }
  ImGui::End();
  ImGui::PopFont();
}

void HudOverlay::BuildBanner(const std::string& banner, int width_px, int height_px) const {
  ImGui::SetNextWindowPos(ImVec2(0.5f * width_px, 0.5f * height_px), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(kBannerAlpha);
  ImGui::PushFont(banner_font_);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(24.0f, 12.0f));
  if (ImGui::Begin("banner", nullptr, kOverlayFlags)) {
    ImGui::TextUnformatted(banner.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
  ImGui::PopFont();
}

void HudOverlay::Draw(const HudLines& hud, int width_px, int height_px, double dt_s) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_px), static_cast<float>(height_px));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = dt_s > 0.0 ? static_cast<float>(dt_s) : 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  if (first_frame_) {
    // ImGui measures an auto-sized window in its first frame and shows it from the second: run
    // one unseen frame so that a single-frame screenshot has the HUD.
    first_frame_ = false;
    ImGui::NewFrame();
    BuildPanel(hud);
    if (!hud.banner.empty()) BuildBanner(hud.banner, width_px, height_px);
    ImGui::EndFrame();
  }
  ImGui::NewFrame();
  BuildPanel(hud);
  if (!hud.banner.empty()) BuildBanner(hud.banner, width_px, height_px);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace rig::render
