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
        if (on_event) on_event(a, true);
        if (tag_.empty() || a.text.find(tag_) == std::string::npos) return;
        report_ = a.text;
        report_severity_ = a.severity;
        reported_ = true;
      });
  subscriber_->Subscribe<crane_msgs::lcmt_alarm>(
      transport::kEventsChannel, [this](const crane_msgs::lcmt_alarm& a, const lcm::ReceiveBuffer&) {
        if (subscriber_->sender()->role == transport::Role::kPhysics && on_event) on_event(a, false);
      });
  subscriber_->Subscribe<crane_msgs::lcmt_scene_description>(
      transport::kSceneDescriptionChannel,
      [this](const crane_msgs::lcmt_scene_description& d, const lcm::ReceiveBuffer&) {
        if (subscriber_->sender()->role == transport::Role::kPhysics && on_scene) on_scene(d);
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

void Link::Begin(const Action& action, double confirm_s) {
  const int64_t now = WallUs();
  const int64_t sequence = std::max(now, last_sequence_ + 1);  // strictly increasing per station
  last_sequence_ = sequence;
  action_ = action;
  message_ = ToCommand(action, sequence, now, identity_.key.id);
  tag_ = "[seq " + std::to_string(sequence) + "]";
  reported_ = false;
  worlds_before_ = world_count_;
  last_ = Outcome{};
  pending_ = true;
  const auto t = std::chrono::steady_clock::now();
  deadline_ = t + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(confirm_s));
  next_publish_ = t;
  Tick();
}

bool Link::DonePending() const {
  if (action_.reported()) return reported_;
  return world_count_ > worlds_before_ && has_world_ && Done(action_, world_);
}

void Link::Finish(bool publish_failed) {
  last_.publish_failed = publish_failed;
  last_.confirmed = !publish_failed && DonePending();
  last_.refused = reported_ && report_severity_ >= 2;
  last_.report = reported_ ? report_ : "";
  tag_.clear();
  pending_ = false;
}

void Link::Tick() {
  if (!pending_) return;
  const auto now = std::chrono::steady_clock::now();
  if (DonePending() || now >= deadline_) return Finish(false);
  if (now < next_publish_) return;
  next_publish_ = now + std::chrono::milliseconds(200);
  if (!publisher_->Publish(transport::kInstructorCommandChannel, message_)) Finish(true);
}

Outcome Link::Send(const Action& action, double confirm_s) {
  Begin(action, confirm_s);
  while (pending_) {
    subscriber_->HandleFor(20);
    Tick();
  }
  return last_;
}

}  // namespace rig::instructor
