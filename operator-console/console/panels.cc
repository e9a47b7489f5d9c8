#include "console/panels.h"

#include "console/panel_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace rig::console {
namespace {

using namespace widgets;  // the panels are built from them

// What a crane's table shows besides its own message: its share of the load and the tandem rule.
struct CraneExtras {
  LoadShare share;  // own_pct is this crane's
  TandemFigures tandem;
};

CraneExtras ExtrasOf(const CraneFigures& f, const CraneFigures* other, const ConsoleSite& site) {
  CraneExtras e;
  if (other != nullptr) e.share = LoadShareOf(f, *other);
  const int index = std::clamp(f.crane_index, 0, 1);
  e.tandem = TandemOf(f, site.tandem_factor[index]);
  return e;
}

// A crane's figures, label-value pairs, `pairs` of them side by side per row (2 on a wide panel).
// full: the own crane's panel (rigging, no hoist speed: the motion panel has the rates);
// otherwise the partner's.
void CraneTable(const char* id, const CraneFigures& f, const CraneExtras& e, bool full, int pairs, const char* panel,
                DrawnText* out) {
  std::vector<Cell> cells;
  cells.push_back(Value("Hook load", "%.2f t", f.hook_load_t));
  cells.push_back(e.share.known ? Value("Load share", "%.0f %%", e.share.own_pct)
                                : Cell{"Load share", "- (no load)", kGrey});
  if (f.lmi_rated) {
    cells.push_back(Value("Capacity (LMI)", "%.1f %%", f.capacity_pct, ColourOf(f.lmi_level), "LMI"));
    if (full) cells.push_back(Value("Capacity now", "%.1f %%", f.dynamic_capacity_pct, kWhite, "LMI now"));
  } else {
    cells.push_back({"Capacity", "not rated: radius outside the chart", ColourOf(Level::kDanger)});
  }
  if (e.tandem.rated) {
    // The label names the rule, with the scenario's factor as given (%g: 1.25 stays 1.25, where
    // %.1f showed "1.2" for it).
    char label[48];
    std::snprintf(label, sizeof label, "Tandem cap. (chart / %g)", e.tandem.tandem_factor);
    cells.push_back(Value(label, "%.1f t", e.tandem.derated_capacity_t, kWhite, "Tandem cap."));
    char margin[48];
    std::snprintf(margin, sizeof margin, "%.1f t, %.0f %%", e.tandem.margin_t, e.tandem.margin_pct);
    cells.push_back({"Tandem margin", margin,
                     e.tandem.margin_t < 0.0      ? kRed
                     : e.tandem.margin_pct < 10.0 ? kAmber
                                                  : kGreen,
                     "Margin"});
  }
  cells.push_back(Value("Boom angle", "%.2f deg", f.boom_angle_deg, kWhite, "Boom"));
  cells.push_back(Value("Working radius", "%.2f m", f.working_radius_m, kWhite, "Radius"));
  cells.push_back(Value("Slew", "%.2f deg", f.slew_deg));
  cells.push_back(Value("Hook above ground", "%.2f m", f.hook_height_m, kWhite, "Hook height"));
  cells.push_back(Value("Hoist rope", "%.2f m", f.rope_length_m, kWhite, "Rope"));
  if (!full) {
    const double speed = std::abs(f.hoist_rate_m_s) < 5e-4 ? 0.0 : f.hoist_rate_m_s;
    cells.push_back(Value("Hoist speed (+ up)", "%+.3f m/s", speed, kWhite, "Hoist (+up)"));
  }
  cells.push_back(Value("Cable angle from vertical", "%.2f deg", f.cable_angle_deg,
                        f.cable_angle_deg > 2.0 ? kAmber : kWhite, "Cable angle"));
  cells.push_back(Value("Travel", "%.2f m", f.travel_m));
  if (full) {
    cells.push_back(Value("Slings tied", "%.0f", f.rigging_attached, kWhite, "Slings"));
    if (f.rigging_attached > 0) {
      // A sling below 0.05 t carries nothing: slack (the elastic sling hangs, it cannot push).
      auto sling = [](double t) {
        char out[24];
        if (t < 0.05) {
          std::snprintf(out, sizeof out, "slack");
        } else {
          std::snprintf(out, sizeof out, "%.1f t", t);
        }
        return std::string(out);
      };
      const std::string text = f.rigging_attached > 1
                                   ? sling(f.sling_tension_t[0]) + " / " + sling(f.sling_tension_t[1])
                                   : sling(f.sling_tension_t[0]);
      const bool any_slack = f.sling_tension_t[0] < 0.05 || (f.rigging_attached > 1 && f.sling_tension_t[1] < 0.05);
      cells.push_back({"Sling pull", text, any_slack ? kAmber : kWhite});
    }
  }
  cells.push_back({"Tandem check", f.tandem_ok ? "ok" : "EXCEEDED", f.tandem_ok ? kGreen : kRed, "Tandem"});
  cells.push_back({"Blocked", f.blocked.empty() ? "none" : f.blocked, f.blocked.empty() ? kGreen : kRed});
  const ImVec4 control = f.control_state == 0 ? kGreen : (f.control_state == 2 || f.control_state == 3 ? kRed : kAmber);
  cells.push_back({"Control", ControlStateName(f.control_state), control});
  cells.push_back({"Owner", f.owner_station.empty() ? "(free)" : f.owner_station, kWhite});
  if (!f.e_stop_station.empty()) cells.push_back({"E-stop by", f.e_stop_station, kRed});
  CellTable(id, cells, pairs, panel, out);
}

// The link panel's line in replay mode: what comes from rig-replay.
std::string ReplayStatusText(LinkState link, double world_states_per_s, double age_s) {
  switch (link) {
    case LinkState::kWaiting:
      return "replay: waiting for rig-replay's first world state";
    case LinkState::kLost:
      return Format("replay: no world state for %.1f s\n(the player is paused or at its end)", age_s);
    case LinkState::kUp:
      break;
  }
  return Format("replay: %.0f world states/s from rig-replay", world_states_per_s);
}

void Banners(const FrameView& v, float width, DrawnText* out) {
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
    const ImVec4 fill = b.replay ? kReplay : ColourOf(b.level);
    draw->AddRectFilled(p, ImVec2(p.x + w, p.y + row - 4.0f), ImGui::GetColorU32(fill), 4.0f);
    ImGui::SetCursorScreenPos(ImVec2(p.x + 10.0f, p.y + 0.2f * row));
    ImGui::SetWindowFontScale(b.level == Level::kDanger || b.replay ? 1.5f : 1.25f);
    ImGui::TextColored(b.level == Level::kWarning && !b.replay ? ImVec4(0, 0, 0, 1) : kWhite, "%s", b.text.c_str());
    Note(out, "banner",
         b.replay                         ? "replay"
         : b.level == Level::kDanger      ? "danger"
         : b.level == Level::kWarning     ? "warning"
                                          : "info",
         b.text);
    ImGui::SetWindowFontScale(1.0f);
    ImGui::SetCursorScreenPos(ImVec2(p.x, p.y + row));
  }
  ImGui::End();
}

