// What the instructor's window shows, gathered from physics-proc's signed messages alone (no
// ImGui, no SDL, so it is unit-tested): the latest world state, the site plan from the scene
// description, the event timeline (trainee events and instructor events), the snapshots physics
// kept, physics' fault status line and the live assessment line, and the load's tilt over time.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::instructor {

// The static site seen from above, world frame, metres.
struct SitePlan {
  struct Box {
    double centre_m[2] = {0, 0};
    double size_m[2] = {0, 0};
  };
  struct Member {
    float from_m[2], to_m[2];  // plan projection of the member axis (a column is a point)
    int8_t kind;               // 0 column, 1 beam, 2 brace
  };
  bool known = false;  // a scene description has arrived
  int64_t scene_hash = 0;
  Box foundation;
  std::vector<Box> saddles;
  std::vector<Member> steel;           // every chunk received so far, each plan line once (DropPlanRepeats)
  std::vector<std::string> crane_names;
  std::vector<double> boom_length_m;   // per crane: the largest working radius possible
  double load_length_m = 0.0, load_diameter_m = 0.0;
  // The plan's bounds over the static site, metres: x_min, y_min, x_max, y_max.
  std::array<double, 4> bounds_m{{0, 0, 0, 0}};
};

struct TimelineEntry {
  double sim_s = 0.0;
  int severity = 0;         // 0 info, 1 warning, 2 critical
  int code = 0;             // lcmt_alarm.code
  bool instructor = false;  // from instructor_events (what the trainees do not see)
  std::string text;
};

struct SnapshotEntry {
  int number = 0;
  double sim_s = 0.0;
  bool automatic = false;
  std::string label;
};

class SessionView {
 public:
  static constexpr size_t kTimelineMax = 400;
  static constexpr size_t kTiltMax = 4000;  // samples, 2 per sim second: over half an hour

  void OnWorld(const crane_msgs::lcmt_world_state& world);
  void OnScene(const crane_msgs::lcmt_scene_description& chunk);
  void OnEvent(const crane_msgs::lcmt_alarm& event, bool instructor);

  const crane_msgs::lcmt_world_state* world() const { return has_world_ ? &world_ : nullptr; }
  const SitePlan& plan() const { return plan_; }
  const std::deque<TimelineEntry>& timeline() const { return timeline_; }  // oldest first
  const std::vector<SnapshotEntry>& snapshots() const { return snapshots_; }  // by number
  // physics-proc's latest "faults: ..." line (what acts and what waits); empty before the first.
  const std::string& fault_status() const { return fault_status_; }
  // The latest "assessment at sim ..." line (live, then final); empty before the first.
  const std::string& assessment() const { return assessment_; }
  // (sim s, tilt from horizontal deg), at most 2 samples per sim second; a backtrack drops the
  // samples after the restored time.
  const std::vector<std::array<float, 2>>& tilt_history() const { return tilt_; }

 private:
  void AddSnapshot(const std::string& text);
  void AddTimeline(const crane_msgs::lcmt_alarm& event, bool instructor);

  crane_msgs::lcmt_world_state world_;
  bool has_world_ = false;
  SitePlan plan_;
  std::map<int32_t, std::vector<SitePlan::Member>> chunks_;  // by chunk index
  std::deque<TimelineEntry> timeline_;
  std::vector<SnapshotEntry> snapshots_;
  std::string fault_status_, assessment_;
  std::vector<std::array<float, 2>> tilt_;
};

}  // namespace rig::instructor
