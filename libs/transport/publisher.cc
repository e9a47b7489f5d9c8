#include "transport/publisher.h"

#include <chrono>
#include <stdexcept>

#include "config/yaml_reader.h"

namespace rig::transport {

Publisher::Publisher(lcm::LCM* lcm, std::unique_ptr<Signer> signer) : lcm_(lcm), signer_(std::move(signer)) {
  if (lcm_ == nullptr) throw std::invalid_argument("Publisher: null lcm");
}

int64_t Publisher::WallNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool Publisher::Send(const std::string& channel, const std::vector<uint8_t>& bytes) {
  if (lcm_->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size())) != 0) return Failed();
  return true;
}

bool Publisher::Failed() {
  failures_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

SessionIdentity LoadSessionIdentity(const std::string& roster_file, const std::string& key_file) {
  SessionIdentity identity;
  try {
    identity.roster = std::make_shared<const Roster>(LoadRoster(roster_file));
  } catch (const config::ConfigError& e) {
    throw std::runtime_error(std::string("roster: ") + e.what());
  }
  identity.key = LoadSecretKey(key_file);  // KeyError is a runtime_error naming the file
  const RosterMember* member = identity.roster->Find(identity.key.id);
  if (member == nullptr) {
    throw std::runtime_error(key_file + ": '" + identity.key.id + "' is not a member of the roster " + roster_file);
  }
  if (member->public_key != identity.key.public_key()) {
    throw std::runtime_error(key_file + ": the key of '" + identity.key.id + "' is not the one in the roster " +
                             roster_file);
  }
  return identity;
}

}  // namespace rig::transport
