// rig-forge: what a hostile host on the rig's LAN sends, for the authority tests. Every packet
// is one a real attacker could make: it never signs with a key the attacker would not have,
// except where the test hands it a real member's key on purpose (a member misbehaving).
//
//   rig-forge command --as STATION [--sender ID] [--crane N] [--unsigned | --key FILE --roster ROSTER]
//                     [--sequence S] [--count N] [--hz F]
//       operator commands claiming STATION, with the dead-man held, hoisting up at full stick
//       and asking to release the rigging: unsigned (plain lcmt_operator_command), or sealed
//       with FILE's key under ROSTER's session but with sender STATION (a member's key used in
//       another's name, or another session's key), or, with --sender the key's own id, sealed
//       properly by FILE's member while the message's station_id says STATION.
//   rig-forge world-state --utime-s T [--unsigned | --key FILE --roster ROSTER --sender ID] [--count N]
//       world states at sim time T (far in the future), unsigned or signed by a non-physics key.
//   rig-forge replay LOG --channel NAME [--speed X]
//       publishes the recorded envelopes of one channel again, as recorded (a replay attack).
// Common: --lcm-url URL (required; ttl 0 or 1). Refuses to run while a non-loopback interface is
// up: it is meant for private network namespaces only.
// Exit 0 when everything was sent, 2 on bad arguments, 1 on failure.
#include <ifaddrs.h>
#include <net/if.h>
#include <sodium.h>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/envelope.h"
#include "transport/keys.h"
#include "transport/roster.h"

namespace {

using namespace rig::transport;

struct Flags {
  std::string mode, lcm_url, as = "station-a", sender, key_file, roster_file, log, channel;
  bool unsigned_ = false;
  int crane = 0, count = 50;
  int64_t sequence = -1;
  double hz = 50.0, utime_s = 1e6, speed = 1.0;
};

[[noreturn]] void Usage(const std::string& why) {
  std::fprintf(stderr, "rig-forge: %s (see the header of tests/integration/forge.cc)\n", why.c_str());
  std::exit(2);
}

bool NonLoopbackUp() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return true;
  bool up = false;
  for (ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if ((i->ifa_flags & IFF_UP) && !(i->ifa_flags & IFF_LOOPBACK)) up = true;
  }
  freeifaddrs(list);
  return up;
}

Flags Parse(int argc, char** argv) {
  Flags f;
  if (argc < 2) Usage("no mode");
  f.mode = argv[1];
  int i = 2;
  if (f.mode == "replay") {
    if (argc < 3) Usage("replay needs a log");
    f.log = argv[2];
    i = 3;
  }
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) Usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--lcm-url") f.lcm_url = next();
    else if (a == "--as") f.as = next();
    else if (a == "--sender") f.sender = next();
    else if (a == "--key") f.key_file = next();
    else if (a == "--roster") f.roster_file = next();
    else if (a == "--unsigned") f.unsigned_ = true;
    else if (a == "--crane") f.crane = std::atoi(next().c_str());
    else if (a == "--sequence") f.sequence = std::strtoll(next().c_str(), nullptr, 10);
    else if (a == "--count") f.count = std::atoi(next().c_str());
    else if (a == "--hz") f.hz = std::atof(next().c_str());
    else if (a == "--utime-s") f.utime_s = std::atof(next().c_str());
    else if (a == "--channel") f.channel = next();
    else if (a == "--speed") f.speed = std::atof(next().c_str());
    else Usage("unknown argument '" + a + "'");
  }
  if (f.lcm_url.empty()) Usage("--lcm-url is required");
  if (f.sender.empty()) f.sender = f.as;
  if (!f.unsigned_ && f.mode != "replay" && (f.key_file.empty() || f.roster_file.empty())) {
    Usage("give --unsigned or --key and --roster");
  }
  return f;
}

int64_t WallUs();

