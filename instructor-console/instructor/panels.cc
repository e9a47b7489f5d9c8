#include "instructor/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "console/crane_figures.h"

namespace rig::instructor {
namespace {

using console::CraneFigures;
using console::Level;

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
const ImVec4 kGreen(0.20f, 0.75f, 0.25f, 1.0f);
const ImVec4 kAmber(0.95f, 0.65f, 0.05f, 1.0f);
const ImVec4 kRed(0.90f, 0.12f, 0.10f, 1.0f);
const ImVec4 kGrey(0.60f, 0.60f, 0.65f, 1.0f);
const ImVec4 kWhite(1.0f, 1.0f, 1.0f, 1.0f);
const ImVec4 kCraneColour[2] = {ImVec4(0.95f, 0.75f, 0.10f, 1.0f), ImVec4(0.30f, 0.70f, 1.00f, 1.0f)};

ImVec4 ColourOf(Level level) {
  switch (level) {
    case Level::kOk: return kGreen;
    case Level::kInfo: return kWhite;
    case Level::kWarning: return kAmber;
    case Level::kDanger: return kRed;
  }
  return kWhite;
}

ImVec4 SeverityColour(int severity) { return severity >= 2 ? kRed : severity == 1 ? kAmber : kWhite; }

bool BeginPanel(const char* title, float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  return ImGui::Begin(title, nullptr, kPanelFlags);
}

// The fault form: the command line's fault names and, per kind, its magnitudes in display units.
struct FaultSpec {
  const char* label;     // shown in the combo
  const char* word;      // instructor-console's fault name
  bool per_crane;
  const char* option[3];  // nullptr: unused
  const char* unit[3];
  float lo[3], hi[3];
};
const FaultSpec kFaults[] = {
    {"wind (gusts: 1-cos, 8 s)", "wind", false, {"--speed", "--direction", "--gust"}, {"m/s", "deg toward", "m/s gust"},
     {0, -360, 0}, {60, 360, 60}},
    {"hoist brake slip", "slip", true, {"--speed", nullptr, nullptr}, {"m/s", "", ""}, {0.001f, 0, 0}, {2, 0, 0}},
    {"slew brake failure", "slew-brake", true, {nullptr, nullptr, nullptr}, {"", "", ""}, {0, 0, 0}, {0, 0, 0}},
    {"LMI sensor (0 = frozen)", "lmi", true, {"--factor", nullptr, nullptr}, {"x reading", "", ""}, {0, 0, 0}, {10, 0, 0}},
    {"link loss", "link", true, {nullptr, nullptr, nullptr}, {"", "", ""}, {0, 0, 0}, {0, 0, 0}},
    {"command latency", "latency", true, {"--latency", nullptr, nullptr}, {"s", "", ""}, {0.001f, 0, 0}, {5, 0, 0}},
    {"stuck control", "stuck", true, {"--stick", "--value", nullptr}, {"0 travel 1 slew 2 luff 3 hoist", "stick -1..1", ""},
     {0, -1, 0}, {3, 1, 0}},
    {"engine stall", "stall", true, {nullptr, nullptr, nullptr}, {"", "", ""}, {0, 0, 0}, {0, 0, 0}},
    {"ground settlement", "settle", true, {"--tilt", "--ramp", nullptr}, {"deg", "s ramp", ""}, {-10, 0, 0}, {10, 3600, 0}},
};
constexpr int kFaultCount = static_cast<int>(sizeof kFaults / sizeof kFaults[0]);

std::string Number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
  return text;
}

void Banner(const SessionView& view, const LinkView& link, float width) {
  BeginPanel("##banner", 0, 0, width, 58);
  const crane_msgs::lcmt_world_state* w = view.world();
  if (w == nullptr) {
    ImGui::TextColored(kAmber, "Waiting for physics-proc's signed world state (instructor %s)...", link.station.c_str());
  } else {
    static const char* const kRun[] = {"running", "PAUSED", "finished", "stopped by the guard"};
    const int run = std::clamp<int>(w->run_state, 0, 3);
    ImGui::Text("Session %s   sim %.1f s   ", w->session_id.c_str(), w->utime * 1e-6);
    ImGui::SameLine();
    ImGui::TextColored(run == 0 ? kGreen : run == 1 ? kAmber : kRed, "%s", kRun[run]);
    ImGui::SameLine();
    const double wind = std::hypot(w->wind_world_m_s[0], w->wind_world_m_s[1]);
    const double toward = std::fmod(std::atan2(w->wind_world_m_s[1], w->wind_world_m_s[0]) * 180.0 / M_PI + 360.0, 360.0);
    ImGui::Text("   epoch %d   pace %.2f sim s / wall s   wind %.1f m/s toward %.0f deg   instructor %s", w->epoch,
                w->real_time_factor, wind, toward, link.station.c_str());
  }
  ImGui::TextColored(kGrey, "%s", view.assessment().empty() ? "assessment: none yet (every 10 s of sim time)"
                                                            : view.assessment().c_str());
  ImGui::End();
}

// World (x, y) -> screen, x right, y up, one scale for both axes.
struct PlanView {
  ImVec2 origin;  // screen position of bounds (x_min, y_max)
  float px_per_m = 1.0f;
  double x0 = 0, y1 = 0;
  ImVec2 operator()(double x, double y) const {
    return ImVec2(origin.x + static_cast<float>((x - x0) * px_per_m), origin.y + static_cast<float>((y1 - y) * px_per_m));
  }
};

void DrawLoad(const SessionView& view, const PlanView& at, ImDrawList* draw) {
  const crane_msgs::lcmt_world_state* w = view.world();
  for (const crane_msgs::lcmt_body_pose& b : w->bodies) {
    if (b.kind != 3) continue;
    // The vessel's axis is its body z; its plan projection shrinks as it stands up.
    const double qw = b.quaternion_wxyz[0], qx = b.quaternion_wxyz[1], qy = b.quaternion_wxyz[2],
                 qz = b.quaternion_wxyz[3];
    const double ax = 2.0 * (qx * qz + qw * qy), ay = 2.0 * (qy * qz - qw * qx);
    const double half = 0.5 * view.plan().load_length_m;
    const float thick = std::max(3.0f, static_cast<float>(view.plan().load_diameter_m * at.px_per_m));
    const ImVec2 a = at(b.position_m[0] + ax * half, b.position_m[1] + ay * half);
    const ImVec2 c = at(b.position_m[0] - ax * half, b.position_m[1] - ay * half);
    draw->AddLine(a, c, IM_COL32(220, 220, 225, 255), thick);
    draw->AddCircleFilled(at(b.position_m[0], b.position_m[1]), 3.0f, IM_COL32(40, 40, 40, 255));
  }
}

void DrawCranes(const SessionView& view, const PlanView& at, ImDrawList* draw) {
  const crane_msgs::lcmt_world_state* w = view.world();
  for (size_t i = 0; i < w->cranes.size() && i < 2; ++i) {
    const crane_msgs::lcmt_crane_state& c = w->cranes[i];
    const ImU32 colour = ImGui::GetColorU32(kCraneColour[i]);
    const ImVec2 base = at(c.base_world_m[0], c.base_world_m[1]);
    if (i < view.plan().boom_length_m.size()) {  // the largest radius the boom can reach
      draw->AddCircle(base, static_cast<float>(view.plan().boom_length_m[i] * at.px_per_m), (colour & 0x00ffffff) | 0x40000000,
                      96, 1.0f);
    }
    draw->AddCircle(base, static_cast<float>(c.working_radius_m * at.px_per_m), colour, 96, 1.5f);
    draw->AddLine(base, at(c.boom_tip_world_m[0], c.boom_tip_world_m[1]), colour, 4.0f);
    draw->AddCircleFilled(base, 6.0f, colour);
    draw->AddCircle(at(c.hook_world_m[0], c.hook_world_m[1]), 5.0f, IM_COL32(255, 255, 255, 255), 12, 2.0f);
    char label[96];
    std::snprintf(label, sizeof label, "%s  R %.1f m", c.name.c_str(), c.working_radius_m);
    draw->AddText(ImVec2(base.x + 8, base.y + 6), colour, label);
  }
}

void DrawStatic(const SitePlan& plan, const PlanView& at, ImDrawList* draw) {
  for (const SitePlan::Member& m : plan.steel) {
    const ImVec2 a = at(m.from_m[0], m.from_m[1]), b = at(m.to_m[0], m.to_m[1]);
    if (m.kind == 0) {
      draw->AddRectFilled(ImVec2(a.x - 2, a.y - 2), ImVec2(a.x + 2, a.y + 2), IM_COL32(150, 160, 175, 255));
    } else {
      draw->AddLine(a, b, IM_COL32(110, 120, 135, 255), 1.0f);
    }
  }
  auto box = [&](const SitePlan::Box& b, ImU32 colour) {
    draw->AddRect(at(b.centre_m[0] - 0.5 * b.size_m[0], b.centre_m[1] + 0.5 * b.size_m[1]),
                  at(b.centre_m[0] + 0.5 * b.size_m[0], b.centre_m[1] - 0.5 * b.size_m[1]), colour, 0.0f, 0, 2.0f);
  };
  box(plan.foundation, IM_COL32(60, 220, 90, 255));  // the target: where the vessel is set down
  for (const SitePlan::Box& s : plan.saddles) box(s, IM_COL32(170, 120, 70, 255));
}

void ScaleBar(const PlanView& at, ImVec2 corner, ImDrawList* draw) {
  const double metres = at.px_per_m * 20.0 < 60.0 ? 50.0 : at.px_per_m * 10.0 < 60.0 ? 20.0 : 10.0;
  const float len = static_cast<float>(metres * at.px_per_m);
  draw->AddLine(corner, ImVec2(corner.x + len, corner.y), IM_COL32(255, 255, 255, 255), 2.0f);
  char text[32];
  std::snprintf(text, sizeof text, "%.0f m   (x right, y up)", metres);
  draw->AddText(ImVec2(corner.x, corner.y - 16), IM_COL32(255, 255, 255, 255), text);
}

void SitePanel(const SessionView& view, float x, float y, float w, float h) {
  BeginPanel("Site overview (top view)", x, y, w, h);
  const SitePlan& plan = view.plan();
  if (!plan.known || view.world() == nullptr) {
    ImGui::TextColored(kAmber, "Waiting for the scene description and the world state...");
    ImGui::End();
    return;
  }
  const ImVec2 p = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const auto& b = plan.bounds_m;
  PlanView at;
  at.px_per_m = static_cast<float>(std::min(avail.x / std::max(1.0, b[2] - b[0]), avail.y / std::max(1.0, b[3] - b[1])));
  at.x0 = b[0];
  at.y1 = b[3];
  at.origin = p;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p, ImVec2(p.x + avail.x, p.y + avail.y), IM_COL32(28, 34, 30, 255));
  DrawStatic(plan, at, draw);
  DrawCranes(view, at, draw);
  DrawLoad(view, at, draw);
  ScaleBar(at, ImVec2(p.x + 10, p.y + avail.y - 10), draw);
  draw->AddText(ImVec2(p.x + 8, p.y + 6), IM_COL32(200, 200, 200, 255),
                "green: foundation (target)  brown: saddles  grey: steel  rings: working / largest radius  white o: hook");
  ImGui::End();
}

