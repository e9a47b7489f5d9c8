// What the heads-up overlay says, computed from the latest world_state alone (no ImGui, no GL):
// the station and camera, sim time, each shown crane's hook load and LMI reading, the active
// alarms, the nearest obstacle and a banner while the session is not running. hud_overlay.h
// draws it. The world state carries no wind, so the HUD shows none.
// Plain values, rebuilt every frame (allocation is fine there). Never trusts the message: a
// non-finite number reads "--", long texts are cut.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_world_state.hpp"
#include "render/camera.h"

namespace rig::render {

// Standard gravity: tonnes shown are masses at standard g (as operator-console shows them).
inline constexpr double kHudGravity_m_s2 = 9.80665;
// At most this many alarm lines; more alarms end in one "+N more alarms" line.
inline constexpr int kHudMaxAlarmLines = 5;

enum class HudTone { kNormal = 0, kInfo, kWarning, kCritical };

struct HudLine {
  std::string text;
  HudTone tone = HudTone::kNormal;
};

// One crane's figures, as numbers (for tests) and as its line.
struct HudCrane {
  int crane_index = -1;
  double hook_load_t = 0.0;   // hook_load_n / g / 1000
  double capacity_pct = 0.0;  // the LMI's reading (filtered), % of rated capacity
  std::string lmi;            // "ok", "warning", "blocking", "off chart"
  HudLine line;
};

struct HudLines {
  std::string title;             // "station-a - main crane - cab view"
  HudLine sim_time;              // "sim time 12.34 s"
  std::vector<HudCrane> cranes;  // the own crane, or every crane for the orbit / free camera
  std::vector<HudLine> alarms;   // most severe first, at most kHudMaxAlarmLines (+1 "more")
  HudLine nearest;               // "nearest: steel/12 (column) 3.2 m from main/hook"
  double nearest_m = -1.0;       // its distance, m; < 0 when no part reports anything near
  std::string banner;            // "PAUSED by the instructor", "FINISHED", "STOPPED"; empty: running
  HudLine wind;                  // "wind 8.5 m/s toward 270 deg" or "wind calm"
  double wind_speed_m_s = 0.0;   // horizontal
  double wind_toward_rad = 0.0;  // where it blows to, world heading from +x, CCW
  // Where the wind blows to on the screen, set by the renderer from its camera: 0 = away from the
  // viewer (up the screen), + = to the left. NaN: not drawn (no camera).
  double wind_on_screen_rad = std::nan("");
};

// The crane a camera belongs to: 0 for cab-main / hook-main, 1 for cab-tail / hook-tail, -1
// (all cranes) for orbit and free.
int CameraCraneIndex(CameraMode camera);

// The banner for a world_state run_state (0 running: empty).
std::string HudBanner(int run_state);

// The HUD for crane `crane_index` (-1: every crane, nearest obstacle over every part, the load
// included) seen by `camera` at `station` (empty: not named).
HudLines HudOf(const crane_msgs::lcmt_world_state& world, int crane_index, const std::string& station,
               CameraMode camera);

}  // namespace rig::render
