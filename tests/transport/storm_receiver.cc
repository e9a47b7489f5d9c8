// transport-storm-receiver: the receiving process of the transport integration tests. Subscribes
// the five typed rig channels through SafeSubscriber, handles packets until it has seen the
// expected numbers of rejected and accepted packets or its deadline passes, then prints the
// summary. Exit 0 if both numbers match exactly, 1 otherwise, 2 on bad flags.
//
//   transport-storm-receiver --lcm-url URL --expect-rejected N --expect-accepted M
//                            [--timeout-ms T (default 8000)] [--ready-file PATH]
// The ready file is created once the multicast socket is open, so a script can start the sender.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "transport/subscriber.h"

namespace {

using namespace rig::transport;

[[noreturn]] void Usage(const char* problem) {
  std::fprintf(stderr,
               "transport-storm-receiver: %s\nusage: transport-storm-receiver --lcm-url URL "
               "--expect-rejected N --expect-accepted M [--timeout-ms T] [--ready-file PATH]\n",
               problem);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::string url, ready_file;
  long long expect_rejected = -1, expect_accepted = -1, timeout_ms = 8000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--lcm-url") {
      url = value;
    } else if (flag == "--expect-rejected") {
      expect_rejected = std::atoll(value);
    } else if (flag == "--expect-accepted") {
      expect_accepted = std::atoll(value);
    } else if (flag == "--timeout-ms") {
      timeout_ms = std::atoll(value);
    } else if (flag == "--ready-file") {
      ready_file = value;
    } else {
      Usage("unknown flag");
    }
  }
  if (argc % 2 == 0) Usage("flags come in pairs");
  if (expect_rejected < 0 || expect_accepted < 0) Usage("--expect-* are required");
  if (timeout_ms <= 0 || timeout_ms > 60000) Usage("--timeout-ms must be in 1..60000");
  try {
    url = ResolveLcmUrl(url);
  } catch (const std::exception& error) {
    Usage(error.what());
  }

  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "transport-storm-receiver: cannot open LCM at %s\n", url.c_str());
    return 1;
  }
  SafeSubscriberOptions options = DefaultSafeSubscriberOptions();
  options.queue_capacity = 4096;  // the storm arrives faster than one 60 Hz loop would drain
  SafeSubscriber subscriber(&lcm, options);
  long long delivered = 0;
  auto count = [&delivered](const auto&, const lcm::ReceiveBuffer&) { ++delivered; };
  using namespace crane_msgs;
  subscriber.Subscribe<lcmt_world_state>(kWorldStateChannel, count);
  subscriber.Subscribe<lcmt_scene_description>(kSceneDescriptionChannel, count);
  subscriber.Subscribe<lcmt_operator_command>(kOperatorCommandChannel, count);
  subscriber.Subscribe<lcmt_alarm>(kEventsChannel, count);
  subscriber.Subscribe<lcmt_heartbeat>(kHeartbeatChannel, count);
  subscriber.Subscribe<lcmt_instructor_command>(kInstructorCommandChannel, count);
  subscriber.Subscribe<lcmt_session_notice>(kSessionNoticeChannel, count);
  subscriber.Subscribe<lcmt_alarm>(kInstructorEventsChannel, count);
  subscriber.Subscribe<lcmt_input>(kInputJournalChannel, count);
  if (lcm.getFileno() < 0) {
    std::fprintf(stderr, "transport-storm-receiver: no LCM socket\n");
    return 1;
  }
  if (!ready_file.empty()) {
    if (FILE* file = std::fopen(ready_file.c_str(), "w")) std::fclose(file);
  }

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  long long accepted = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    subscriber.HandleFor(50);
    accepted = 0;
    for (const char* channel : kAllChannels) accepted += subscriber.accepted(channel);
    if (subscriber.rejected_total() >= expect_rejected && accepted >= expect_accepted) break;
  }
  subscriber.HandleFor(100);  // anything late or extra still shows in the counts
  accepted = 0;
  for (const char* channel : kAllChannels) accepted += subscriber.accepted(channel);

  std::printf("%s\n", subscriber.Summary().c_str());
  std::printf("transport-storm-receiver: rejected %lld (expected %lld), accepted %lld "
              "(expected %lld), delivered to handlers %lld\n",
              static_cast<long long>(subscriber.rejected_total()), expect_rejected, accepted,
              expect_accepted, delivered);
  const bool ok = subscriber.rejected_total() == expect_rejected &&
                  accepted == expect_accepted && delivered == accepted;
  return ok ? 0 : 1;
}
