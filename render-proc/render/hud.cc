#include "render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace rig::render {
namespace {

constexpr size_t kMaxTextChars = 80;  // a wire string longer than this is cut with "..."

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

// A number with `decimals` decimals, or "--" when it is not finite.
std::string Number(double value, int decimals) {
  return std::isfinite(value) ? Format("%.*f", decimals, value) : std::string("--");
}

std::string Cut(const std::string& text) {
  return text.size() <= kMaxTextChars ? text : text.substr(0, kMaxTextChars - 3) + "...";
}

const char* LmiWords(const crane_msgs::lcmt_crane_state& c) {
  if (!c.lmi_rated) return "off chart";
  switch (c.lmi_state) {
    case 0:
      return "ok";
    case 1:
      return "warning";
    case 2:
      return "blocking";
  }
  return "?";
}

HudTone LmiTone(const crane_msgs::lcmt_crane_state& c) {
  if (!c.lmi_rated || c.lmi_state >= 2) return HudTone::kCritical;
  return c.lmi_state == 1 ? HudTone::kWarning : HudTone::kNormal;
}

std::string CraneName(const crane_msgs::lcmt_world_state& world, int crane_index) {
  for (const auto& c : world.cranes) {
    if (c.crane_index == crane_index && !c.name.empty()) return Cut(c.name);
  }
  return crane_index == 0 ? "main" : crane_index == 1 ? "tail" : "crane " + std::to_string(crane_index);
}

const char* CameraWords(CameraMode camera) {
  switch (camera) {
    case CameraMode::kOrbit:
      return "orbit view";
    case CameraMode::kCabMain:
    case CameraMode::kCabTail:
      return "cab view";
    case CameraMode::kHookMain:
    case CameraMode::kHookTail:
      return "hook view";
    case CameraMode::kFree:
      return "free camera";
    case CameraMode::kSetDown:
      return "set-down view";
  }
  return "?";
}

std::string Title(const crane_msgs::lcmt_world_state& world, int crane_index, const std::string& station,
                  CameraMode camera) {
  std::string title = station.empty() ? std::string() : Cut(station) + " - ";
  if (crane_index >= 0) title += CraneName(world, crane_index) + " crane - ";
  return title + CameraWords(camera);
}

HudCrane CraneOf(const crane_msgs::lcmt_crane_state& c) {
  HudCrane out;
  out.crane_index = c.crane_index;
  out.hook_load_t = c.hook_load_n / kHudGravity_m_s2 / 1000.0;
  out.capacity_pct = c.capacity_pct;
  out.lmi = LmiWords(c);
  // Off the chart the LMI reads 1e6 %: no percentage to show.
  const std::string pct = c.lmi_rated ? Number(c.capacity_pct, 0) + " % of rated" : std::string("-- % (not rated)");
  out.line.text = Format("%s: hook load %s t, %s, LMI %s", Cut(c.name).c_str(), Number(out.hook_load_t, 1).c_str(),
                         pct.c_str(), out.lmi.c_str());
  out.line.tone = LmiTone(c);
  return out;
}

HudTone SeverityTone(int severity) {
  return severity >= 2 ? HudTone::kCritical : severity == 1 ? HudTone::kWarning : HudTone::kInfo;
}

std::vector<HudLine> AlarmLines(const crane_msgs::lcmt_world_state& world) {
  std::vector<const crane_msgs::lcmt_alarm*> sorted;
  for (const auto& a : world.alarms) sorted.push_back(&a);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto* a, const auto* b) { return a->severity > b->severity; });
  std::vector<HudLine> lines;
  const int total = static_cast<int>(sorted.size());
  // With more than the limit, the last line says how many are not shown.
  const int shown = total <= kHudMaxAlarmLines ? total : kHudMaxAlarmLines - 1;
  for (int i = 0; i < shown; ++i) {
    const crane_msgs::lcmt_alarm& a = *sorted[i];
    const std::string text = a.text.empty() ? "alarm code " + std::to_string(a.code) + " " + a.object_a : a.text;
    lines.push_back({Cut(text), SeverityTone(a.severity)});
  }
  if (shown < total) {
    lines.push_back({Format("+%d more alarms", total - shown), SeverityTone(sorted[shown]->severity)});
  }
  return lines;
}