void Row(const char* label, const char* format, double a, double b, const ImVec4* ca = nullptr, const ImVec4* cb = nullptr) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  const double v[2] = {a, b};
  const ImVec4* c[2] = {ca, cb};
  for (int k = 0; k < 2; ++k) {
    ImGui::TableSetColumnIndex(k + 1);
    if (c[k] != nullptr) ImGui::TextColored(*c[k], format, v[k]);
    else ImGui::Text(format, v[k]);
  }
}

void TextRow(const char* label, const std::string& a, const std::string& b, ImVec4 ca = kWhite, ImVec4 cb = kWhite) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextColored(ca, "%s", a.c_str());
  ImGui::TableSetColumnIndex(2);
  ImGui::TextColored(cb, "%s", b.c_str());
}

std::string Nearest(const crane_msgs::lcmt_world_state& w, int crane) {
  const console::NearestObstacle n = console::NearestOf(w, crane);
  if (!n.known) return "-";
  if (!n.within_watch) return "none within watch";
  char text[96];
  std::snprintf(text, sizeof text, "%.1f m %s", n.distance_m, n.obstacle.c_str());
  return text;
}

void CraneRows(const CraneFigures& a, const CraneFigures& b, const crane_msgs::lcmt_world_state& w) {
  TextRow("Control", std::string(console::ControlStateName(a.control_state)) + " " + a.owner_station,
          std::string(console::ControlStateName(b.control_state)) + " " + b.owner_station);
  Row("Hook load", "%.2f t", a.hook_load_t, b.hook_load_t);
  Row("Rated here", "%.2f t", a.rated_capacity_t, b.rated_capacity_t);
  const ImVec4 la = ColourOf(a.lmi_level), lb = ColourOf(b.lmi_level);
  Row("Capacity (LMI)", "%.1f %%", a.lmi_rated ? a.capacity_pct : NAN, b.lmi_rated ? b.capacity_pct : NAN, &la, &lb);
  TextRow("Tandem (1.2x) ok", a.tandem_ok ? "yes" : "NO", b.tandem_ok ? "yes" : "NO", a.tandem_ok ? kGreen : kRed,
          b.tandem_ok ? kGreen : kRed);
  TextRow("LMI blocks", a.blocked.empty() ? "-" : a.blocked, b.blocked.empty() ? "-" : b.blocked, kAmber, kAmber);
  Row("Boom angle", "%.2f deg", a.boom_angle_deg, b.boom_angle_deg);
  Row("Working radius", "%.2f m", a.working_radius_m, b.working_radius_m);
  Row("Hoist rope", "%.2f m", a.rope_length_m, b.rope_length_m);
  Row("Hoist speed (+ up)", "%+.3f m/s", a.hoist_rate_m_s, b.hoist_rate_m_s);
  const ImVec4 ca = a.cable_angle_deg > 2.0 ? kAmber : kWhite, cb = b.cable_angle_deg > 2.0 ? kAmber : kWhite;
  Row("Cable from vertical", "%.2f deg", a.cable_angle_deg, b.cable_angle_deg, &ca, &cb);
  Row("Slew", "%.2f deg", a.slew_deg, b.slew_deg);
  Row("Travel", "%.2f m", a.travel_m, b.travel_m);
  Row("Slings tied", "%.0f", a.rigging_attached, b.rigging_attached);
  TextRow("Nearest obstacle", Nearest(w, a.crane_index), Nearest(w, b.crane_index));
}

