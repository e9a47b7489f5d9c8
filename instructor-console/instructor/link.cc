#include "instructor/link.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "crane_msgs/lcmt_alarm.hpp"
#include "transport/channels.h"

namespace rig::instructor {
namespace {

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Link::Link(const transport::SessionIdentity& identity, const std::string& lcm_url)
    : identity_(identity),
      url_(transport::ResolveLcmUrl(lcm_url.empty() ? identity.roster->lcm_url : lcm_url)),
      lcm_(url_) {
  if (!lcm_.good()) throw std::runtime_error("cannot open LCM at " + url_);
  publisher_ = std::make_unique<transport::Publisher>(&lcm_, std::make_unique<transport::Signer>(*identity.roster, identity.key));
  transport::SafeSubscriberOptions options = transport::DefaultSafeSubscriberOptions();
  options.verifier = std::make_shared<transport::Verifier>(*identity.roster);
  subscriber_ = std::make_unique<transport::SafeSubscriber>(&lcm_, options);
  subscriber_->Subscribe<crane_msgs::lcmt_world_state>(
      transport::kWorldStateChannel, [this](const crane_msgs::lcmt_world_state& w, const lcm::ReceiveBuffer&) {
        if (subscriber_->sender()->role != transport::Role::kPhysics) return;
        world_ = w;
        has_world_ = true;
        ++world_count_;
      });
  subscriber_->Subscribe<crane_msgs::lcmt_alarm>(
      transport::kInstructorEventsChannel, [this](const crane_msgs::lcmt_alarm& a, const lcm::ReceiveBuffer&) {
        if (subscriber_->sender()->role != transport::Role::kPhysics) return;
        if (tag_.empty() || a.text.find(tag_) == std::string::npos) return;
        report_ = a.text;
        report_severity_ = a.severity;
        reported_ = true;
      });
}

bool Link::Done(const Action& action, const crane_msgs::lcmt_world_state& w) {
  if (action.code == 3) return w.run_state == 1;
  if (action.code == 4) return w.run_state != 1;
  bool all = !w.cranes.empty();
  for (int i = 0; i < static_cast<int>(w.cranes.size()); ++i) {
    if (action.crane_index >= 0 && i != action.crane_index) continue;
    const bool latched = w.cranes[i].control_state == 2;
    all = all && (action.code == 1 ? latched : !latched);
  }
  return all;
}

void Link::Spin(int ms) { subscriber_->HandleFor(ms); }

Outcome Link::Send(const Action& action, double confirm_s) {
  const int64_t now = WallUs();
  const int64_t sequence = std::max(now, last_sequence_ + 1);  // strictly increasing per station
  last_sequence_ = sequence;
  const crane_msgs::lcmt_instructor_command m = ToCommand(action, sequence, now, identity_.key.id);
  tag_ = "[seq " + std::to_string(sequence) + "]";
  reported_ = false;
  const int64_t worlds_before = world_count_;
  Outcome out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(confirm_s);
  auto done = [&] {
    if (action.reported()) return reported_;
    return world_count_ > worlds_before && has_world_ && Done(action, world_);
  };
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    if (!publisher_->Publish(transport::kInstructorCommandChannel, m)) {
      out.publish_failed = true;
      tag_.clear();
      return out;
    }
    const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    while (!done() && std::chrono::steady_clock::now() < next) subscriber_->HandleFor(20);
  }
  out.confirmed = done();
  out.refused = reported_ && report_severity_ >= 2;
  out.report = reported_ ? report_ : "";
  tag_.clear();
  return out;
}

}  // namespace rig::instructor
