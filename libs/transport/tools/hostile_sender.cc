// hostile-sender: puts the hostile packet corpus (libs/transport/testing/hostile_packets.h) on
// every rig channel, for the transport integration test and for drills against a running rig.
//
// On each channel, for each of the nine crane_msgs types: negative, huge and overflowing array
// counts and string lengths, zero string lengths, missing NULs, truncated prefixes, trailing
// bytes, wrong fingerprints, random bytes, random bodies behind the right fingerprint, 60 KiB of
// garbage, an oversize packet, NaN poses and out-of-range commands. On the typed channels it
// also sends valid messages of every other type (a foreign fingerprint there). Every one of
// these is rejected by a SafeSubscriber. With --valid-per-channel N it then sends N valid
// messages of each typed channel's own type, which must be accepted.
//
// Usage:
//   hostile-sender [--lcm-url URL] [--count-per-kind N] [--seed S] [--pace-us US]
//                  [--valid-per-channel N] [--channel NAME]... [--dry-run] [--allow-lan]
//     --lcm-url            default udpm://239.255.76.67:7667?ttl=0; ttl > 1 is refused
//     --count-per-kind     cap per hostile kind and type (default 16)
//     --seed               corpus seed (default 1); the same seed sends the same bytes
//     --pace-us            pause after each packet, microseconds (default 100; plus 1 us per
//                          100 bytes), so that a receiver's socket buffer is not overrun
//     --channel            only this channel (repeatable; default: every rig channel)
//     --dry-run            build the corpus and print the counts; open no socket
//     --allow-lan          send even though a non-loopback interface is up (lan.sh drills)
// Output: one line per channel, then KEY=VALUE lines for scripts:
//   TYPED_HOSTILE=<packets on typed channels> TYPED_VALID=<valid packets> TOTAL=<all packets>
//
// Safety: refuses to run when a non-loopback interface is up unless --allow-lan, so that it is
// only ever pointed at a private network namespace (tools/netns/run_private.sh, lan.sh).
#include <ifaddrs.h>
#include <net/if.h>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_body_pose.hpp"
#include "crane_msgs/lcmt_clearance.hpp"
#include "crane_msgs/lcmt_crane_geometry.hpp"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_envelope.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "crane_msgs/lcmt_steel_element.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/testing/hostile_packets.h"
#include "transport/testing/sample_messages.h"

namespace {

using rig::transport::testing::HostileOptions;
using rig::transport::testing::HostilePacket;

struct Flags {
  std::string lcm_url = rig::transport::kDefaultLcmUrl;
  int count_per_kind = 16;
  uint32_t seed = 1;
  int pace_us = 100;
  int valid_per_channel = 0;
  std::vector<std::string> channels;
  bool dry_run = false;
  bool allow_lan = false;
};

// What the sender needs of one message type.
struct TypeOps {
  const char* name;
  std::function<std::vector<HostilePacket>(const HostileOptions&)> hostile;
  std::function<std::vector<uint8_t>(uint32_t seed)> valid;
};

template <class T>
TypeOps OpsFor() {
  return {T::getTypeName(), &rig::transport::testing::MakeHostilePackets<T>,
          [](uint32_t seed) {
            return rig::transport::testing::Encode(
                rig::transport::testing::SampleMessage<T>(seed));
          }};
}

std::vector<TypeOps> AllTypes() {
  using namespace crane_msgs;
  return {OpsFor<lcmt_alarm>(),        OpsFor<lcmt_body_pose>(),  OpsFor<lcmt_clearance>(),
          OpsFor<lcmt_crane_geometry>(), OpsFor<lcmt_crane_state>(),
          OpsFor<lcmt_heartbeat>(),    OpsFor<lcmt_operator_command>(),
          OpsFor<lcmt_scene_description>(), OpsFor<lcmt_steel_element>(),
          OpsFor<lcmt_world_state>(),  OpsFor<lcmt_envelope>(),
          OpsFor<lcmt_instructor_command>(), OpsFor<lcmt_session_notice>(), OpsFor<lcmt_input>()};
}

[[noreturn]] void Usage(const std::string& problem) {
  std::fprintf(stderr,
               "hostile-sender: %s\nusage: hostile-sender [--lcm-url URL] [--count-per-kind N] "
               "[--seed S] [--pace-us US] [--valid-per-channel N] [--channel NAME]... "
               "[--dry-run] [--allow-lan]\n",
               problem.c_str());
  std::exit(2);
}

int ParseInt(const std::string& flag, const char* text, int low, int high) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < low || value > high) {
    Usage(flag + " wants an integer in " + std::to_string(low) + ".." + std::to_string(high) +
          ", got '" + text + "'");
  }
  return static_cast<int>(value);
}

