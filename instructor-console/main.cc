// instructor-console: the instructor's station. This program is its command line: one action
// on the session, signed with the instructor's roster key, sent on instructor_command (every
// 0.2 s with one sequence number: physics acts once) until physics-proc's signed world_state
// shows it done, for at most --confirm-s.
//
//   instructor-console --roster ROSTER --key INSTRUCTOR.key [--lcm-url URL] ACTION [--crane C]
//     estop  [--crane main|tail|all]   latch the e-stop (default all cranes)
//     reset  [--crane main|tail|all]   reset e-stops (the instructor may reset any)
//     pause | resume                   freeze / continue the simulation
// Exit: 0 done (seen in the world state), 1 cannot send (LCM, key) or not confirmed in time,
// 2 bad arguments.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/publisher.h"
#include "transport/subscriber.h"

namespace {

constexpr const char* kUsage =
    "usage: instructor-console --roster ROSTER --key INSTRUCTOR.key [--lcm-url URL] [--confirm-s S] ACTION\n"
    "                          [--crane C]\n"
    "  ACTION: estop | reset   (--crane main|tail|all, default all)\n"
    "          pause | resume\n";

int Fail(const std::string& why, int code) {
  std::fprintf(stderr, "instructor-console: %s\n%s", why.c_str(), code == 2 ? kUsage : "");
  return code;
}

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Whether world state `w` shows `action` done on `crane` (-1 = every crane).
bool Done(int8_t action, int8_t crane, const crane_msgs::lcmt_world_state& w) {
  if (action == 3) return w.run_state == 1;
  if (action == 4) return w.run_state != 1;
  bool all = !w.cranes.empty();
  for (int i = 0; i < static_cast<int>(w.cranes.size()); ++i) {
    if (crane >= 0 && i != crane) continue;
    const bool latched = w.cranes[i].control_state == 2;
    all = all && (action == 1 ? latched : !latched);
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  std::string roster, key, url, action, crane = "all", confirm = "3";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    bool ok = true;
    if (a == "--roster") ok = value(&roster);
    else if (a == "--key") ok = value(&key);
    else if (a == "--lcm-url") ok = value(&url);
    else if (a == "--crane") ok = value(&crane);
    else if (a == "--confirm-s") ok = value(&confirm);
    else if (a == "--help" || a == "-h") return std::fputs(kUsage, stdout), 0;
    else if (action.empty() && a.rfind("--", 0) != 0) action = a;
    else return Fail("unknown argument '" + a + "'", 2);
    if (!ok) return Fail(a + " needs a value", 2);
  }
  int8_t code = 0;
  if (action == "estop") code = 1;
  else if (action == "reset") code = 2;
  else if (action == "pause") code = 3;
  else if (action == "resume") code = 4;
  else return Fail(action.empty() ? "no action" : "unknown action '" + action + "'", 2);
  const int8_t crane_index = crane == "main" ? 0 : crane == "tail" ? 1 : crane == "all" ? -1 : -2;
  if (crane_index == -2) return Fail("--crane '" + crane + "': expected main, tail or all", 2);
  if (roster.empty() || key.empty()) return Fail("--roster and --key are required: every action is signed", 2);
  char* end = nullptr;
  const double confirm_s = std::strtod(confirm.c_str(), &end);
  if (end == confirm.c_str() || *end != '\0' || !(confirm_s > 0.0 && confirm_s <= 60.0)) {
    return Fail("--confirm-s '" + confirm + "': expected seconds in (0, 60]", 2);
  }
  try {
    const rig::transport::SessionIdentity id = rig::transport::LoadSessionIdentity(roster, key);
    const std::string resolved = rig::transport::ResolveLcmUrl(url.empty() ? id.roster->lcm_url : url);
    lcm::LCM lcm(resolved);
    if (!lcm.good()) return Fail("cannot open LCM at " + resolved, 1);
    rig::transport::Publisher publisher(&lcm, std::make_unique<rig::transport::Signer>(*id.roster, id.key));
    crane_msgs::lcmt_instructor_command m{};
    m.utime = WallUs();
    m.sequence = m.utime;
    m.station_id = id.key.id;
    m.action = code;
    m.crane_index = crane_index;
    rig::transport::SafeSubscriberOptions options = rig::transport::DefaultSafeSubscriberOptions();
    options.verifier = std::make_shared<rig::transport::Verifier>(*id.roster);
    rig::transport::SafeSubscriber subscriber(&lcm, options);
    bool done = false;
    subscriber.Subscribe<crane_msgs::lcmt_world_state>(
        rig::transport::kWorldStateChannel, [&](const crane_msgs::lcmt_world_state& w, const lcm::ReceiveBuffer&) {
          if (subscriber.sender()->role != rig::transport::Role::kPhysics) return;
          done = done || Done(code, crane_index, w);
        });
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(confirm_s);
    while (!done && std::chrono::steady_clock::now() < deadline) {
      if (!publisher.Publish(rig::transport::kInstructorCommandChannel, m)) return Fail("publish failed", 1);
      const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
      while (!done && std::chrono::steady_clock::now() < next) subscriber.HandleFor(20);
    }
    if (!done) {
      return Fail(action + " (" + crane + ") sent as " + id.key.id + " but physics-proc did not show it done within " +
                      confirm + " s (is physics-proc running with this roster?)",
                  1);
    }
    std::printf("instructor-console: %s (%s) done, as %s\n", action.c_str(), crane.c_str(), id.key.id.c_str());
  } catch (const std::exception& e) {
    return Fail(e.what(), 1);
  }
  return 0;
}
