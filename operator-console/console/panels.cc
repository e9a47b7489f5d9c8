#include "console/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

// Horizontal bar 0..120 % coloured by the LMI level, with marks at 90 and 100 %.
void LmiBar(const CraneFigures& f, float height) {
  const float fraction = static_cast<float>(std::clamp(f.capacity_pct / 120.0, 0.0, 1.0));
  char overlay[48];
  std::snprintf(overlay, sizeof overlay, "%.1f %% of %.1f t", f.capacity_pct, f.rated_capacity_t);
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
  Row("Capacity", "%.1f %%", f.capacity_pct, &lmi);
  Row("Boom angle", "%.2f deg", f.boom_angle_deg);
  Row("Working radius", "%.2f m", f.working_radius_m);
  if (full) {
    Row("Hoist rope", "%.2f m", f.rope_length_m);
    const ImVec4 cable = f.cable_angle_deg > 2.0 ? kAmber : kWhite;
    Row("Cable angle", "%.2f deg", f.cable_angle_deg, &cable);
    Row("Travel", "%.2f m", f.travel_m);
    Row("Slew", "%.2f deg", f.slew_deg);
    Row("Slings tied", "%.0f", f.rigging_attached);
  }
  TextRow("Tandem check", f.tandem_ok ? "ok" : "EXCEEDED", f.tandem_ok ? kGreen : kRed);
  TextRow("Blocked", f.blocked.empty() ? "none" : f.blocked, f.blocked.empty() ? kGreen : kRed);
  const ImVec4 control = f.control_state == 0 ? kGreen : (f.control_state == 1 ? kAmber : kRed);
  TextRow("Control", ControlStateName(f.control_state), control);
  TextRow("Owner", f.owner_station.empty() ? "(free)" : f.owner_station, kWhite);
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
      ImGui::TextUnformatted("Load moment indicator");
      LmiBar(f, ImGui::GetTextLineHeight() * 2.0f);
      CraneTable("own_table", f, true);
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

void LoadPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Load###load", x, y, w, h)) {
    const crane_msgs::lcmt_world_state* world = v.model.world();
    if (world == nullptr) {
      ImGui::TextColored(kGrey, "no world state yet");
    } else if (ImGui::BeginTable("load_table", 2, ImGuiTableFlags_SizingStretchProp)) {
      const LoadFigures f = LoadFiguresOf(*world);
      Row("Tilt", "%.2f deg", f.tilt_deg);
      const ImVec4 clearance = f.clearance_m < 0.3 ? kAmber : kWhite;
      Row("Clearance", "%.2f m", f.clearance_m, &clearance);
      Row("Speed", "%.3f m/s", f.speed_m_s);
      Row("On supports", "%.0f %%", f.supported_pct);
      Row("Sim time", "%.1f s", static_cast<double>(world->utime) * 1e-6);
      TextRow("Session", RunStateName(world->run_state), world->run_state == 0 ? kGreen : kAmber);
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

// A stick from -1 to +1: filled from the centre (neutral) toward the value.
void StickBar(const char* label, float value) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  const float h = ImGui::GetFrameHeight();
  const float mid = p.x + 0.5f * w;
  const float end = mid + 0.5f * w * std::clamp(value, -1.0f, 1.0f);
  draw->AddRectFilled(p, ImVec2(p.x + w, p.y + h), ImGui::GetColorU32(ImGuiCol_FrameBg), 3.0f);
  draw->AddRectFilled(ImVec2(std::min(mid, end), p.y), ImVec2(std::max(mid, end), p.y + h), ImGui::GetColorU32(kAmber));
  draw->AddLine(ImVec2(mid, p.y), ImVec2(mid, p.y + h), ImGui::GetColorU32(kWhite), 1.0f);
  char text[48];
  std::snprintf(text, sizeof text, "%s %+.2f", label, value);
  draw->AddText(ImVec2(p.x + 6.0f, p.y + ImGui::GetStyle().FramePadding.y), ImGui::GetColorU32(kWhite), text);
  ImGui::Dummy(ImVec2(w, h));
}

void LinkAndSticksPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Link and sticks###link", x, y, w, h)) {
    const LinkState link = v.model.link();
    const ImVec4 colour = link == LinkState::kUp ? kGreen : kRed;
    const double age = v.model.world_state_age_s(v.now_us);
    ImGui::TextColored(colour, "Physics link: %s", LinkStateName(link));
    if (age >= 0.0) {
      ImGui::SameLine();
      ImGui::Text("(last world state %.2f s ago)", age);
    }
    ImGui::Text("Commands %.0f Hz, rejected packets %lld", v.command_rate_hz,
                static_cast<long long>(v.rejected_packets));
    for (const auto& [key, entry] : v.model.heartbeats()) {
      const double hb_age = static_cast<double>(v.now_us - entry.received_us) * 1e-6;
      ImGui::TextColored(hb_age < 2.0 ? kWhite : kGrey, "%s  %.0f Hz  (%.1f s ago)", key.c_str(),
                         entry.heartbeat.rate_hz, hb_age);
    }
    ImGui::Separator();
    const auto& c = v.last_command;
    ImGui::TextUnformatted("Sent to physics (operator sense):");
    StickBar("hoist up", c.hoist_up);
    StickBar("boom up", c.boom_up);
    StickBar("slew left", c.slew_left);
    StickBar("travel fwd", c.travel_forward);
    ImGui::TextColored(c.dead_man ? kGreen : kGrey, "DEAD-MAN %s", c.dead_man ? "held" : "released");
    ImGui::SameLine();
    ImGui::TextColored(c.e_stop ? kRed : kGrey, "  E-STOP %s", c.e_stop ? "ON" : "off");
    ImGui::TextColored(c.rigging_tie ? kAmber : kGrey, "TIE");
    ImGui::SameLine();
    ImGui::TextColored(c.rigging_release ? kAmber : kGrey, "  RELEASE");
    ImGui::SameLine();
    ImGui::Text("  seq %lld", static_cast<long long>(c.sequence));
    if (v.plan != nullptr) {
      ImGui::Separator();
      ImGui::Text("Script '%s': step %zu of %zu%s", v.plan->name.c_str(), v.plan->next_step, v.plan->steps,
                  v.plan->finished ? " (finished)" : "");
      if (v.plan->failed) ImGui::TextColored(kRed, "FAILED: %s", v.plan->failure.c_str());
      if (v.plan->log != nullptr && !v.plan->log->empty()) {
        ImGui::TextWrapped("%s", v.plan->log->back().c_str());
      }
    }
  }
  ImGui::End();
}

