#include "console/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rig::console {
namespace {

const ImVec4 kGreen(0.20f, 0.75f, 0.25f, 1.0f);
const ImVec4 kAmber(0.95f, 0.65f, 0.05f, 1.0f);
const ImVec4 kRed(0.90f, 0.12f, 0.10f, 1.0f);
const ImVec4 kGrey(0.55f, 0.55f, 0.60f, 1.0f);
const ImVec4 kWhite(1.0f, 1.0f, 1.0f, 1.0f);

ImVec4 ColourOf(Level level) {
  switch (level) {
    case Level::kOk:
      return kGreen;
    case Level::kInfo:
      return kGrey;
    case Level::kWarning:
      return kAmber;
    case Level::kDanger:
      return kRed;
  }
  return kGrey;
}

constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoFocusOnAppearing;

bool BeginPanel(const char* title, float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  return ImGui::Begin(title, nullptr, kPanelFlags);
}

// One "label   value" row of a two-column table.
void Row(const char* label, const char* format, double value, const ImVec4* colour = nullptr) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  if (colour != nullptr) {
    ImGui::TextColored(*colour, "%s", text);
  } else {
    ImGui::TextUnformatted(text);
  }
}

void TextRow(const char* label, const std::string& value, const ImVec4& colour) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextColored(colour, "%s", value.c_str());
}

// "rope 2.41 m from steel/123 (beam)", amber inside the warning distance, red inside the alarm's.
void NearestRow(const char* label, const NearestObstacle& n) {
  char text[160];
  const ImVec4* colour = &kWhite;
  if (!n.known) {
    std::snprintf(text, sizeof text, "no clearance data");
    colour = &kGrey;
  } else if (!n.within_watch) {
    std::snprintf(text, sizeof text, "nothing within %.0f m", n.distance_m);
    colour = &kGreen;
  } else {
    std::snprintf(text, sizeof text, "%s %.2f m from %s", n.part.c_str(), n.distance_m, n.obstacle.c_str());
    colour = n.level >= 2 ? &kRed : n.level == 1 ? &kAmber : &kWhite;
  }
  TextRow(label, text, *colour);
}

// Horizontal bar 0..120 % coloured by the LMI level, with marks at 90 and 100 %.
void LmiBar(const CraneFigures& f, float height) {
  const float fraction = static_cast<float>(std::clamp(f.capacity_pct / 120.0, 0.0, 1.0));
  char overlay[48];
  if (f.lmi_rated) {
    std::snprintf(overlay, sizeof overlay, "%.1f %% of %.1f t", f.capacity_pct, f.rated_capacity_t);
  } else {
    std::snprintf(overlay, sizeof overlay, "NOT RATED at this radius");
  }
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ColourOf(f.lmi_level));
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::ProgressBar(fraction, ImVec2(width, height), overlay);
  ImGui::PopStyleColor();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (double mark : {90.0, 100.0}) {
    const float x = origin.x + width * static_cast<float>(mark / 120.0);
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + height), ImGui::GetColorU32(mark < 100.0 ? kAmber : kRed),
                  2.0f);
  }
}

