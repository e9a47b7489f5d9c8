#include "replay/window.h"

#include <imgui.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "console/imgui_sdl_window.h"

namespace rig::replay {
namespace {

constexpr float kTimelineHeight_px = 34.0f;

struct WindowState {
  float speed = 1.0f;
  double seek_s = 0.0;
  double loop_from_s = -1.0;  // sim s set with "loop from here"; < 0: not set
  std::vector<bool> channel_on;
  std::string last_reply;
};

std::string Fmt(const char* fmt, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), fmt, v);
  return text;
}

ImU32 MarkerColour(const Marker& m) {
  if (m.critical) return IM_COL32(230, 60, 50, 255);
  if (m.kind == "fault") return IM_COL32(240, 160, 40, 255);
  if (m.kind == "backtrack") return IM_COL32(180, 110, 240, 255);
  return IM_COL32(90, 160, 240, 255);
}

// The bar: markers, loop range, playhead; a click or drag on it returns "goto S".
std::string Timeline(const Player& player, int64_t wall_us) {
  const LogIndex& index = player.index();
  const double length_s = std::max(1e-3, index.duration_s());
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::InvisibleButton("timeline", ImVec2(width, kTimelineHeight_px));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const auto x_of = [&](int64_t log_us) {
    return origin.x + width * static_cast<float>(1e-6 * static_cast<double>(log_us - index.first_log_us) / length_s);
  };
  const float y0 = origin.y, y1 = origin.y + kTimelineHeight_px;
  draw->AddRectFilled(ImVec2(origin.x, y0 + 8), ImVec2(origin.x + width, y1 - 8), IM_COL32(50, 55, 60, 255), 3.0f);
  const Playhead& head = player.playhead();
  if (head.looping()) {
    draw->AddRectFilled(ImVec2(x_of(head.loop_begin()), y0 + 4), ImVec2(x_of(head.loop_end()), y1 - 4),
                        IM_COL32(80, 200, 120, 70));
  }
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const Marker* hovered = nullptr;
  for (const Marker& m : index.markers) {
    const float x = x_of(m.log_us);
    draw->AddLine(ImVec2(x, y0 + 2), ImVec2(x, y1 - 2), MarkerColour(m), m.critical ? 2.0f : 1.0f);
    if (ImGui::IsItemHovered() && std::fabs(mouse.x - x) < 3.0f) hovered = &m;
  }
  const float xp = x_of(player.position_log_us(wall_us));
  draw->AddLine(ImVec2(xp, y0), ImVec2(xp, y1), IM_COL32(255, 255, 255, 255), 2.0f);
  if (hovered != nullptr) {
    ImGui::SetTooltip("sim %.2f s  %s: %s", hovered->sim_us * 1e-6, hovered->kind.c_str(), hovered->text.c_str());
  } else if (ImGui::IsItemHovered()) {
    const double s = std::clamp((mouse.x - origin.x) / width, 0.0f, 1.0f) * length_s;
    ImGui::SetTooltip("session %s", SessionClock(s).c_str());
  }
  // Dragging shows where the playhead would go; it goes there on release (one seek, not one per
  // frame: each seek sends the scene again).
  const float fraction = std::clamp((mouse.x - origin.x) / width, 0.0f, 1.0f);
  if (ImGui::IsItemActive()) {
    draw->AddLine(ImVec2(origin.x + fraction * width, y0), ImVec2(origin.x + fraction * width, y1),
                  IM_COL32(255, 255, 255, 120), 2.0f);
  }
  if (ImGui::IsItemDeactivated()) return Fmt("goto %.3f", fraction * length_s);
  return "";
}

