#include "render/lcm_input.h"

#include <unistd.h>

#include <chrono>
#include <stdexcept>

#include "crane_msgs/lcmt_heartbeat.hpp"
#ifdef RIG_RENDER_HAVE_TRANSPORT
#include "transport/channels.h"
#endif

namespace rig::render {

bool LcmInput::Start(const std::string& flag_url, SiteFeed* feed, std::string* error) {
  std::string url = flag_url;
#ifdef RIG_RENDER_HAVE_TRANSPORT
  // The rig's URL rules (flag, then $LCM_DEFAULT_URL, then the host-private default; ttl 0 or 1).
  try {
    url = rig::transport::ResolveLcmUrl(flag_url);
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return false;
  }
#endif
  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) {
    *error = "cannot start LCM" + (url.empty() ? std::string(" with the default URL") : " with URL '" + url + "'");
    lcm_.reset();
    return false;
  }
  lcm_->subscribeFunction(kWorldStateChannel, &LcmInput::Handle, feed);
  lcm_->subscribeFunction(kSceneChannel, &LcmInput::Handle, feed);
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) {
    host[0] = 0;
  }
  station_id_ = host[0] ? host : "render";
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
  if (!lcm_) {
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
  lcm_->publish(kHeartbeatChannel, &heartbeat);
}

}  // namespace rig::render
