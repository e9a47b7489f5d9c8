// The instructor station's link to physics-proc: signed actions out on instructor_command, the
// signed world state and physics' reports in. Each action is re-sent every 0.2 s with one
// sequence number (physics acts once) until physics-proc shows it done: by its report on
// instructor_events for faults, snapshots and backtracks, by the world state for the others.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "instructor/actions.h"
#include "transport/publisher.h"
#include "transport/roster.h"
#include "transport/subscriber.h"

namespace rig::instructor {

struct Outcome {
  bool confirmed = false;  // physics-proc showed it done (or refused) in time
  bool publish_failed = false;  // the action could not be sent (LCM)
  bool refused = false;    // physics-proc's report says refused
  std::string report;      // physics-proc's report (faults, snapshots, backtracks)
};

class Link {
 public:
  // Throws std::runtime_error if LCM cannot be opened.
  Link(const transport::SessionIdentity& identity, const std::string& lcm_url);

  // Sends `action` until confirmed or confirm_s has passed.
  Outcome Send(const Action& action, double confirm_s);
  // The same without waiting (the window): Begin sends it, each Tick re-sends it every 0.2 s and
  // looks whether it is done; pending() until it is or confirm_s has passed, then last() says how
  // it went. A Begin while one is pending replaces it.
  void Begin(const Action& action, double confirm_s);
  void Tick();
  bool pending() const { return pending_; }
  const Outcome& last() const { return last_; }
  const Action& last_action() const { return action_; }
  // Handles traffic for up to `ms` milliseconds.
  void Spin(int ms);
  // The latest world state from physics (nullptr before the first).
  const crane_msgs::lcmt_world_state* world() const { return has_world_ ? &world_ : nullptr; }
  int64_t world_count() const { return world_count_; }  // world states received
  const std::string& url() const { return url_; }

  // Every message physics-proc signs on events / instructor_events (instructor == true) and every
  // scene chunk, for the window's timeline and site plan. Set before the first Spin.
  std::function<void(const crane_msgs::lcmt_alarm&, bool instructor)> on_event;
  std::function<void(const crane_msgs::lcmt_scene_description&)> on_scene;

 private:
  static bool Done(const Action& action, const crane_msgs::lcmt_world_state& w);

  transport::SessionIdentity identity_;
  std::string url_;
  lcm::LCM lcm_;
  std::unique_ptr<transport::Publisher> publisher_;
  std::unique_ptr<transport::SafeSubscriber> subscriber_;
  crane_msgs::lcmt_world_state world_;
  bool has_world_ = false;
  int64_t world_count_ = 0;
  std::string tag_;  // "[seq N]" of the action waiting for its report
  std::string report_;
  int8_t report_severity_ = 0;
  bool reported_ = false;
  int64_t last_sequence_ = 0;
  // The action under way (Begin / Tick).
  bool pending_ = false;
  Action action_;
  crane_msgs::lcmt_instructor_command message_;
  int64_t worlds_before_ = 0;
  std::chrono::steady_clock::time_point deadline_, next_publish_;
  Outcome last_;
  bool DonePending() const;
  void Finish(bool publish_failed);
};

}  // namespace rig::instructor