void OwnCranePanel(const FrameView& v, float x, float y, float w, float h, DrawnText* out) {
  char title[96];
  if (v.model.replay()) {
    std::snprintf(title, sizeof title, "Crane (REPLAY)###own");
  } else {
    std::snprintf(title, sizeof title, "Own crane - %s###own", v.model.station_id().c_str());
  }
  if (BeginPanel(title, x, y, w, h)) {
    const crane_msgs::lcmt_crane_state* own = v.model.own_crane();
    if (own == nullptr) {
      const std::string text = Format("no data for crane %d", v.model.own_crane_index());
      ImGui::TextColored(kGrey, "%s", text.c_str());
      Note(out, "own", "crane", text);
    } else {
      const CraneFigures f = FiguresOf(*own);
      ImGui::SetWindowFontScale(1.4f);
      ImGui::Text("%s", f.name.c_str());
      ImGui::SetWindowFontScale(1.0f);
      ImGui::SameLine();
      const bool mine = f.owner_station == v.model.station_id();
      std::string claim;
      if (v.model.replay()) {  // the recording's owner; this console claims nothing
        claim = f.owner_station.empty() ? "not claimed (recorded)" : "driven by " + f.owner_station + " (recorded)";
        ImGui::TextColored(kGrey, "  %s", claim.c_str());
      } else if (mine) {
        claim = "claimed by this station";
        ImGui::TextColored(kGreen, "  %s", claim.c_str());
      } else if (!f.owner_station.empty()) {
        claim = "driven by " + f.owner_station;
        ImGui::TextColored(kRed, "  %s", claim.c_str());
      } else if (v.claimed) {
        claim = "claim sent";
        ImGui::TextColored(kAmber, "  %s", claim.c_str());
      } else {
        claim = Format("not claimed (%s)", KeyNames::kClaim);
        ImGui::TextColored(kAmber, "  %s", claim.c_str());
      }
      Note(out, "own", "crane", f.name);
      Note(out, "own", "claim", claim);
      ImGui::TextUnformatted("Load moment indicator");
      Note(out, "own", "Load moment indicator", LmiBar(f, ImGui::GetTextLineHeight() * 2.0f));
      const crane_msgs::lcmt_crane_state* partner = v.model.partner_crane();
      const CraneFigures other = partner != nullptr ? FiguresOf(*partner) : CraneFigures();
      CraneTable("own_table", f, ExtrasOf(f, partner != nullptr ? &other : nullptr, v.site), true, 1, "own", out);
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
void MotionPanel(const FrameView& v, float x, float y, float w, float h, DrawnText* out) {
  if (BeginPanel("Motion###motion", x, y, w, h)) {
    const crane_msgs::lcmt_crane_state* own = v.model.own_crane();
    if (own == nullptr) {
      ImGui::TextColored(kGrey, "no data");
      Note(out, "motion", "axes", "no data");
    } else {
      auto axes = MotionOf(*own, v.last_command, v.scenario != nullptr &&
                                                               v.model.own_crane_index() <
                                                                   static_cast<int>(v.scenario->cranes.size())
                                                           ? &v.scenario->cranes[v.model.own_crane_index()].crane
                                                           : nullptr,
                                 v.model.station_id());
      // A replay knows no sticks (the world state does not carry them): a moving axis is not
      // known to coast.
      if (v.model.replay()) {
        for (AxisMotion& m : axes) m.coasting = false;
      }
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
          const std::string axis = Format("%s +%s", m.name, m.plus);
          ImGui::TableNextRow();
          ImGui::TableSetColumnIndex(0);
          ImGui::TextUnformatted(axis.c_str());
          if (m.max_rate > 0.0) {
            const std::string max = Format("max %.2f", m.max_rate);
            ImGui::TextColored(kGrey, "%s", max.c_str());
            Note(out, "motion", axis + " max", max);
          }
          ImGui::TableSetColumnIndex(1);
          const float bar = ImGui::GetContentRegionAvail().x;
          if (v.model.replay()) {
            ImGui::TextColored(kGrey, "-");  // the recorded sticks are not in the world state
          } else {
            StickBar(static_cast<float>(m.stick), kGrey, bar);
            StickBar(static_cast<float>(m.effective), m.interlocked ? kRed : kGreen, bar);
          }
          ImGui::TableSetColumnIndex(2);
          const std::string rate_text = Format("%+.3f %s/s", rate, m.unit);
          ImGui::TextColored(moving ? kWhite : kGrey, "%s", rate_text.c_str());
          Note(out, "motion", axis + " rate", rate_text);
          std::string stop;
          ImVec4 colour = kGrey;
          if (m.interlocked && m.stick != 0.0) {
            stop = "INTERLOCK: stick to 0";
            colour = kRed;
          } else if (m.blocked) {
            stop = "LMI BLOCKED";
            colour = kRed;
          } else if (!moving) {
            stop = "stopped";
          } else if (m.max_rate > 0.0) {
            stop = Format("%s %.1f s, %+.2f %s", m.coasting ? "COASTS" : "stop", m.stop_time_s, m.stop_distance,
                          m.unit);
            colour = m.coasting ? kAmber : kGrey;
          } else {
            stop = m.coasting ? "COASTING" : "moving";
            colour = m.coasting ? kAmber : kGrey;
          }
          ImGui::TextColored(colour, "%s", stop.c_str());
          Note(out, "motion", axis + " stop", stop);
        }
        ImGui::EndTable();
      }
      const auto& c = v.last_command;
      if (v.model.replay()) {
        const char* text = "REPLAY: no sticks are sent from here; the rates are the recording's";
        ImGui::TextColored(kGrey, "%s", text);
        Note(out, "motion", "sticks", text);
        ImGui::End();
        return;
      }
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

void PartnerPanel(const FrameView& v, float x, float y, float w, float h, DrawnText* out) {
  if (BeginPanel("Partner crane###partner", x, y, w, h)) {
    const crane_msgs::lcmt_crane_state* partner = v.model.partner_crane();
    if (partner == nullptr) {
      ImGui::TextColored(kGrey, "no partner crane in the world state");
      Note(out, "partner", "crane", "no partner crane in the world state");
    } else {
      const CraneFigures f = FiguresOf(*partner);
      const crane_msgs::lcmt_crane_state* own = v.model.own_crane();
      const CraneFigures other = own != nullptr ? FiguresOf(*own) : CraneFigures();
      ImGui::Text("%s", f.name.c_str());
      Note(out, "partner", "crane", f.name);
      Note(out, "partner", "Load moment indicator", LmiBar(f, ImGui::GetTextLineHeight() * 1.3f));
      // Two pairs a row where there is room (the 1280 px window), one in a tiled 640 px one.
      CraneTable("partner_table", f, ExtrasOf(f, own != nullptr ? &other : nullptr, v.site), false,
                 w >= 440.0f ? 2 : 1, "partner", out);
    }
  }
  ImGui::End();
}

void LoadAndLinkPanel(const FrameView& v, float x, float y, float w, float h, DrawnText* out) {
  if (BeginPanel("Load and session###load", x, y, w, h)) {
    const crane_msgs::lcmt_world_state* world = v.model.world();
    if (world == nullptr) {
      ImGui::TextColored(kGrey, "no world state yet");
      Note(out, "load", "world state", "no world state yet");
    } else {
      const LoadFigures f = LoadFiguresOf(*world);
      const TargetFigures t = TargetOf(*world, v.site);
      std::vector<Cell> cells;
      cells.push_back(Value("Tilt from horizontal", "%.2f deg", f.tilt_deg));
      cells.push_back(
          Value("Load above ground", "%.2f m", f.clearance_m, f.clearance_m < 0.3 ? kAmber : kWhite, "Above ground"));
      if (t.known) {
        cells.push_back(Value("Above target (foundation)", "%.2f m", t.above_target_m, kWhite, "Above target"));
        cells.push_back(Value(t.from_bottom ? "To target (bottom centre)" : "To target (centre of mass)", "%.2f m",
                              t.to_target_m, kWhite, t.from_bottom ? "To target" : "To target (CoM)"));
      } else {
        cells.push_back({"Target", "foundation unknown (no --scenario)", kGrey});
      }
      auto nearest = [&cells](const char* label, const char* brief, const NearestObstacle& n) {
        char text[160];
        if (!n.known) {
          cells.push_back({label, "no clearance data", kGrey, brief});
        } else if (!n.within_watch) {
          std::snprintf(text, sizeof text, "nothing within %.0f m", n.distance_m);
          cells.push_back({label, text, kGreen, brief});
        } else {
          std::snprintf(text, sizeof text, "%s %.2f m from %s", n.part.c_str(), n.distance_m, n.obstacle.c_str());
          cells.push_back({label, text, n.level >= 2 ? kRed : n.level == 1 ? kAmber : kWhite, brief});
        }
      };
      nearest("Nearest to own crane", "Near crane", NearestOf(*world, v.model.own_crane_index()));
      nearest("Nearest to load", "Near load", NearestOf(*world, -1));
      cells.push_back(Value("Load speed", "%.3f m/s", f.speed_m_s));
      char wind[64];
      if (f.wind_m_s < 0.05) std::snprintf(wind, sizeof wind, "calm");
      else std::snprintf(wind, sizeof wind, "%.1f m/s toward %.0f deg", f.wind_m_s, f.wind_toward_deg);
      cells.push_back({"Wind", wind, f.wind_m_s >= 10.0 ? kAmber : kWhite});
      cells.push_back(Value("On supports", "%.0f %%", f.supported_pct));
      char session[64];
      std::snprintf(session, sizeof session, "%s, sim %.1f s", RunStateName(world->run_state),
                    static_cast<double>(world->utime) * 1e-6);
      cells.push_back({"Session", session, world->run_state == 0 ? kGreen : kAmber});
      CellTable("load_table", cells, 1, "load", out);
    }
    ImGui::Separator();
    const LinkState link = v.model.link();
    const std::string physics =
        v.model.replay()
            ? ReplayStatusText(link, v.model.world_state_rate_hz(), v.model.world_state_age_s(v.now_us))
            : PhysicsStatusText(link, v.model.world_state_rate_hz(), world != nullptr ? world->real_time_factor : 0.0,
                                v.model.world_state_age_s(v.now_us));
    ImGui::PushStyleColor(ImGuiCol_Text, link == LinkState::kUp ? kGreen : kRed);
    ImGui::TextWrapped("%s", physics.c_str());
    ImGui::PopStyleColor();
    Note(out, "load", "physics", physics);
    const std::string commands =
        v.model.replay() ? Format("Replay: nothing is sent from here, packets refused %lld",
                                  static_cast<long long>(v.rejected_packets))
                         : Format("Commands sent %.0f /s, packets refused %lld", v.command_rate_hz,
                                  static_cast<long long>(v.rejected_packets));
    ImGui::TextUnformatted(commands.c_str());
    Note(out, "load", "commands", commands);
    if (v.plan != nullptr) {
      const std::string script = Format("Script '%s': step %zu of %zu%s", v.plan->name.c_str(), v.plan->next_step,
                                        v.plan->steps, v.plan->finished ? " (finished)" : "");
      ImGui::TextUnformatted(script.c_str());
      Note(out, "load", "script", script);
      if (v.plan->failed) {
        ImGui::TextColored(kRed, "FAILED: %s", v.plan->failure.c_str());
        Note(out, "load", "script", "FAILED: " + v.plan->failure);
      }
      if (v.plan->log != nullptr && !v.plan->log->empty()) {
        ImGui::TextWrapped("%s", v.plan->log->back().c_str());
        Note(out, "load", "script log", v.plan->log->back());
      }
    }
  }
  ImGui::End();
}

// World (x, y) -> screen: x right, y up, one scale for both axes.
struct PlanView {
  ImVec2 origin;  // screen position of (min x, max y)
  float px_per_m = 1.0f;
  double x0 = 0.0, y1 = 0.0;
  ImVec2 operator()(double x, double y) const {
    return ImVec2(origin.x + static_cast<float>((x - x0) * px_per_m),
                  origin.y + static_cast<float>((y1 - y) * px_per_m));
  }
};

const ImVec4 kCraneColour[2] = {ImVec4(0.95f, 0.75f, 0.10f, 1.0f), ImVec4(0.30f, 0.70f, 1.00f, 1.0f)};

// The site from above (mirrors the instructor's site overview, instructor-console/instructor/
// panels.cc): steel, the foundation, both cranes (base, working-radius circle, boom, hook) and
// the load's plan projection, its bottom (tail) end marked.
void TopViewPanel(const FrameView& v, float x, float y, float w, float h, DrawnText* out) {
  if (BeginPanel("Top view###plan", x, y, w, h)) {
    const crane_msgs::lcmt_world_state* world = v.model.world();
    const ImVec2 p = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
    if (world == nullptr) {
      ImGui::TextColored(kGrey, "no world state yet");
    } else if (avail.x > 20.0f && avail.y > 20.0f) {
      const PlanBounds b = PlanBoundsOf(*world, v.site);
      PlanView at;
      at.px_per_m =
          static_cast<float>(std::min(avail.x / (b.max_m[0] - b.min_m[0]), avail.y / (b.max_m[1] - b.min_m[1])));
      // Centred in the panel.
      at.x0 = 0.5 * (b.min_m[0] + b.max_m[0]) - 0.5 * avail.x / at.px_per_m;
      at.y1 = 0.5 * (b.min_m[1] + b.max_m[1]) + 0.5 * avail.y / at.px_per_m;
      at.origin = p;
      ImDrawList* draw = ImGui::GetWindowDrawList();
      const ImVec2 corner(p.x + avail.x, p.y + avail.y);
      draw->PushClipRect(p, corner, true);
      draw->AddRectFilled(p, corner, IM_COL32(28, 34, 30, 255));
      for (const PlanLine& m : v.site.steel) {
        const ImVec2 a = at(m.from_m[0], m.from_m[1]), c = at(m.to_m[0], m.to_m[1]);
        if (m.kind == 0) {
          draw->AddRectFilled(ImVec2(a.x - 1.5f, a.y - 1.5f), ImVec2(a.x + 1.5f, a.y + 1.5f),
                              IM_COL32(150, 160, 175, 255));
        } else {
          draw->AddLine(a, c, IM_COL32(110, 120, 135, 255), 1.0f);
        }
      }
      if (v.site.known) {  // the target: where the vessel is set down
        const double* f = v.site.foundation_top_m;
        const double* size = v.site.foundation_size_m;
        draw->AddRect(at(f[0] - 0.5 * size[0], f[1] + 0.5 * size[1]), at(f[0] + 0.5 * size[0], f[1] - 0.5 * size[1]),
                      IM_COL32(60, 220, 90, 255), 0.0f, 0, 2.0f);
        const ImVec2 c = at(f[0], f[1]);
        draw->AddLine(ImVec2(c.x - 4, c.y), ImVec2(c.x + 4, c.y), IM_COL32(60, 220, 90, 255));
        draw->AddLine(ImVec2(c.x, c.y - 4), ImVec2(c.x, c.y + 4), IM_COL32(60, 220, 90, 255));
      }
      for (const crane_msgs::lcmt_crane_state& c : world->cranes) {
        const int i = std::clamp<int>(c.crane_index, 0, 1);
        const ImU32 colour = ImGui::GetColorU32(kCraneColour[i]);
        const ImVec2 base = at(c.base_world_m[0], c.base_world_m[1]);
        if (v.site.max_radius_m[i] > 0.0) {  // the largest radius the boom can reach
          draw->AddCircle(base, static_cast<float>(v.site.max_radius_m[i] * at.px_per_m),
                          (colour & 0x00ffffff) | 0x40000000, 64, 1.0f);
        }
        draw->AddCircle(base, static_cast<float>(c.working_radius_m * at.px_per_m), colour, 64, 1.5f);
        draw->AddLine(base, at(c.boom_tip_world_m[0], c.boom_tip_world_m[1]), colour, 3.0f);
        draw->AddCircleFilled(base, 4.0f, colour);
        draw->AddCircle(at(c.hook_world_m[0], c.hook_world_m[1]), 4.0f, IM_COL32(255, 255, 255, 255), 12, 2.0f);
        const bool own = c.crane_index == v.model.own_crane_index();
        const std::string name = own ? c.name + " (own)" : c.name;
        draw->AddText(ImVec2(base.x + 6, base.y + 4), colour, name.c_str());
        Note(out, "top view", "crane", name);
      }
      const LoadAxis load = LoadAxisOf(*world, v.site);
      if (load.known) {
        const float thick = std::max(3.0f, static_cast<float>(v.site.load_diameter_m * at.px_per_m));
        const ImVec2 bottom = at(load.bottom_m[0], load.bottom_m[1]), top = at(load.top_m[0], load.top_m[1]);
        draw->AddLine(bottom, top, IM_COL32(220, 220, 225, 220), thick);
        // The bottom's footprint: what is set down on the foundation once the vessel stands.
        draw->AddCircle(bottom, std::max(3.0f, 0.5f * thick), IM_COL32(220, 220, 225, 255), 24, 1.5f);
        draw->AddCircleFilled(bottom, 3.0f, IM_COL32(230, 60, 50, 255));  // the tail end
      }
      draw->AddCircleFilled(at(load.cog_m[0], load.cog_m[1]), 2.5f, IM_COL32(40, 40, 40, 255));
      // Scale: 5, 10, 20 or 50 m, whichever is at least 40 px.
      double metres = 50.0;
      for (double m : {5.0, 10.0, 20.0}) {
        if (m * at.px_per_m >= 40.0) {
          metres = m;
          break;
        }
      }
      const ImVec2 s0(p.x + 6, corner.y - 6);
      draw->AddLine(s0, ImVec2(s0.x + static_cast<float>(metres * at.px_per_m), s0.y), IM_COL32(255, 255, 255, 255),
                    2.0f);
      char text[96];
      std::snprintf(text, sizeof text, "%.0f m", metres);
      draw->AddText(ImVec2(s0.x, s0.y - ImGui::GetTextLineHeight() - 2), IM_COL32(255, 255, 255, 255), text);
      Note(out, "top view", "scale", text);
      const char* legend =
          v.site.known ? "green: target, red dot: load bottom" : "no scenario: load 30 m assumed, no target";
      Note(out, "top view", "legend", legend);
      draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(p.x + 4, p.y + 2), IM_COL32(200, 200, 200, 255),
                    legend, nullptr, avail.x - 8.0f);
      draw->PopClipRect();
    }
  }
  ImGui::End();
}

void EventsPanel(const FrameView& v, float x, float y, float w, float h, DrawnText* out) {
  if (BeginPanel("Alarms and events###events", x, y, w, h)) {
    const crane_msgs::lcmt_world_state* world = v.model.world();
    if (world != nullptr && !world->alarms.empty()) {
      ImGui::TextUnformatted("Active:");
      for (const auto& a : world->alarms) {
        ImGui::PushStyleColor(ImGuiCol_Text, a.severity >= 2 ? kRed : kAmber);
        ImGui::TextWrapped("%s: %s", AlarmCodeName(a.code), a.text.c_str());
        Note(out, "events", "active", std::string(AlarmCodeName(a.code)) + ": " + a.text);
        ImGui::PopStyleColor();
      }
      ImGui::Separator();
    }
    if (v.model.events().empty()) {
      ImGui::TextColored(kGrey, "no events");
      Note(out, "events", "event", "no events");
    }
    for (const EventEntry& e : v.model.events()) {
      const auto& a = e.alarm;
      if (e.replay_seek) {
        const std::string text = Format("%6.1f s ", static_cast<double>(a.utime) * 1e-6) + a.text;
        ImGui::TextColored(kReplay, "%s", text.c_str());
        Note(out, "events", "replay", text);
        continue;
      }
      const ImVec4 colour = a.severity >= 2 ? kRed : (a.severity == 1 ? kAmber : kWhite);
      const std::string text =
          Format("%6.1f s %s: ", static_cast<double>(a.utime) * 1e-6, AlarmCodeName(a.code)) + a.text;
      ImGui::PushStyleColor(ImGuiCol_Text, colour);
      ImGui::TextWrapped("%s", text.c_str());
      ImGui::PopStyleColor();
      Note(out, "events", "event", text);
    }
  }
  ImGui::End();
}

// The keyboard focus (a clear frame around the whole window) and the main keys.
void Footer(const WindowState& window, float width, float height, float footer_h, DrawnText* out) {
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  // A replay's frame is the replay's colour: a green one would say "this window drives".
  const ImVec4 edge = window.replay ? kReplay : window.focused ? kGreen : kGrey;
  draw->AddRect(ImVec2(2, 2), ImVec2(width - 2, height - 2), ImGui::GetColorU32(edge), 0.0f, 0,
                window.focused ? 6.0f : 2.0f);
  ImGui::SetNextWindowPos(ImVec2(0, height - footer_h));
  ImGui::SetNextWindowSize(ImVec2(width, footer_h));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("##footer", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  if (window.replay) {
    const std::string text = "REPLAY of the " + window.crane + " crane - read only: this console sends nothing";
    ImGui::TextColored(kWhite, "%s", text.c_str());
    Note(out, "footer", "replay", text);
    ImGui::TextColored(kWhite, "F1 help | Esc close | no claim, no sticks, no e-stop: the player (rig-replay) drives "
                               "what is shown");
    ImGui::End();
    return;
  }
  const std::string focus =
      window.focused ? "KEYBOARD: " + window.station + " - " + window.crane + " crane"
                     : "NO KEYBOARD FOCUS - click this window to drive " + window.crane + " from it";
  ImGui::TextColored(window.focused ? kGreen : kAmber, "%s", focus.c_str());
  Note(out, "footer", "keyboard", focus);
  ImGui::SameLine();
  ImGui::TextColored(kGrey, "   gamepad: %s", window.gamepad.empty() ? "none" : window.gamepad.c_str());
  Note(out, "footer", "gamepad", window.gamepad.empty() ? "none" : window.gamepad);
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
  ImGui::TextUnformatted(KeyHelpText(window.mapping, window.replay).c_str());
  ImGui::End();
}

void ConfirmClose(const WindowState& window, float width, float height) {
  CentredWindow("Close this console?###confirm", width, height, std::min(width - 40.0f, 620.0f), 150.0f);
  if (window.replay) {
    ImGui::TextColored(kAmber, "Close this replay console?");
    ImGui::TextWrapped("It only shows the recording of the %s crane: nothing is released or held.",
                       window.crane.c_str());
  } else {
    ImGui::TextColored(kAmber, "Close the %s console?", window.station.c_str());
    ImGui::TextWrapped("The claim on the %s crane is released and the crane is held; the other station goes on.",
                       window.crane.c_str());
  }
  ImGui::Spacing();
  ImGui::TextColored(kWhite, "Y = close      N or Esc = stay");
  ImGui::End();
}

}  // namespace

std::string KeyHelpText(const GamepadMapping* mapping, bool replay) {
  if (replay) {
    return "REPLAY: this console shows a recorded session that rig-replay plays back. It only listens:\n"
           "nothing is sent from here (no claim, no sticks, no dead-man, no e-stop, no heartbeat).\n"
           "Play, pause, speed and seek are rig-replay's (its terminal or its window); when it seeks,\n"
           "the console follows at once and the event list says \"replay moved to sim T s\".\n"
           "\n"
           "Keyboard\n"
           "  F1               this help\n"
           "  Esc              close (asks first)\n";
  }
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

void DrawPanels(const FrameView& v, const WindowState& window, float width, float height, DrawnText* drawn) {
  if (drawn != nullptr) {
    // Which world state these figures are of: the log holds it with the same utime and step.
    const crane_msgs::lcmt_world_state* world = v.model.world();
    Note(drawn, "frame", "world_state",
         world == nullptr ? std::string("none")
                          : Format("utime_us %lld step %lld epoch %d boot %lld", static_cast<long long>(world->utime),
                                   static_cast<long long>(world->step), static_cast<int>(world->epoch),
                                   static_cast<long long>(world->boot_id)));
    Note(drawn, "frame", "station",
         (v.model.replay() ? std::string("replay") : v.model.station_id()) + " crane " +
             std::to_string(v.model.own_crane_index()));
    Note(drawn, "frame", "size_px", Format("%.0fx%.0f", width, height));
  }
  const float row = ImGui::GetTextLineHeightWithSpacing() * 1.9f;
  const float top = v.banners.empty() ? 0.0f : row * static_cast<float>(v.banners.size()) + 10.0f;
  const float footer = ImGui::GetTextLineHeightWithSpacing() * 2.0f + 12.0f;
  const float body = std::max(100.0f, height - top - footer);
  // Columns 30 / 40 / 30 %: the motion table needs the room. The right column: load and
  // session, the top view, the events.
  const float left = 0.3f * width, middle = 0.4f * width, right = width - left - middle;
  OwnCranePanel(v, 0, top, left, body, drawn);
  // The motion table is 13 lines high; the partner takes the rest.
  const float motion_h = std::min(body * 0.55f, ImGui::GetTextLineHeightWithSpacing() * 14.5f);
  MotionPanel(v, left, top, middle, motion_h, drawn);
  PartnerPanel(v, left, top + motion_h, middle, body - motion_h, drawn);
  const float load_h = body * 0.45f, plan_h = std::min(body * 0.30f, right);
  LoadAndLinkPanel(v, left + middle, top, right, load_h, drawn);
  TopViewPanel(v, left + middle, top + load_h, right, plan_h, drawn);
  EventsPanel(v, left + middle, top + load_h + plan_h, right, body - load_h - plan_h, drawn);
  Banners(v, width, drawn);
  Footer(window, width, height, footer, drawn);
  if (window.help) HelpOverlay(window, width, height);
  if (window.confirm_close) ConfirmClose(window, width, height);
}

}  // namespace rig::console
