// Publishing signed rig messages: every message a process sends goes out sealed in an envelope
// by its roster key (envelope.h). One Publisher per process; Publish may be called from several
// threads (a console's loop and command threads): sealing and sending are serialised inside.
// Without a signer (null) messages go out plain: only for in-process tests (memq://), whose
// subscribers have no verifier either.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "transport/envelope.h"

namespace rig::transport {

class Publisher {
 public:
  // Borrows `lcm` (must outlive this and be good()). signer may be null (plain, see above).
  Publisher(lcm::LCM* lcm, std::unique_ptr<Signer> signer);

  // Seals and publishes. False (and counted in failures()) if the message does not encode or
  // LCM refuses it.
  template <class T>
  bool Publish(const std::string& channel, const T& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (signer_ == nullptr) return lcm_->publish(channel, &message) == 0 || Failed();
    const std::vector<uint8_t>* bytes = nullptr;
    if (!signer_->Seal(channel, message, WallNowUs(), &bytes)) return Failed();
    return Send(channel, *bytes);
  }

  int64_t failures() const { return failures_.load(std::memory_order_relaxed); }
  bool signing() const { return signer_ != nullptr; }

 private:
  static int64_t WallNowUs();
  bool Send(const std::string& channel, const std::vector<uint8_t>& bytes);
  bool Failed();

  lcm::LCM* lcm_;
  std::unique_ptr<Signer> signer_;
  std::mutex mutex_;
  std::atomic<int64_t> failures_{0};
};

// What every rig process reads at start-up to join a session: the roster and its own key.
struct SessionIdentity {
  std::shared_ptr<const Roster> roster;
  MemberKey key;
};

// Loads both and checks that the key belongs to the roster. Throws std::runtime_error whose
// text names the file and the problem (roster file:line and key, key file mode, a key that is
// not the roster's, ...).
SessionIdentity LoadSessionIdentity(const std::string& roster_file, const std::string& key_file);

}  // namespace rig::transport