void CraneTable(const char* id, const CraneFigures& f, bool full) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingStretchProp)) return;
  const ImVec4 lmi = ColourOf(f.lmi_level);
  Row("Hook load", "%.2f t", f.hook_load_t);
  if (f.lmi_rated) {
    Row("Capacity (LMI)", "%.1f %%", f.capacity_pct, &lmi);
    Row("Capacity now", "%.1f %%", f.dynamic_capacity_pct);
  } else {
    TextRow("Capacity", "not rated: radius outside the chart", ColourOf(Level::kDanger));
  }
  Row("Boom angle", "%.2f deg", f.boom_angle_deg);
  Row("Working radius", "%.2f m", f.working_radius_m);
  if (full) {
    Row("Hoist rope", "%.2f m", f.rope_length_m);
    const ImVec4 cable = f.cable_angle_deg > 2.0 ? kAmber : kWhite;
    Row("Cable angle", "%.2f deg", f.cable_angle_deg, &cable);
    Row("Travel", "%.2f m", f.travel_m);
    Row("Slew", "%.2f deg", f.slew_deg);
    Row("Slings tied", "%.0f", f.rigging_attached);
    if (f.rigging_attached > 0) {
      // A sling below 0.05 t carries nothing: slack (the elastic sling hangs, it cannot push).
      char text[64];
      auto sling = [](double t, char* out, size_t n) {
        if (t < 0.05) {
          std::snprintf(out, n, "slack");
        } else {
          std::snprintf(out, n, "%.1f t", t);
        }
      };
      char a[24], b[24];
      sling(f.sling_tension_t[0], a, sizeof a);
      sling(f.sling_tension_t[1], b, sizeof b);
      if (f.rigging_attached > 1) {
        std::snprintf(text, sizeof text, "%s / %s", a, b);
      } else {
        std::snprintf(text, sizeof text, "%s", a);
      }
      const bool any_slack = f.sling_tension_t[0] < 0.05 || (f.rigging_attached > 1 && f.sling_tension_t[1] < 0.05);
      TextRow("Sling pull", text, any_slack ? kAmber : kWhite);
    }
  }
  TextRow("Tandem check", f.tandem_ok ? "ok" : "EXCEEDED", f.tandem_ok ? kGreen : kRed);
  TextRow("Blocked", f.blocked.empty() ? "none" : f.blocked, f.blocked.empty() ? kGreen : kRed);
  const ImVec4 control = f.control_state == 0 ? kGreen : (f.control_state == 2 || f.control_state == 3 ? kRed : kAmber);
  TextRow("Control", ControlStateName(f.control_state), control);
  TextRow("Owner", f.owner_station.empty() ? "(free)" : f.owner_station, kWhite);
  if (!f.e_stop_station.empty()) TextRow("E-stop by", f.e_stop_station, kRed);
  ImGui::EndTable();
}

void Banners(const FrameView& v, float width) {
  if (v.banners.empty()) return;
  const float row = ImGui::GetTextLineHeightWithSpacing() * 1.9f;
  const float height = row * static_cast<float>(v.banners.size()) + 10.0f;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::SetNextWindowBgAlpha(0.95f);
  ImGui::Begin("##banners", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const Banner& b : v.banners) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x;
    draw->AddRectFilled(p, ImVec2(p.x + w, p.y + row - 4.0f), ImGui::GetColorU32(ColourOf(b.level)), 4.0f);
    ImGui::SetCursorScreenPos(ImVec2(p.x + 10.0f, p.y + 0.2f * row));
    ImGui::SetWindowFontScale(b.level == Level::kDanger ? 1.5f : 1.25f);
    ImGui::TextColored(b.level == Level::kWarning ? ImVec4(0, 0, 0, 1) : kWhite, "%s", b.text.c_str());
    ImGui::SetWindowFontScale(1.0f);
    ImGui::SetCursorScreenPos(ImVec2(p.x, p.y + row));
  }
  ImGui::End();
}