// Seals `payload` as sender `as` with `key`'s secret under `roster`'s session (the signature
// verifies only if `as` is the key's own member of that roster).
std::vector<uint8_t> Seal(const Roster& roster, const MemberKey& key, const std::string& as, const std::string& channel,
                          const std::vector<uint8_t>& payload, int64_t counter) {
  crane_msgs::lcmt_envelope e{};
  e.utime = WallUs();
  e.session_id = roster.session_id;
  e.sender = as;
  e.counter = counter;
  e.payload = payload;
  e.payload_size = static_cast<int32_t>(payload.size());
  std::vector<uint8_t> signed_bytes;
  SignedBytes(channel, e.session_id, e.sender, e.counter, e.utime, payload.data(), e.payload_size, &signed_bytes);
  crypto_sign_detached(e.signature, nullptr, signed_bytes.data(), signed_bytes.size(), key.secret.data());
  std::vector<uint8_t> out(static_cast<size_t>(e.getEncodedSize()));
  e.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

template <class T>
std::vector<uint8_t> Encode(const T& m) {
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

int Send(const Flags& f, lcm::LCM* lcm, const std::string& channel, const std::vector<uint8_t>& inner) {
  static Roster roster;
  static MemberKey key;
  static bool loaded = false;
  if (!f.unsigned_ && !loaded) {
    roster = LoadRoster(f.roster_file);
    key = LoadSecretKey(f.key_file);
    loaded = true;
  }
  static int64_t counter = WallUs() + 60000000;  // ahead of every real member's counter
  const std::vector<uint8_t> bytes = f.unsigned_ ? inner : Seal(roster, key, f.sender, channel, inner, ++counter);
  return lcm->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
}

int Commands(const Flags& f, lcm::LCM* lcm) {
  int64_t sequence = f.sequence >= 0 ? f.sequence : WallUs() + 60000000;
  for (int n = 0; n < f.count; ++n) {
    crane_msgs::lcmt_operator_command c{};
    c.utime = WallUs();
    c.sequence = sequence;
    if (f.sequence < 0) ++sequence;  // a fixed --sequence repeats, like a replay
    c.station_id = f.as;
    c.crane_index = static_cast<int8_t>(f.crane);
    c.claim = 1;
    c.dead_man = 1;
    c.hoist_up = 1.0f;
    c.rigging_release = n % 2;  // edges, over and over
    if (Send(f, lcm, kOperatorCommandChannel, Encode(c)) != 0) return 1;
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int64_t>(1e6 / f.hz)));
  }
  return 0;
}

int WorldStates(const Flags& f, lcm::LCM* lcm) {
  for (int n = 0; n < f.count; ++n) {
    crane_msgs::lcmt_world_state w{};
    w.utime = static_cast<int64_t>(f.utime_s * 1e6) + n;
    w.run_state = 2;  // "finished": a console that believed it would end its plan
    w.boot_id = 1;
    if (Send(f, lcm, kWorldStateChannel, Encode(w)) != 0) return 1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

int Replay(const Flags& f, lcm::LCM* lcm) {
  lcm::LogFile log(f.log, "r");
  if (!log.good()) {
    std::fprintf(stderr, "rig-forge: cannot read %s\n", f.log.c_str());
    return 1;
  }
  int64_t first = -1, sent = 0;
  const auto start = std::chrono::steady_clock::now();
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (f.channel != e->channel) continue;
    if (first < 0) first = e->timestamp;
    std::this_thread::sleep_until(start + std::chrono::microseconds(
                                              static_cast<int64_t>((e->timestamp - first) / f.speed)));
    if (lcm->publish(e->channel, e->data, static_cast<unsigned>(e->datalen)) != 0) return 1;
    ++sent;
  }
  std::printf("rig-forge: replayed %lld %s messages\n", static_cast<long long>(sent), f.channel.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Flags f = Parse(argc, argv);
  if (NonLoopbackUp()) {
    std::fprintf(stderr, "rig-forge: a non-loopback interface is up: run it in a private network namespace\n");
    return 1;
  }
  if (sodium_init() < 0) return 1;
  std::string why;
  if (!CheckLcmUrl(f.lcm_url, &why)) Usage(why);
  lcm::LCM lcm(f.lcm_url);
  if (!lcm.good()) return 1;
  try {
    if (f.mode == "command") return Commands(f, &lcm);
    if (f.mode == "world-state") return WorldStates(f, &lcm);
    if (f.mode == "replay") return Replay(f, &lcm);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig-forge: %s\n", e.what());
    return 1;
  }
  Usage("unknown mode '" + f.mode + "'");
}