void CranesPanel(const SessionView& view, float x, float y, float w, float h) {
  BeginPanel("Erection figures", x, y, w, h);
  const crane_msgs::lcmt_world_state* world = view.world();
  if (world == nullptr || world->cranes.size() < 2) {
    ImGui::TextColored(kAmber, "Waiting for both cranes' state...");
    ImGui::End();
    return;
  }
  const CraneFigures a = console::FiguresOf(world->cranes[0]), b = console::FiguresOf(world->cranes[1]);
  if (ImGui::BeginTable("cranes", 3, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("Figure");
    ImGui::TableSetupColumn(a.name.c_str());
    ImGui::TableSetupColumn(b.name.c_str());
    ImGui::TableHeadersRow();
    CraneRows(a, b, *world);
    ImGui::EndTable();
  }
  const console::LoadFigures load = console::LoadFiguresOf(*world);
  ImGui::Text("Load: tilt from horizontal %.1f deg   lowest point %.2f m above ground   speed %.2f m/s   on supports %.0f %%",
              load.tilt_deg, load.clearance_m, load.speed_m_s, load.supported_pct);
  const double total = a.hook_load_t + b.hook_load_t;
  if (total > 0.1) ImGui::Text("Share of the hook loads: %s %.0f %%, %s %.0f %%", a.name.c_str(), 100.0 * a.hook_load_t / total,
                               b.name.c_str(), 100.0 * b.hook_load_t / total);
  ImGui::End();
}

void TiltPanel(const SessionView& view, float x, float y, float w, float h) {
  BeginPanel("Load tilt from horizontal (deg) over sim time", x, y, w, h);
  const auto& samples = view.tilt_history();
  std::vector<float> tilt(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) tilt[i] = samples[i][1];
  char overlay[96] = "no samples yet";
  if (!samples.empty()) {
    std::snprintf(overlay, sizeof overlay, "%.0f .. %.0f s: now %.1f deg (0 lying, 90 upright)",
                  static_cast<double>(samples.front()[0]), static_cast<double>(samples.back()[0]),
                  static_cast<double>(samples.back()[1]));
  }
  ImGui::PlotLines("##tilt", tilt.data(), static_cast<int>(tilt.size()), 0, overlay, 0.0f, 90.0f,
                   ImVec2(ImGui::GetContentRegionAvail().x, ImGui::GetContentRegionAvail().y));
  ImGui::End();
}

std::vector<std::string> SessionControls(const SessionView& view, ControlsState* form) {
  std::vector<std::string> words;
  const crane_msgs::lcmt_world_state* w = view.world();
  const bool paused = w != nullptr && w->run_state == 1;
  if (ImGui::Button(paused ? "Resume" : "Pause", ImVec2(90, 0))) words = {paused ? "resume" : "pause"};
  ImGui::SameLine();
  ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.65f, 0.10f, 0.08f, 1.0f));
  if (ImGui::Button("E-STOP ALL", ImVec2(110, 0))) words = {"estop"};
  ImGui::PopStyleColor();
  ImGui::SameLine();
  if (ImGui::Button("Reset e-stops")) words = {"reset"};
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  ImGui::SliderFloat("##scale", &form->time_scale, 0.1f, 10.0f, "%.2fx", ImGuiSliderFlags_Logarithmic);
  ImGui::SameLine();
  if (ImGui::Button("Set time scale")) words = {"time-scale", Number(form->time_scale)};
  ImGui::SetNextItemWidth(160);
  ImGui::InputTextWithHint("##label", "snapshot label", form->snapshot_label, sizeof form->snapshot_label);
  ImGui::SameLine();
  if (ImGui::Button("Snapshot")) {
    words = {"snapshot"};
    if (form->snapshot_label[0] != '\0') words.insert(words.end(), {"--label", form->snapshot_label});
  }
  ImGui::SameLine();
  std::string current = form->backtrack_choice == 0 ? "session start" : "latest";
  for (const SnapshotEntry& s : view.snapshots()) {
    if (s.number == form->backtrack_choice) current = std::to_string(s.number);
  }
  ImGui::SetNextItemWidth(220);
  if (ImGui::BeginCombo("##backtrack", current.c_str())) {
    if (ImGui::Selectable("latest", form->backtrack_choice < 0)) form->backtrack_choice = -1;
    if (ImGui::Selectable("session start (restart)", form->backtrack_choice == 0)) form->backtrack_choice = 0;
    for (const SnapshotEntry& s : view.snapshots()) {
      char item[96];
      std::snprintf(item, sizeof item, "%d at %.1f s %s", s.number, s.sim_s, s.automatic ? "(auto)" : s.label.c_str());
      ImGui::PushID(s.number);  // a label is the instructor's text: it must not make the IDs
      if (ImGui::Selectable(item, s.number == form->backtrack_choice)) form->backtrack_choice = s.number;
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("Backtrack")) {
    words = {"backtrack", form->backtrack_choice < 0    ? "last"
                          : form->backtrack_choice == 0 ? "start"
                                                         : std::to_string(form->backtrack_choice)};
  }
  return words;
}