Flags ParseFlags(int argc, char** argv) {
  Flags flags;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) Usage(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--lcm-url") {
      flags.lcm_url = value();
    } else if (flag == "--count-per-kind") {
      flags.count_per_kind = ParseInt(flag, value(), 1, 100000);
    } else if (flag == "--seed") {
      flags.seed = static_cast<uint32_t>(ParseInt(flag, value(), 0, 1 << 30));
    } else if (flag == "--pace-us") {
      flags.pace_us = ParseInt(flag, value(), 0, 1000000);
    } else if (flag == "--valid-per-channel") {
      flags.valid_per_channel = ParseInt(flag, value(), 0, 100000);
    } else if (flag == "--channel") {
      flags.channels.push_back(value());
    } else if (flag == "--dry-run") {
      flags.dry_run = true;
    } else if (flag == "--allow-lan") {
      flags.allow_lan = true;
    } else {
      Usage("unknown flag '" + flag + "'");
    }
  }
  if (flags.channels.empty()) {
    for (const char* channel : rig::transport::kAllChannels) flags.channels.push_back(channel);
  }
  std::string why;
  if (!rig::transport::CheckLcmUrl(flags.lcm_url, &why)) Usage(why);
  return flags;
}

// The first non-loopback interface that is up, or "" if there is none.
std::string UpNonLoopbackInterface() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "(getifaddrs failed)";
  std::string found;
  for (ifaddrs* entry = list; entry != nullptr; entry = entry->ifa_next) {
    if ((entry->ifa_flags & IFF_UP) && !(entry->ifa_flags & IFF_LOOPBACK)) {
      found = entry->ifa_name;
      break;
    }
  }
  freeifaddrs(list);
  return found;
}

struct Outgoing {
  std::string channel;
  std::vector<uint8_t> bytes;
};

}  // namespace

int main(int argc, char** argv) {
  const Flags flags = ParseFlags(argc, argv);
  const std::vector<TypeOps> types = AllTypes();
  HostileOptions options;
  options.count_per_kind = flags.count_per_kind;
  options.seed = flags.seed;

  std::vector<std::vector<HostilePacket>> corpus;
  for (const TypeOps& type : types) corpus.push_back(type.hostile(options));

  // Build the whole schedule first: hostile packets channel by channel, then the valid ones.
  std::vector<Outgoing> schedule;
  int64_t typed_hostile = 0, typed_valid = 0;
  for (const std::string& channel : flags.channels) {
    const char* own_type = rig::transport::ChannelTypeName(channel);
    int64_t hostile = 0;
    for (size_t t = 0; t < types.size(); ++t) {
      for (const HostilePacket& packet : corpus[t]) schedule.push_back({channel, packet.bytes});
      hostile += static_cast<int64_t>(corpus[t].size());
      if (own_type != nullptr && std::strcmp(own_type, types[t].name) != 0) {
        schedule.push_back({channel, types[t].valid(flags.seed)});  // foreign fingerprint
        ++hostile;
      }
    }
    int64_t valid = 0;
    if (own_type != nullptr) typed_hostile += hostile;
    std::printf("hostile-sender: channel %s (%s): %lld hostile", channel.c_str(),
                own_type != nullptr ? own_type : "no type", static_cast<long long>(hostile));
    if (own_type != nullptr) {
      valid = flags.valid_per_channel;
      typed_valid += valid;
      std::printf(", %lld valid", static_cast<long long>(valid));
    }
    std::printf("\n");
  }
  for (int i = 0; i < flags.valid_per_channel; ++i) {
    for (const std::string& channel : flags.channels) {
      const char* own_type = rig::transport::ChannelTypeName(channel);
      if (own_type == nullptr) continue;
      for (const TypeOps& type : types) {
        if (std::strcmp(own_type, type.name) == 0) {
          schedule.push_back({channel, type.valid(flags.seed + 1000u + static_cast<uint32_t>(i))});
        }
      }
    }
  }
  std::printf("TYPED_HOSTILE=%lld\nTYPED_VALID=%lld\nTOTAL=%zu\n",
              static_cast<long long>(typed_hostile), static_cast<long long>(typed_valid),
              schedule.size());
  std::fflush(stdout);
  if (flags.dry_run) return 0;

  const std::string interface = UpNonLoopbackInterface();
  if (!interface.empty() && !flags.allow_lan) {
    std::fprintf(stderr,
                 "hostile-sender: refusing to send: interface '%s' is up. Run inside a private "
                 "network namespace (tools/netns/run_private.sh) or pass --allow-lan.\n",
                 interface.c_str());
    return 3;
  }
  lcm::LCM lcm(flags.lcm_url);
  if (!lcm.good()) {
    std::fprintf(stderr, "hostile-sender: cannot open LCM at '%s'\n", flags.lcm_url.c_str());
    return 1;
  }
  int64_t failures = 0;
  for (const Outgoing& packet : schedule) {
    if (lcm.publish(packet.channel, packet.bytes.data(),
                    static_cast<unsigned int>(packet.bytes.size())) != 0) {
      ++failures;
    }
    const int pause_us = flags.pace_us + static_cast<int>(packet.bytes.size() / 100);
    if (pause_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
  }
  std::printf("hostile-sender: sent %zu packets, %lld publish failures\n", schedule.size(),
              static_cast<long long>(failures));
  return failures == 0 ? 0 : 1;
}