void EventsPanel(const FrameView& v, float x, float y, float w, float h) {
  if (BeginPanel("Alarms and events###events", x, y, w, h)) {
    if (v.model.events().empty()) ImGui::TextColored(kGrey, "none");
    for (const EventEntry& e : v.model.events()) {
      const auto& a = e.alarm;
      const ImVec4 colour = a.severity >= 2 ? kRed : (a.severity == 1 ? kAmber : kWhite);
      ImGui::TextColored(colour, "%7.1f s  %-11s %s", static_cast<double>(a.utime) * 1e-6, AlarmCodeName(a.code),
                         a.text.c_str());
    }
    // Active alarms carried in the world state.
    const crane_msgs::lcmt_world_state* world = v.model.world();
    if (world != nullptr && !world->alarms.empty()) {
      ImGui::Separator();
      ImGui::TextUnformatted("Active:");
      for (const auto& a : world->alarms) {
        ImGui::TextColored(a.severity >= 2 ? kRed : kAmber, "%-11s %s", AlarmCodeName(a.code), a.text.c_str());
      }
    }
  }
  ImGui::End();
}

}  // namespace

void DrawPanels(const FrameView& v, float width, float height) {
  const float row = ImGui::GetTextLineHeightWithSpacing() * 1.9f;
  const float top = v.banners.empty() ? 0.0f : row * static_cast<float>(v.banners.size()) + 10.0f;
  const float body = std::max(100.0f, height - top);
  const float col = width / 3.0f;
  OwnCranePanel(v, 0, top, col, body);
  PartnerPanel(v, col, top, col, body * 0.55f);
  LoadPanel(v, col, top + body * 0.55f, col, body * 0.45f);
  LinkAndSticksPanel(v, 2 * col, top, col, body * 0.55f);
  EventsPanel(v, 2 * col, top + body * 0.55f, col, body * 0.45f);
  Banners(v, width);
}

}  // namespace rig::console