std::vector<std::string> FaultControls(const SessionView& view, ControlsState* form) {
  std::vector<std::string> words;
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("fault", kFaults[form->fault_kind].label)) {
    for (int k = 0; k < kFaultCount; ++k) {
      if (ImGui::Selectable(kFaults[k].label, k == form->fault_kind)) form->fault_kind = k;
    }
    ImGui::EndCombo();
  }
  const FaultSpec& spec = kFaults[form->fault_kind];
  if (spec.per_crane) {
    ImGui::SameLine();
    ImGui::RadioButton("main", &form->fault_crane, 0);
    ImGui::SameLine();
    ImGui::RadioButton("tail", &form->fault_crane, 1);
  }
  float* values = form->values[form->fault_kind];
  for (int k = 0; k < 3; ++k) {
    if (spec.option[k] == nullptr) continue;
    ImGui::PushID(k);
    ImGui::SetNextItemWidth(90);
    ImGui::InputFloat(spec.unit[k], &values[k], 0.0f, 0.0f, "%.3g");
    values[k] = std::clamp(values[k], spec.lo[k], spec.hi[k]);
    ImGui::PopID();
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputFloat("s from now", &form->in_s, 0.0f, 0.0f, "%.1f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputFloat("s long (0 = until off)", &form->duration_s, 0.0f, 0.0f, "%.1f");
  form->in_s = std::clamp(form->in_s, 0.0f, 86400.0f);
  form->duration_s = std::clamp(form->duration_s, 0.0f, 86400.0f);
  ImGui::SameLine();
  if (ImGui::Button("Inject fault")) words = FaultWords(*form);
  ImGui::SameLine();
  if (ImGui::Button("Fault off")) {
    words = {"fault-off", spec.word};
    if (spec.per_crane) words.insert(words.end(), {"--crane", form->fault_crane == 0 ? "main" : "tail"});
  }
  const std::string& status = view.fault_status();
  const bool any = !status.empty() && status.find("none acting") == std::string::npos;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(any ? kAmber : kGrey, "%s", status.empty() ? "faults: no status from physics yet" : status.c_str());
  ImGui::PopTextWrapPos();
  return words;
}

std::vector<std::string> ControlsPanel(const SessionView& view, const LinkView& link, ControlsState* form, float x,
                                       float y, float w, float h) {
  BeginPanel("Instructor controls", x, y, w, h);
  // One action at a time: the next waits for physics' confirmation of this one (a second would
  // replace it before it is confirmed, and a reset could be "confirmed" by a state before the e-stop).
  ImGui::BeginDisabled(link.sending);
  std::vector<std::string> words = SessionControls(view, form);
  ImGui::Separator();
  std::vector<std::string> fault = FaultControls(view, form);
  if (!fault.empty()) words = fault;
  ImGui::EndDisabled();
  ImGui::Separator();
  ImGui::TextColored(link.sending ? kAmber : kGrey, "%s", link.sending ? "sending... waiting for physics-proc"
                                                                      : (link.last.empty() ? "no action yet" : link.last.c_str()));
  ImGui::End();
  return words;
}

void TimelinePanel(const SessionView& view, ControlsState* form, float x, float y, float w, float h) {
  BeginPanel("Event timeline (sim s)", x, y, w, h);
  ImGui::Checkbox("instructor reports", &form->timeline_instructor);
  ImGui::BeginChild("##events");
  for (const TimelineEntry& e : view.timeline()) {
    if (e.instructor && !form->timeline_instructor) continue;
    ImGui::TextColored(SeverityColour(e.severity), "%7.1f %s %s", e.sim_s, e.instructor ? "[I]" : "   ", e.text.c_str());
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 20.0f) ImGui::SetScrollHereY(1.0f);  // follow the newest
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace

std::vector<std::string> FaultWords(const ControlsState& form) {
  const FaultSpec& spec = kFaults[std::clamp(form.fault_kind, 0, kFaultCount - 1)];
  std::vector<std::string> words = {"fault", spec.word};
  if (spec.per_crane) words.insert(words.end(), {"--crane", form.fault_crane == 0 ? "main" : "tail"});
  const float* values = form.values[std::clamp(form.fault_kind, 0, kFaultCount - 1)];
  for (int k = 0; k < 3; ++k) {
    if (spec.option[k] == nullptr) continue;
    const std::string option = spec.option[k];
    if (option == "--factor" && values[k] == 0.0f) continue;  // no factor: the reading freezes
    if (option == "--stick") {
      static const char* const kSticks[] = {"travel", "slew", "luff", "hoist"};
      words.insert(words.end(), {option, kSticks[std::clamp(static_cast<int>(values[k]), 0, 3)]});
      continue;
    }
    words.insert(words.end(), {option, Number(values[k])});
  }
  if (std::string(spec.word) == "wind" && values[2] > 0.0f) words.insert(words.end(), {"--gust-length", "8"});
  words.insert(words.end(), {"--in", Number(form.in_s), "--duration", Number(form.duration_s)});
  return words;
}

std::vector<std::string> DrawInstructorPanels(const SessionView& view, const LinkView& link, ControlsState* form,
                                              float width, float height) {
  const float top = 58, left_w = std::floor(width * 0.42f), right_w = width - left_w;
  const float upper_h = std::floor((height - top) * 0.60f), lower_h = height - top - upper_h;
  // The tilt plot where there is room for it beside the figures (a small tile drops it).
  const float tilt_h = upper_h >= 360.0f ? 120.0f : 0.0f;
  Banner(view, link, width);
  SitePanel(view, 0, top, left_w, upper_h);
  CranesPanel(view, left_w, top, right_w, upper_h - tilt_h);
  if (tilt_h > 0.0f) TiltPanel(view, left_w, top + upper_h - tilt_h, right_w, tilt_h);
  std::vector<std::string> words = ControlsPanel(view, link, form, 0, top + upper_h, left_w + 120, lower_h);
  TimelinePanel(view, form, left_w + 120, top + upper_h, right_w - 120, lower_h);
  return words;
}

}  // namespace rig::instructor