// The controls row; the command its widget asked for, or "".
std::string Controls(const Player& player, int64_t wall_us, WindowState* w) {
  std::string command;
  const Playhead& head = player.playhead();
  if (ImGui::Button(head.playing() ? "Pause" : "Play", ImVec2(70, 0))) command = head.playing() ? "pause" : "play";
  ImGui::SameLine();
  if (ImGui::Button("Step message")) command = "step";
  ImGui::SameLine();
  if (ImGui::Button("Next state")) command = "next";
  ImGui::SameLine();
  ImGui::SetNextItemWidth(160);
  if (ImGui::SliderFloat("speed", &w->speed, 0.1f, 10.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
    command = Fmt("speed %.3f", w->speed);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  ImGui::InputDouble("##seek", &w->seek_s, 0.0, 0.0, "%.2f s");
  ImGui::SameLine();
  if (ImGui::Button("Seek sim")) command = Fmt("seek %.3f", w->seek_s);
  ImGui::SameLine();
  const double sim = player.sim_s(wall_us);
  if (ImGui::Button("Loop from here")) w->loop_from_s = sim;
  ImGui::SameLine();
  ImGui::BeginDisabled(w->loop_from_s < 0.0 || sim <= w->loop_from_s);
  if (ImGui::Button("Loop to here")) command = Fmt("loop %.3f", w->loop_from_s) + Fmt(" %.3f", sim);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!head.looping());
  if (ImGui::Button("Loop off")) {
    command = "loop off";
    w->loop_from_s = -1.0;
  }
  ImGui::EndDisabled();
  return command;
}

// Channel checkboxes; "channels ..." when one changed.
std::string ChannelFilter(const LogIndex& index, WindowState* w) {
  w->channel_on.resize(index.channels.size(), true);
  bool changed = false;
  ImGui::TextUnformatted("channels:");
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  for (size_t i = 0; i < index.channels.size(); ++i) {
    const float box = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x +
                      ImGui::CalcTextSize(index.channels[i].name.c_str()).x;
    ImGui::SameLine();
    if (ImGui::GetCursorScreenPos().x + box > right) ImGui::NewLine();  // wrap
    bool on = w->channel_on[i];
    if (ImGui::Checkbox(index.channels[i].name.c_str(), &on)) {
      w->channel_on[i] = on;
      changed = true;
    }
  }
  if (!changed) return "";
  std::string list;
  bool all = true;
  for (size_t i = 0; i < index.channels.size(); ++i) {
    if (!w->channel_on[i]) {
      all = false;
      continue;
    }
    list += (list.empty() ? "" : ",") + index.channels[i].name;
  }
  return all ? "channels all" : "channels " + (list.empty() ? std::string("none") : list);
}

// The markers, newest last; a click goes 2 s before one.
std::string MarkerTable(const LogIndex& index) {
  std::string command;
  ImGui::BeginChild("markers", ImVec2(0, 0), true);
  for (size_t i = 0; i < index.markers.size(); ++i) {
    const Marker& m = index.markers[i];
    const double at_s = 1e-6 * static_cast<double>(m.log_us - index.first_log_us);
    ImGui::PushID(static_cast<int>(i));
    ImGui::PushStyleColor(ImGuiCol_Text, MarkerColour(m));
    const std::string label = SessionClock(at_s) + Fmt("  sim %7.2f s  ", m.sim_us * 1e-6) + m.kind + ": " + m.text;
    if (ImGui::Selectable(label.c_str())) command = Fmt("goto %.3f", std::max(0.0, at_s - 2.0));
    ImGui::PopStyleColor();
    ImGui::PopID();
  }
  if (index.markers.empty()) ImGui::TextDisabled("no alarms, collisions, faults or backtracks in this log");
  ImGui::EndChild();
  return command;
}

}  // namespace

int RunWindow(ReplayLoop* loop, const Options& options, const volatile std::sig_atomic_t* stop) {
  console::ImGuiSdlWindow s;
  std::string error;
  if (!s.Open(options.title, options.window_x, options.window_y, options.width, options.height, &error)) {
    std::fprintf(stderr, "rig-replay: %s\n", error.c_str());
    return 1;
  }
  WindowState w;
  w.speed = static_cast<float>(options.speed);
  w.seek_s = loop->player().sim_s(loop->NowUs());
  int width = 0, height = 0;
  bool running = true;
  while (running) {
    const bool closed = s.PollEvents();
    running = loop->Tick() && !closed && *stop == 0;
    const Player& player = loop->player();
    const int64_t now = loop->NowUs();
    s.NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImGui::GetIO().DisplaySize);
    ImGui::Begin("replay", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
    ImGui::Text("%s", StatusLine(player, now).c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("   markers: red clash / LMI block / e-stop / link lost, orange fault, purple backtrack");
    std::string command = Timeline(player, now);
    const std::string controls = Controls(player, now, &w);
    const std::string channels = ChannelFilter(player.index(), &w);
    if (!w.last_reply.empty()) ImGui::TextDisabled("%s", w.last_reply.c_str());
    const std::string marker = MarkerTable(player.index());
    for (const std::string* c : {&controls, &channels, &marker}) {
      if (command.empty()) command = *c;
    }
    ImGui::End();
    s.Render(&width, &height);
    if (!command.empty()) {
      const CommandResult r = loop->Command(command);
      w.last_reply = r.reply;
      if (r.quit) running = false;
    }
    if (!running && !options.screenshot_file.empty()) {
      std::vector<uint8_t> rgb;
      s.gl.ReadRgb(width, height, &rgb);
      if (stbi_write_png(options.screenshot_file.c_str(), width, height, 3, rgb.data(), width * 3) == 0) {
        std::fprintf(stderr, "rig-replay: cannot write the screenshot %s\n", options.screenshot_file.c_str());
        return 1;
      }
    }
    SDL_GL_SwapWindow(s.window);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return loop->exit_code();
}

}  // namespace rig::replay
