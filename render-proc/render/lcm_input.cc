#include "render/lcm_input.h"

#include <chrono>
#include <stdexcept>

#include "crane_msgs/lcmt_heartbeat.hpp"
#include "transport/channels.h"

namespace rig::render {

bool LcmInput::Start(const std::string& flag_url, const transport::SessionIdentity& identity, SiteFeed* feed,
                     std::string* error) {
  if (identity.roster == nullptr || identity.key.id.empty()) {
    *error = "live input needs --roster and --key";
    return false;
  }
  std::string url;
  // The rig's URL rules (flag, else the session's; ttl 0 or 1).
  try {
    url = rig::transport::ResolveLcmUrl(flag_url.empty() ? identity.roster->lcm_url : flag_url);
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return false;
  }
  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) {
    *error = "cannot start LCM" + (url.empty() ? std::string(" with the default URL") : " with URL '" + url + "'");
    lcm_.reset();
    return false;
  }
  feed->set_verifier(std::make_shared<transport::Verifier>(*identity.roster));
  publisher_ = std::make_unique<transport::Publisher>(
      lcm_.get(), std::make_unique<transport::Signer>(*identity.roster, identity.key));
  lcm_->subscribeFunction(kWorldStateChannel, &LcmInput::Handle, feed);
  lcm_->subscribeFunction(kSceneChannel, &LcmInput::Handle, feed);
  station_id_ = identity.key.id;
  return true;
}

bool LcmInput::StartReplay(const std::string& flag_url, const transport::Roster* roster, SiteFeed* feed,
                           std::string* error) {
  const std::string url = flag_url.empty() ? transport::kReplayLcmUrl : flag_url;
  if (!transport::CheckLcmUrl(url, error)) return false;
  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) {
    *error = "cannot start LCM with URL '" + url + "'";
    lcm_.reset();
    return false;
  }
  if (roster != nullptr) feed->set_verifier(std::make_shared<transport::Verifier>(*roster, transport::ReplayListenerSettings()));
  feed->set_replay(true);
  lcm_->subscribeFunction(kWorldStateChannel, &LcmInput::Handle, feed);
  lcm_->subscribeFunction(kSceneChannel, &LcmInput::Handle, feed);
  return true;
}

void LcmInput::Handle(const lcm::ReceiveBuffer* buffer, const std::string& channel, SiteFeed* feed) {
  feed->OnPacket(channel, buffer->data, buffer->data_size);
}

void LcmInput::Poll(int max_wait_ms) {
  if (!lcm_) {
    return;
  }
  int wait_ms = max_wait_ms;
  // handleTimeout returns > 0 after handling one message, 0 on timeout.
  while (lcm_->handleTimeout(wait_ms) > 0) {
    wait_ms = 0;
  }
}

void LcmInput::MaybePublishHeartbeat(double rate_hz, int64_t rejected_packets) {
  if (!lcm_ || !publisher_) {  // a replay's listener publishes nothing
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_heartbeat_ < std::chrono::milliseconds(500)) {
    return;
  }
  last_heartbeat_ = now;
  crane_msgs::lcmt_heartbeat heartbeat;
  heartbeat.utime =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  heartbeat.process = "render-proc";
  heartbeat.station_id = station_id_;
  heartbeat.crane_index = -1;
  heartbeat.rate_hz = static_cast<float>(rate_hz);
  heartbeat.rejected_packets = rejected_packets;
  publisher_->Publish(kHeartbeatChannel, heartbeat);
}

}  // namespace rig::render