// The smallest distance among the clearances of `crane_index`'s parts (-1: every part).
void Nearest(const crane_msgs::lcmt_world_state& world, int crane_index, HudLines* hud) {
  const crane_msgs::lcmt_clearance* best = nullptr;
  for (const auto& c : world.clearances) {
    if (crane_index >= 0 && c.crane_index != crane_index) continue;
    if (!std::isfinite(c.distance_m)) continue;
    if (best == nullptr || c.distance_m < best->distance_m) best = &c;
  }
  if (best == nullptr) {
    hud->nearest = {"nearest obstacle: none reported", HudTone::kInfo};
    return;
  }
  hud->nearest_m = best->distance_m;
  if (best->nearest_kind == 0 || best->nearest.empty()) {
    hud->nearest = {"nearest obstacle: none within " + Number(best->distance_m, 1) + " m", HudTone::kNormal};
    return;
  }
  hud->nearest.text = Format("nearest: %s %s m from %s", Cut(best->nearest).c_str(),
                             Number(best->distance_m, 1).c_str(), Cut(best->part).c_str());
  hud->nearest.tone = best->level >= 2 ? HudTone::kCritical : best->level == 1 ? HudTone::kWarning : HudTone::kNormal;
}

}  // namespace

int CameraCraneIndex(CameraMode camera) {
  switch (camera) {
    case CameraMode::kCabMain:
    case CameraMode::kHookMain:
      return 0;
    case CameraMode::kCabTail:
    case CameraMode::kHookTail:
      return 1;
    case CameraMode::kOrbit:
    case CameraMode::kFree:
    case CameraMode::kSetDown:
      return -1;
  }
  return -1;
}

std::string HudBanner(int run_state) {
  switch (run_state) {
    case 0:
      return "";
    case 1:
      return "PAUSED by the instructor";
    case 2:
      return "FINISHED";
    case 3:
      return "STOPPED";
  }
  return "run state " + std::to_string(run_state);
}

HudLines HudOf(const crane_msgs::lcmt_world_state& world, int crane_index, const std::string& station,
               CameraMode camera) {
  HudLines hud;
  hud.title = Title(world, crane_index, station, camera);
  hud.sim_time.text = "sim time " + Number(static_cast<double>(world.utime) * 1e-6, 2) + " s";
  for (const auto& c : world.cranes) {
    if (crane_index < 0 || c.crane_index == crane_index) hud.cranes.push_back(CraneOf(c));
  }
  if (hud.cranes.empty() && crane_index >= 0) {
    HudCrane missing;
    missing.crane_index = crane_index;
    missing.line = {CraneName(world, crane_index) + ": not in the world state", HudTone::kWarning};
    hud.cranes.push_back(missing);
  }
  hud.alarms = AlarmLines(world);
  Nearest(world, crane_index, &hud);
  hud.wind_speed_m_s = std::hypot(world.wind_world_m_s[0], world.wind_world_m_s[1]);
  hud.wind_toward_rad = std::atan2(world.wind_world_m_s[1], world.wind_world_m_s[0]);
  if (!(hud.wind_speed_m_s >= 0.05)) {
    hud.wind = {"wind calm", HudTone::kInfo};
  } else {
    const double deg = std::fmod(hud.wind_toward_rad * 180.0 / M_PI + 360.0, 360.0);
    hud.wind = {"wind " + Number(hud.wind_speed_m_s, 1) + " m/s toward " + Number(deg, 0) + " deg",
                hud.wind_speed_m_s >= 10.0 ? HudTone::kWarning : HudTone::kNormal};
  }
  hud.banner = HudBanner(world.run_state);
  return hud;
}

}  // namespace rig::render
