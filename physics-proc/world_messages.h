// The physics library's state as LCM messages: exactly what physics-proc publishes.
#pragma once

#include <string>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_clearance.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "physics/simulation.h"

namespace rig::physics_proc {

// Control status of one crane as the link layer sees it (lcmt_crane_state.control_state).
struct CraneLinkStatus {
  int8_t control_state = 4;    // physics_proc::ControlState: 0 running ... 4 free, 5 dead-man released
  int8_t interlock_mask = 0;   // zero-position interlock, bit per axis
  std::string owner_station;   // empty if nobody owns the crane
  std::string e_stop_station;  // who latched the e-stop, empty if none
};

// Who publishes a world state: the session and this run of physics-proc.
struct WorldIdentity {
  std::string session_id;
  int64_t boot_id = 0;  // random per start of physics-proc
  int32_t epoch = 0;    // +1 at every backtrack
};

// Every body's pose as world_state carries it (float), into *out (resized, reused).
void FillBodies(const physics::Simulation& sim, std::vector<crane_msgs::lcmt_body_pose>* out);

// World state at the simulation's current time. `alarms` are the active ones (at most 16 used).
crane_msgs::lcmt_world_state MakeWorldState(const physics::Simulation& sim, double real_time_factor,
                                            int8_t run_state, const std::vector<CraneLinkStatus>& links,
                                            const std::vector<crane_msgs::lcmt_alarm>& alarms,
                                            const WorldIdentity& identity = WorldIdentity());

// The static site in chunks of at most `elements_per_chunk` steel members (every chunk also
// carries the cranes, load, saddles and foundation). At least one chunk even with no steel.
std::vector<crane_msgs::lcmt_scene_description> MakeSceneDescription(const physics::Scenario& scenario,
                                                                     int elements_per_chunk = 1500);

// A collision event as an alarm (code 4).
// Part `part` of the monitor's last measurement as a message.
crane_msgs::lcmt_clearance MakeClearance(const physics::ClearanceMonitor& monitor, size_t part);

crane_msgs::lcmt_alarm MakeCollisionAlarm(const physics::CollisionEvent& event,
                                          const std::vector<std::string>& crane_names);

// Any other alarm.
crane_msgs::lcmt_alarm MakeAlarm(double time_s, int8_t code, int8_t severity, int8_t crane_index,
                                 const std::string& text, float value = 0.0f);

// Alarm codes of lcmt_alarm.
enum AlarmCode : int8_t {
  kAlarmLmiWarning = 1,
  kAlarmLmiBlock = 2,
  kAlarmTandem = 3,
  kAlarmCollision = 4,
  kAlarmLinkLost = 5,
  kAlarmEStop = 6,
  kAlarmGuard = 7,
  kAlarmRigging = 8,
  kAlarmControl = 9,  // claims, releases, arming, e-stop resets
  kAlarmSession = 10,  // the session itself: physics started, recording failed, paused
  kAlarmClearance = 11,  // a part within the warning or alarm distance of steel or the other crane
  kAlarmInstructor = 12,  // an instructor action taken or refused (instructor_events channel only)
};

}  // namespace rig::physics_proc
