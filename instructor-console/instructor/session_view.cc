#include "instructor/session_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "crane/plan_repeats.h"

namespace rig::instructor {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// The text after physics' "[seq N] " tag.
std::string Untagged(const std::string& text) {
  if (text.rfind("[seq ", 0) != 0) return text;
  const size_t end = text.find("] ");
  return end == std::string::npos ? text : text.substr(end + 2);
}

// physics' report of a snapshot the clock took ends ", automatic" (an instructor's label could
// contain the words, but comes after ", by ID: ").
bool Automatic(const std::string& text) {
  const std::string tail = ", automatic";
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

void Grow(std::array<double, 4>* b, double x, double y, double margin) {
  (*b)[0] = std::min((*b)[0], x - margin);
  (*b)[1] = std::min((*b)[1], y - margin);
  (*b)[2] = std::max((*b)[2], x + margin);
  (*b)[3] = std::max((*b)[3], y + margin);
}

}  // namespace

void SessionView::OnWorld(const crane_msgs::lcmt_world_state& w) {
  const bool backtracked = has_world_ && w.epoch != world_.epoch;
  world_ = w;
  has_world_ = true;
  const float t = static_cast<float>(w.utime * 1e-6);
  if (backtracked) {
    tilt_.erase(std::remove_if(tilt_.begin(), tilt_.end(), [t](const std::array<float, 2>& s) { return s[0] > t; }),
                tilt_.end());
  }
  if (!tilt_.empty() && t < tilt_.back()[0] + 0.5f) return;
  if (tilt_.size() >= kTiltMax) tilt_.erase(tilt_.begin(), tilt_.begin() + kTiltMax / 4);
  tilt_.push_back({t, static_cast<float>(w.load_tilt_rad * kRadToDeg)});
}

void SessionView::OnScene(const crane_msgs::lcmt_scene_description& d) {
  if (!plan_.known || d.scene_hash != plan_.scene_hash) {
    plan_ = SitePlan{};
    chunks_.clear();
    plan_.known = true;
    plan_.scene_hash = d.scene_hash;
    plan_.foundation.centre_m[0] = d.foundation_world_m[0];
    plan_.foundation.centre_m[1] = d.foundation_world_m[1];
    plan_.foundation.size_m[0] = d.foundation_size_m[0];
    plan_.foundation.size_m[1] = d.foundation_size_m[1];
    for (int s = 0; s < d.num_saddles; ++s) {
      SitePlan::Box b;
      for (int k = 0; k < 2; ++k) {
        b.centre_m[k] = d.saddle_center_world_m[s][k];
        b.size_m[k] = d.saddle_size_m[s][k];
      }
      plan_.saddles.push_back(b);
    }
    plan_.load_length_m = d.load_length_m;
    plan_.load_diameter_m = d.load_diameter_m;
    const double fx = d.foundation_world_m[0], fy = d.foundation_world_m[1];
    plan_.bounds_m = {fx, fy, fx, fy};
    for (const crane_msgs::lcmt_crane_geometry& c : d.cranes) {
      plan_.crane_names.push_back(c.name);
      plan_.boom_length_m.push_back(c.boom_length_m);
      Grow(&plan_.bounds_m, c.base_world_m[0], c.base_world_m[1], 0.6 * c.boom_length_m);
    }
    Grow(&plan_.bounds_m, fx, fy, 0.5 * d.load_length_m + 5.0);
  }
  if (chunks_.count(d.chunk_index) != 0) return;
  std::vector<SitePlan::Member>& members = chunks_[d.chunk_index];
  for (const crane_msgs::lcmt_steel_element& e : d.elements) {
    members.push_back({{e.start_m[0], e.start_m[1]}, {e.end_m[0], e.end_m[1]}, e.kind});
  }
  plan_.steel.insert(plan_.steel.end(), members.begin(), members.end());
  crane::DropPlanRepeats(&plan_.steel);  // one line per plan segment, not one per storey
  for (const SitePlan::Member& m : members) {
    Grow(&plan_.bounds_m, m.from_m[0], m.from_m[1], 2.0);
    Grow(&plan_.bounds_m, m.to_m[0], m.to_m[1], 2.0);
  }
}

void SessionView::OnEvent(const crane_msgs::lcmt_alarm& a, bool instructor) {
  const std::string text = Untagged(a.text);
  if (instructor && text.rfind("faults:", 0) == 0) {
    fault_status_ = text;
    return;
  }
  if (text.rfind("assessment at sim", 0) == 0) {
    assessment_ = text;
    if (!instructor) AddTimeline(a, instructor);  // the final one is an event for everybody
    return;
  }
  if (instructor) AddSnapshot(text);
  if (instructor && Automatic(text)) return;  // the clock's snapshots
  AddTimeline(a, instructor);
}

void SessionView::AddTimeline(const crane_msgs::lcmt_alarm& a, bool instructor) {
  // The same event comes on events and in world states' alarms; on events it comes once, and
  // physics re-sends an instructor report only for a repeated request (same text, same time).
  TimelineEntry e{a.utime * 1e-6, a.severity, a.code, instructor, Untagged(a.text)};
  if (!timeline_.empty() && timeline_.back().text == e.text && timeline_.back().sim_s == e.sim_s) return;
  if (timeline_.size() >= kTimelineMax) timeline_.pop_front();
  timeline_.push_back(e);
}

void SessionView::AddSnapshot(const std::string& text) {
  int number = 0, epoch = 0;
  double at_s = 0.0;
  if (std::sscanf(text.c_str(), "snapshot %d kept at sim %lf", &number, &at_s) == 2) {
    SnapshotEntry s{number, at_s, Automatic(text), ""};
    const size_t colon = text.find(": ", text.find(", by "));
    if (!s.automatic && colon != std::string::npos) s.label = text.substr(colon + 2);
    snapshots_.erase(std::remove_if(snapshots_.begin(), snapshots_.end(),
                                    [number](const SnapshotEntry& e) { return e.number == number; }),
                     snapshots_.end());
    snapshots_.push_back(s);
    std::sort(snapshots_.begin(), snapshots_.end(),
              [](const SnapshotEntry& a, const SnapshotEntry& b) { return a.number < b.number; });
    return;
  }
  // A backtrack drops the snapshots kept after the one restored (the timeline they were on is gone).
  if (std::sscanf(text.c_str(), "session backtracked to snapshot %d (sim %lf s) by %*s epoch %d", &number, &at_s,
                  &epoch) >= 2) {
    snapshots_.erase(std::remove_if(snapshots_.begin(), snapshots_.end(),
                                    [at_s](const SnapshotEntry& e) { return e.sim_s > at_s + 1e-9; }),
                     snapshots_.end());
  }
}

}  // namespace rig::instructor