void OwnCranePanel(const FrameView& v, float x, float y, float w, float h) {
  char title[96];
  std::snprintf(title, sizeof title, "Own crane - %s###own", v.model.station_id().c_str());
  if (BeginPanel(title, x, y, w, h)) {
    const crane_msgs::lcmt_crane_state* own = v.model.own_crane();
    if (own == nullptr) {
      ImGui::TextColored(kGrey, "no data for crane %d", v.model.own_crane_index());
    } else {
      const CraneFigures f = FiguresOf(*own);
      ImGui::SetWindowFontScale(1.4f);
      ImGui::Text("%s", f.name.c_str());
      ImGui::SetWindowFontScale(1.0f);
      ImGui::SameLine();
      const bool mine = f.owner_station == v.model.station_id();
      if (mine) {
        ImGui::TextColored(kGreen, "  claimed by this station");
      } else if (!f.owner_station.empty()) {
        ImGui::TextColored(kRed, "  driven by %s", f.owner_station.c_str());
      } else if (v.claimed) {
        ImGui::TextColored(kAmber, "  claim sent");
      } else {
        ImGui::TextColored(kAmber, "  not claimed (%s)", KeyNames::kClaim);
      }
      ImGui::TextUnformatted("Load moment indicator");
      LmiBar(f, ImGui::GetTextLineHeight() * 2.0f);
      CraneTable("own_table", f, true);
    }
  }
  ImGui::End();
}

// A stick from -1 to +1: filled from the centre (neutral) toward the value.
void StickBar(float value, const ImVec4& colour, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetFrameHeight() * 0.7f;
  const float mid = p.x + 0.5f * width;
  const float end = mid + 0.5f * width * std::clamp(value, -1.0f, 1.0f);
  draw->AddRectFilled(p, ImVec2(p.x + width, p.y + h), ImGui::GetColorU32(ImGuiCol_FrameBg), 3.0f);
  draw->AddRectFilled(ImVec2(std::min(mid, end), p.y), ImVec2(std::max(mid, end), p.y + h), ImGui::GetColorU32(colour));
  draw->AddLine(ImVec2(mid, p.y), ImVec2(mid, p.y + h), ImGui::GetColorU32(kWhite), 1.0f);
  ImGui::Dummy(ImVec2(width, h));
}

// Per axis: the stick sent, what physics applies of it, the measured rate and where the axis
// would stop (at its acceleration limit) if the stick went to neutral now.
void MotionPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Motion###motion", x, y, w, h)) {
    const crane_msgs::lcmt_crane_state* own = v.model.own_crane();
    if (own == nullptr) {
      ImGui::TextColored(kGrey, "no data");
    } else {
      const auto axes = MotionOf(*own, v.last_command, v.scenario != nullptr &&
                                                               v.model.own_crane_index() <
                                                                   static_cast<int>(v.scenario->cranes.size())
                                                           ? &v.scenario->cranes[v.model.own_crane_index()].crane
                                                           : nullptr,
                                 v.model.station_id());
      const ImGuiTableFlags flags = ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg;
      if (ImGui::BeginTable("motion_table", 3, flags)) {
        ImGui::TableSetupColumn("axis", ImGuiTableColumnFlags_WidthStretch, 0.8f);
        ImGui::TableSetupColumn("stick / applied", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        ImGui::TableSetupColumn("rate / stop", ImGuiTableColumnFlags_WidthStretch, 1.4f);
        ImGui::TableHeadersRow();
        for (const AxisMotion& m : axes) {
          // Two lines per axis: name, sent stick, measured rate; limit, applied stick, stop.
          const double rate = std::abs(m.rate) < 5e-4 ? 0.0 : m.rate;  // no "-0.000"
          const bool moving = rate != 0.0;
          ImGui::TableNextRow();
          ImGui::TableSetColumnIndex(0);
          ImGui::Text("%s +%s", m.name, m.plus);
          if (m.max_rate > 0.0) ImGui::TextColored(kGrey, "max %.2f", m.max_rate);
          ImGui::TableSetColumnIndex(1);
          const float bar = ImGui::GetContentRegionAvail().x;
          StickBar(static_cast<float>(m.stick), kGrey, bar);
          StickBar(static_cast<float>(m.effective), m.interlocked ? kRed : kGreen, bar);
          ImGui::TableSetColumnIndex(2);
          ImGui::TextColored(moving ? kWhite : kGrey, "%+.3f %s/s", rate, m.unit);
          if (m.interlocked && m.stick != 0.0) {
            ImGui::TextColored(kRed, "INTERLOCK: stick to 0");
          } else if (m.blocked) {
            ImGui::TextColored(kRed, "LMI BLOCKED");
          } else if (!moving) {
            ImGui::TextColored(kGrey, "stopped");
          } else if (m.max_rate > 0.0) {
            ImGui::TextColored(m.coasting ? kAmber : kGrey, "%s %.1f s, %+.2f %s", m.coasting ? "COASTS" : "stop",
                               m.stop_time_s, m.stop_distance, m.unit);
          } else {
            ImGui::TextColored(m.coasting ? kAmber : kGrey, m.coasting ? "COASTING" : "moving");
          }
        }
        ImGui::EndTable();
      }
      const auto& c = v.last_command;
      ImGui::TextColored(c.dead_man ? kGreen : kGrey, "DEAD-MAN %s", c.dead_man ? "held" : "released");
      ImGui::SameLine();
      ImGui::TextColored(c.e_stop ? kRed : kGrey, "  E-STOP %s", c.e_stop ? "PRESSED" : "off");
      ImGui::SameLine();
      ImGui::TextColored(c.rigging_tie ? kAmber : kGrey, "  TIE");
      ImGui::SameLine();
      ImGui::TextColored(c.rigging_release ? kAmber : kGrey, "  RELEASE");
      if (v.reset_progress > 0.0) {
        char text[64];
        std::snprintf(text, sizeof text, "e-stop reset: keep %s held", KeyNames::kReset);
        ImGui::PushStyleColor(ImGuiCol_PlotHistogram, kAmber);
        ImGui::ProgressBar(static_cast<float>(v.reset_progress), ImVec2(-1, 0), text);
        ImGui::PopStyleColor();
      }
    }
  }
  ImGui::End();
}

void PartnerPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Partner crane###partner", x, y, w, h)) {
    const crane_msgs::lcmt_crane_state* partner = v.model.partner_crane();
    if (partner == nullptr) {
      ImGui::TextColored(kGrey, "no partner crane in the world state");
    } else {
      const CraneFigures f = FiguresOf(*partner);
      ImGui::Text("%s", f.name.c_str());
      LmiBar(f, ImGui::GetTextLineHeight() * 1.3f);
      CraneTable("partner_table", f, false);
    }
  }
  ImGui::End();
}

void LoadAndLinkPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Load and session###load", x, y, w, h)) {
    const crane_msgs::lcmt_world_state* world = v.model.world();
    if (world == nullptr) {
      ImGui::TextColored(kGrey, "no world state yet");
    } else if (ImGui::BeginTable("load_table", 2, ImGuiTableFlags_SizingStretchProp)) {
      const LoadFigures f = LoadFiguresOf(*world);
      Row("Tilt from horizontal", "%.2f deg", f.tilt_deg);
      const ImVec4 clearance = f.clearance_m < 0.3 ? kAmber : kWhite;
      Row("Load above ground", "%.2f m", f.clearance_m, &clearance);
      NearestRow("Nearest to own crane", NearestOf(*world, v.model.own_crane_index()));
      NearestRow("Nearest to load", NearestOf(*world, -1));
      Row("Load speed", "%.3f m/s", f.speed_m_s);
      Row("On supports", "%.0f %%", f.supported_pct);
      Row("Sim time", "%.1f s", static_cast<double>(world->utime) * 1e-6);
      TextRow("Session", RunStateName(world->run_state), world->run_state == 0 ? kGreen : kAmber);
      ImGui::EndTable();
    }
    ImGui::Separator();
    const LinkState link = v.model.link();
    const double age = v.model.world_state_age_s(v.now_us);
    ImGui::TextColored(link == LinkState::kUp ? kGreen : kRed, "Physics link: %s", LinkStateName(link));
    if (age >= 0.0) {
      ImGui::SameLine();
      ImGui::Text("(%.2f s ago)", age);
    }
    ImGui::Text("Commands %.0f Hz, rejected packets %lld", v.command_rate_hz,
                static_cast<long long>(v.rejected_packets));
    if (v.plan != nullptr) {
      ImGui::Text("Script '%s': step %zu of %zu%s", v.plan->name.c_str(), v.plan->next_step, v.plan->steps,
                  v.plan->finished ? " (finished)" : "");
      if (v.plan->failed) ImGui::TextColored(kRed, "FAILED: %s", v.plan->failure.c_str());
      if (v.plan->log != nullptr && !v.plan->log->empty()) ImGui::TextWrapped("%s", v.plan->log->back().c_str());
    }
  }
  ImGui::End();
}

void EventsPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Alarms and events###events", x, y, w, h)) {
    const crane_msgs::lcmt_world_state* world = v.model.world();
    if (world != nullptr && !world->alarms.empty()) {
      ImGui::TextUnformatted("Active:");
      for (const auto& a : world->alarms) {
        ImGui::PushStyleColor(ImGuiCol_Text, a.severity >= 2 ? kRed : kAmber);
        ImGui::TextWrapped("%s: %s", AlarmCodeName(a.code), a.text.c_str());
        ImGui::PopStyleColor();
      }
      ImGui::Separator();
    }
    if (v.model.events().empty()) ImGui::TextColored(kGrey, "no events");
    for (const EventEntry& e : v.model.events()) {
      const auto& a = e.alarm;
      const ImVec4 colour = a.severity >= 2 ? kRed : (a.severity == 1 ? kAmber : kWhite);
      ImGui::PushStyleColor(ImGuiCol_Text, colour);
      ImGui::TextWrapped("%6.1f s %s: %s", static_cast<double>(a.utime) * 1e-6, AlarmCodeName(a.code), a.text.c_str());
      ImGui::PopStyleColor();
    }
  }
  ImGui::End();
}

// The keyboard focus (a clear frame around the whole window) and the main keys.
void Footer(const WindowState& window, float width, float height, float footer_h) {
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImVec4 edge = window.focused ? kGreen : kGrey;
  draw->AddRect(ImVec2(2, 2), ImVec2(width - 2, height - 2), ImGui::GetColorU32(edge), 0.0f, 0,
                window.focused ? 6.0f : 2.0f);
  ImGui::SetNextWindowPos(ImVec2(0, height - footer_h));
  ImGui::SetNextWindowSize(ImVec2(width, footer_h));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("##footer", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  if (window.focused) {
    ImGui::TextColored(kGreen, "KEYBOARD: %s - %s crane", window.station.c_str(), window.crane.c_str());
  } else {
    ImGui::TextColored(kAmber, "NO KEYBOARD FOCUS - click this window to drive %s from it", window.crane.c_str());
  }
  ImGui::SameLine();
  ImGui::TextColored(kGrey, "   gamepad: %s", window.gamepad.empty() ? "none" : window.gamepad.c_str());
  ImGui::TextColored(kWhite,
                     "F1 help | C claim X release | SPACE dead-man | W/S hoist A/D slew arrows boom/travel | "
                     "E E-STOP | BKSP 1 s reset | Esc close");
  ImGui::End();
}

void CentredWindow(const char* id, float width, float height, float w, float h) {
  // Dim everything behind the dialog, then an opaque dialog on top.
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::SetNextWindowFocus();
  ImGui::Begin("##dim", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::End();
  ImGui::SetNextWindowFocus();
  ImGui::SetNextWindowPos(ImVec2(0.5f * (width - w), 0.5f * (height - h)));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin(id, nullptr, kPanelFlags | ImGuiWindowFlags_NoScrollbar);
}

void HelpOverlay(const WindowState& window, float width, float height) {
  CentredWindow("Keys and gamepad (F1 closes)###help", width, height, std::min(width - 40.0f, 760.0f),
                std::min(height - 40.0f, 520.0f));
  ImGui::TextUnformatted(KeyHelpText(window.mapping).c_str());
  ImGui::End();
}

void ConfirmClose(const WindowState& window, float width, float height) {
  CentredWindow("Close this console?###confirm", width, height, std::min(width - 40.0f, 620.0f), 150.0f);
  ImGui::TextColored(kAmber, "Close the %s console?", window.station.c_str());
  ImGui::TextWrapped("The claim on the %s crane is released and the crane is held; the other station goes on.",
                     window.crane.c_str());
  ImGui::Spacing();
  ImGui::TextColored(kWhite, "Y = close      N or Esc = stay");
  ImGui::End();
}

}  // namespace

std::string KeyHelpText(const GamepadMapping* mapping) {
  std::string text =
      "Keyboard (this window must have the keyboard: click it)\n"
      "  C                claim this station's crane      X   release the claim\n"
      "  SPACE (hold)     dead-man: motions only while held\n"
      "  W / S            hoist up / down                 A / D      slew left / right\n"
      "  Up / Down        boom up / down                  Left/Right travel back / forward\n"
      "  Shift (hold)     fine: sticks at 30 %\n"
      "  E                E-STOP (latches; pressing again changes nothing)\n"
      "  BACKSPACE 1 s    reset the e-stop, then sticks to neutral + dead-man to re-arm\n"
      "  T / R            tie / release this crane's rigging\n"
      "  F1               this help                       Esc        close (asks first)\n"
      "\n"
      "Interlocks: after a dead-man release, a hold or an e-stop an axis moves again only once its\n"
      "stick has been at neutral with the dead-man held. Motions ramp at the axis's acceleration\n"
      "limit: the Motion panel shows how long and how far each axis coasts.\n";
  if (mapping != nullptr) {
    text += "\nGamepad (" + (mapping->source_file.empty() ? std::string("built-in mapping") : mapping->source_file) +
            ")\n";
    for (int s = 0; s < kCraneStickCount; ++s) {
      if (mapping->axes[s].control.empty()) continue;
      text += "  " + std::string(CraneStickName(s)) + ": " + mapping->axes[s].control +
              (mapping->axes[s].sign < 0 ? " (reversed)" : "") + "\n";
    }
    auto button = [&](const char* what, const std::string& name) {
      if (!name.empty()) text += "  " + std::string(what) + ": " + name + "\n";
    };
    button("dead-man (hold)", mapping->dead_man);
    button("e-stop", mapping->e_stop);
    button("e-stop reset (hold 1 s)", mapping->e_stop_reset);
    button("claim", mapping->claim);
    button("tie", mapping->tie);
    button("release rigging", mapping->release);
  }
  return text;
}

void DrawPanels(const FrameView& v, const WindowState& window, float width, float height) {
  const float row = ImGui::GetTextLineHeightWithSpacing() * 1.9f;
  const float top = v.banners.empty() ? 0.0f : row * static_cast<float>(v.banners.size()) + 10.0f;
  const float footer = ImGui::GetTextLineHeightWithSpacing() * 2.0f + 12.0f;
  const float body = std::max(100.0f, height - top - footer);
  // Columns 30 / 40 / 30 %: the motion table needs the room.
  const float left = 0.3f * width, middle = 0.4f * width, right = width - left - middle;
  OwnCranePanel(v, 0, top, left, body);
  MotionPanel(v, left, top, middle, body * 0.62f);
  PartnerPanel(v, left, top + body * 0.62f, middle, body * 0.38f);
  LoadAndLinkPanel(v, left + middle, top, right, body * 0.5f);
  EventsPanel(v, left + middle, top + body * 0.5f, right, body * 0.5f);
  Banners(v, width);
  Footer(window, width, height, footer);
  if (window.help) HelpOverlay(window, width, height);
  if (window.confirm_close) ConfirmClose(window, width, height);
}

}  // namespace rig::console
