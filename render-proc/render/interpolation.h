// The renderer's view of the dynamic site and the interpolation between world states.
//
// render-proc draws at display rate from 60 Hz world states: it keeps the last two states and
// samples between them (lerp for positions, slerp for orientations, shortest-way lerp for
// angles), so motion is smooth whatever the display rate. Live, it samples one state interval
// behind the newest state (LiveRenderTime); a log replay samples at its playback clock.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::render {

struct CraneView {
  int crane_index = 0;
  std::string name;
  Eigen::Vector3d base_world_m = Eigen::Vector3d::Zero();  // slew axis at ground level
  double heading_rad = 0.0;                                // theta1
  double slew_rad = 0.0;                                   // theta2
  Eigen::Vector3d boom_tip_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d hook_world_m = Eigen::Vector3d::Zero();
  int lmi_state = 0;         // 0 ok, 1 warning, 2 blocking
  int rigging_attached = 0;  // slings tied to the load
};

enum class BodyKind : int { kRopePiece = 0, kHookBlock = 1, kSpreader = 2, kLoad = 3 };

struct BodyView {
  int id = 0;
  BodyKind kind = BodyKind::kRopePiece;
  int crane_index = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();             // world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body to world
};

struct AlarmView {
  int code = 0;  // see lcmt_alarm: 4 = collision
  int crane_index = -1;
  std::string object_a;
  std::string object_b;
};

// One part's clearance (lcmt_clearance): the pair of closest points and how near they are.
struct ClearanceView {
  Eigen::Vector3d on_part_m = Eigen::Vector3d::Zero();      // world
  Eigen::Vector3d on_obstacle_m = Eigen::Vector3d::Zero();  // world
  double distance_m = 0.0;
  int level = 0;              // 0 clear, 1 warning, 2 alarm
  bool within_watch = false;  // false: nothing within distance_m
};

// A snapshot of everything dynamic that render-proc draws. Only finite values get in.
struct RenderState {
  int64_t utime = 0;  // simulation time, microseconds
  std::vector<CraneView> cranes;
  std::vector<BodyView> bodies;
  std::vector<AlarmView> alarms;  // active alarms of the newer state
  std::vector<ClearanceView> clearances;  // of the newer state
  double load_tilt_rad = 0.0;
  bool valid = false;

  const CraneView* FindCrane(int crane_index) const;
};

// Counts of values dropped while converting a message (not finite, or out of range).
struct ConversionStats {
  int64_t dropped_cranes = 0;
  int64_t dropped_bodies = 0;
};

// Copies the renderable part of `message` into *state (reusing its storage). Cranes and bodies
// with a non-finite value are left out and counted; a quaternion is normalised, one of zero
// length is left out.
void ToRenderState(const crane_msgs::lcmt_world_state& message, RenderState* state, ConversionStats* stats);

Eigen::Vector3d Lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t);
// Shortest-arc spherical interpolation of unit quaternions; t = 0 gives a, t = 1 gives b (or
// -b, the same rotation). Falls back to normalised lerp when a and b are within ~0.06 deg.
Eigen::Quaterniond Slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t);
// Interpolates angles the short way round (result not wrapped), rad.
double LerpAngle(double a_rad, double b_rad, double t);

// Interpolates a -> b at fraction t in [0, 1] into *out. Bodies are matched by id, cranes by
// crane_index; whatever exists only in b is taken from b. Alarms and discrete states come from
// b. `out` may not alias a or b.
void InterpolateStates(const RenderState& a, const RenderState& b, double t, RenderState* out);

// Keeps the two newest world states. Not thread safe; owned by the render loop.
class StateInterpolator {
 public:
  // Accepts a state newer than the newest one; returns false (and keeps nothing) for an older
  // or repeated sim time, which happens when physics restarts or packets arrive out of order.
  bool Push(const crane_msgs::lcmt_world_state& message);
  // Forgets everything (a restarted simulation or a looping replay).
  void Reset();

  // Samples at render_utime (clamped to the kept interval) into *out. False if no state yet.
  bool Sample(int64_t render_utime, RenderState* out) const;

  bool has_state() const { return count_ > 0; }
  int64_t latest_utime() const { return latest_.utime; }
  int64_t previous_utime() const { return count_ > 1 ? previous_.utime : latest_.utime; }
  // Time between the two kept states, us; 1/60 s until two are known.
  int64_t state_interval_us() const;
  const ConversionStats& stats() const { return stats_; }

 private:
  RenderState previous_;
  RenderState latest_;
  RenderState scratch_;
  int count_ = 0;
  ConversionStats stats_;
};

// Live sampling time: one state interval behind the newest state, advanced by the wall time
// since that state arrived (scaled by the sim's real-time factor) and clamped so that it never
// passes the newest state. Microseconds of sim time.
int64_t LiveRenderTime(int64_t latest_utime, int64_t state_interval_us, double wall_since_latest_s,
                       double real_time_factor);
// The real-time factor a renderer paces itself by: the session's, or 1 where that is not finite,
// not positive or over 100 (no time scale goes so far).
double UsableRealTimeFactor(double real_time_factor);

// Live frame pacing (render-proc's frame cap, app.cc WaitForNextFrame), sim microseconds.
// The sim time the next frame is due to show: one frame period after the last frame's due time,
// so that a frame that came late (it drew a later state than due) is made up by the next one and
// the frame rate averages the cap; anchored one period after the state just drawn at the start
// (no last due time) and whenever the due time is more than a period off that (a pause, a seek).
int64_t NextFrameDueUtime(std::optional<int64_t> last_due_utime, int64_t drawn_utime, int64_t period_utime);
// Whether the newest state starts the next frame: any state when none was drawn yet
// (!had_drawn), one that goes back (a backtrack, a replay's seek), and a newer one from half a
// state interval before the due time on.
bool StateStartsFrame(bool had_drawn, int64_t drawn_utime, int64_t latest_utime, int64_t due_utime,
                      int64_t state_interval_us);

}  // namespace rig::render
