// rig-key-pilot: a trainee's hands on the keyboard, for the human session tests. It flies a plan
// (configs/plans/*.yaml) for one crane by pressing real keys (XTEST, as a keyboard does) in the
// operator console window that has the keyboard focus on $DISPLAY: C claims, Space held is the
// dead-man, the arrow keys, A / D and W / S are the sticks, T and R tie and release the rigging.
// It watches the session as the console does (world states verified against the roster) and
// runs the plan in the same physics::PlanRunner on a console::ConsolePlanWorld, but everything it
// asks for goes through the console's window: the keys, the console's command, physics.
//
// A key is either down or up and every axis ramps its speed at its acceleration limit, so the
// plan's stick values (-1..1) become presses as a trainee feathers a key: at each world state
// (60 Hz) a key is down while its axis is slower than the stick asks and up once it is as fast.
//
//   rig-key-pilot --roster ROSTER --station ID --crane main|tail --scenario FILE --plan FILE
//                 [--lcm-url URL] [--timeout-s S (900)]
// Exit 0 when the plan has ended (its `end` step) or physics finished the session (run_state 2:
// the lift set down, physics stops a second after while the plan's last steps still wait) with
// the plan not failed; 1 when the plan failed, physics stopped otherwise (run_state 3), the plan
// asked for an e-stop (not pressed by this pilot), LCM could not open, or SIGINT / SIGTERM came;
// 2 on bad arguments or no X display; 3 when the crane was never ours or on the timeout. Every
// key is released on the way out.
// Every executed step is printed as the plan logs it.
#include <lcm/lcm-cpp.hpp>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "config/rig_config.h"
#include "console/console_plan_world.h"
#include "crane_msgs/lcmt_world_state.hpp"
#include "physics/plan.h"
#include "transport/channels.h"
#include "transport/roster.h"
#include "transport/subscriber.h"

// X11 last: its macros (Success, None, Status) would break Eigen's headers.
#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

int64_t NowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Flags {
  std::string roster, station, crane, scenario, plan, lcm_url;
  double timeout_s = 900.0;
};

bool ParseFlags(int argc, char** argv, Flags* f) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--roster") f->roster = value;
    else if (flag == "--station") f->station = value;
    else if (flag == "--crane") f->crane = value;
    else if (flag == "--scenario") f->scenario = value;
    else if (flag == "--plan") f->plan = value;
    else if (flag == "--lcm-url") f->lcm_url = value;
    else if (flag == "--timeout-s") f->timeout_s = std::atof(value.c_str());
    else {
      std::fprintf(stderr, "rig-key-pilot: unknown flag %s\n", flag.c_str());
      return false;
    }
  }
  if (argc % 2 != 1 || f->roster.empty() || f->station.empty() || (f->crane != "main" && f->crane != "tail") ||
      f->scenario.empty() || f->plan.empty() || !(f->timeout_s > 0.0)) {
    std::fprintf(stderr,
                 "usage: rig-key-pilot --roster ROSTER --station ID --crane main|tail --scenario FILE --plan FILE "
                 "[--lcm-url URL] [--timeout-s S]\n");
    return false;
  }
  return true;
}

// The keyboard: keys held down, pressed and released through XTEST.
class Keyboard {
 public:
  ~Keyboard() {
    if (display_ == nullptr) return;
    for (KeySym k : down_) Key(k, false);
    XCloseDisplay(display_);
  }
  bool Open() {
    display_ = XOpenDisplay(nullptr);
    int event = 0, error = 0, major = 0, minor = 0;
    return display_ != nullptr && XTestQueryExtension(display_, &event, &error, &major, &minor);
  }
  void Set(KeySym sym, bool down) {
    const bool is_down = down_.count(sym) != 0;
    if (down == is_down) return;
    Key(sym, down);
    if (down) down_.insert(sym);
    else down_.erase(sym);
  }

 private:
  void Key(KeySym sym, bool down) {
    XTestFakeKeyEvent(display_, XKeysymToKeycode(display_, sym), down ? True : False, CurrentTime);
    XFlush(display_);
  }
  Display* display_ = nullptr;
  std::set<KeySym> down_;
};

// The console's keys per axis in crane::Axis order and axis sense (crane::ToAxisRates: luff + is
// boom down, hoist + pays out), as window_ui.cc reads them: the key for +, the key for -.
constexpr std::array<std::array<KeySym, 2>, 4> kStickKeys = {{
    {XK_Right, XK_Left},  // travel: forward, back
    {XK_a, XK_d},         // slew: left, right
    {XK_Down, XK_Up},     // luff: boom down, boom up
    {XK_s, XK_w},         // hoist: down (rope out), up
}};

// A key is down or up, and the crane's axes ramp their speed at their acceleration limit both
// ways, so a trainee feathers a key by watching the speed: down while the axis is slower than
// wanted, up once it is as fast. Per axis, in axis sense: the wanted speed is the plan's rate
// fraction (-1..1) times the axis's max speed; +1 presses the + key, -1 the - key, 0 neither.
int FeatherKey(double rate_fraction, double speed, double max_speed) {
  // A slow speed wanted (the last millimetres of a goto) comes out as taps: one world state down,
  // then up until the axis has slowed below it again.
  const double wanted = rate_fraction * max_speed;
  if (wanted > 0.0) return speed < wanted ? 1 : 0;
  if (wanted < 0.0) return speed > wanted ? -1 : 0;
  return 0;
}

const crane_msgs::lcmt_crane_state* CraneOf(const crane_msgs::lcmt_world_state& ws, int index) {
  for (const auto& c : ws.cranes) {
    if (c.crane_index == index) return &c;
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  if (!ParseFlags(argc, argv, &flags)) return 2;
  const int own = flags.crane == "main" ? 0 : 1;
  std::unique_ptr<rig::physics::Scenario> scenario;
  rig::physics::Plan plan;
  std::string url;
  std::shared_ptr<const rig::transport::Roster> roster;
  try {
    scenario = std::make_unique<rig::physics::Scenario>(rig::config::LoadScenario(flags.scenario));
    plan = rig::config::LoadPlan(flags.plan, *scenario);
    url = rig::transport::ResolveLcmUrl(flags.lcm_url);
    roster = std::make_shared<const rig::transport::Roster>(rig::transport::LoadRoster(flags.roster));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig-key-pilot: %s\n", e.what());
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Keyboard keys;
  if (!keys.Open()) {
    std::fprintf(stderr, "rig-key-pilot: needs an X display with XTEST ($DISPLAY)\n");
    return 2;
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "rig-key-pilot: cannot open LCM at %s\n", url.c_str());
    return 1;
  }
  rig::transport::SafeSubscriberOptions options = rig::transport::DefaultSafeSubscriberOptions();
  options.verifier = std::make_shared<rig::transport::Verifier>(*roster);
  rig::transport::SafeSubscriber subscriber(&lcm, options);
  crane_msgs::lcmt_world_state latest;
  int64_t states = 0;
  subscriber.Subscribe<crane_msgs::lcmt_world_state>(
      rig::transport::kWorldStateChannel, [&](const crane_msgs::lcmt_world_state& ws, const lcm::ReceiveBuffer&) {
        latest = ws;
        ++states;
      });
  const int64_t deadline_us = NowUs() + static_cast<int64_t>(flags.timeout_s * 1e6);
  auto wait_for = [&](auto done) {
    while (!done()) {
      if (NowUs() > deadline_us || g_stop) return false;
      subscriber.HandleFor(5);
    }
    return true;
  };
  // Claim (C) until the crane is ours, then hold the dead-man.
  int64_t next_claim_us = 0;
  const bool owned = wait_for([&] {
    if (NowUs() >= next_claim_us) {
      keys.Set(XK_c, true);
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
      keys.Set(XK_c, false);
      next_claim_us = NowUs() + 1000000;
    }
    const auto* c = states > 0 ? CraneOf(latest, own) : nullptr;
    return c != nullptr && c->owner_station == flags.station;
  });
  if (!owned) {
    std::fprintf(stderr, "rig-key-pilot: %s never owned the %s crane\n", flags.station.c_str(), flags.crane.c_str());
    return 3;
  }
  keys.Set(XK_space, true);
  std::printf("rig-key-pilot: %s claimed the %s crane at sim %.1f s; flying %s\n", flags.station.c_str(),
              flags.crane.c_str(), latest.utime * 1e-6, flags.plan.c_str());
  std::fflush(stdout);

  rig::console::ConsolePlanWorld world(*scenario, own);
  world.SetWorldState(latest);
  rig::physics::PlanRunner runner(plan, world);
  int64_t seen = states, rigging_key_up_us = 0;
  size_t logged = 0;
  int exit_code = 3;
  bool session_over = false;
  while (NowUs() < deadline_us) {
    if (g_stop) {
      exit_code = 1;
      break;
    }
    subscriber.HandleFor(5);
    if (rigging_key_up_us != 0 && NowUs() >= rigging_key_up_us) {
      keys.Set(XK_t, false);
      keys.Set(XK_r, false);
      rigging_key_up_us = 0;
    }
    if (states == seen) continue;
    seen = states;
    if (latest.run_state >= 2) {  // 2: physics finished the lift; 3: its numerical guard stopped it
      exit_code = latest.run_state == 2 && !runner.failed() ? 0 : 1;
      session_over = true;
      break;
    }
    world.SetWorldState(latest);
    const bool going = runner.Update(&world);
    for (; logged < runner.log().size(); ++logged) std::printf("  %s\n", runner.log()[logged].c_str());
    std::fflush(stdout);
    if (!going) {
      exit_code = runner.failed() ? 1 : 0;
      if (runner.failed()) std::fprintf(stderr, "rig-key-pilot: plan failed: %s\n", runner.failure().c_str());
      break;
    }
    const std::array<double, 4> rates = rig::crane::ToAxisRates(world.own_command(), nullptr);
    const rig::crane::JointState joints = world.joints(own);
    for (int a = 0; a < 4; ++a) {
      const size_t i = static_cast<size_t>(a);
      const int press = FeatherKey(rates[i], joints.velocity[i], world.axis_limits(own, a).max_speed);
      keys.Set(kStickKeys[i][0], press > 0);
      keys.Set(kStickKeys[i][1], press < 0);
    }
    const bool tie = world.TakeTieRequest(), release = world.TakeReleaseRequest();
    if (tie || release) {
      keys.Set(tie ? XK_t : XK_r, true);  // held 0.3 s, as a finger does
      rigging_key_up_us = NowUs() + 300000;
    }
    if (world.e_stop()) {
      std::fprintf(stderr, "rig-key-pilot: the plan asks for an e-stop, which this pilot does not press\n");
      exit_code = 1;
      break;
    }
  }
  for (const auto& pair : kStickKeys) {
    keys.Set(pair[0], false);
    keys.Set(pair[1], false);
  }
  keys.Set(XK_space, false);
  if (exit_code == 3) std::fprintf(stderr, "rig-key-pilot: timed out after %.0f s\n", flags.timeout_s);
  if (g_stop) std::fprintf(stderr, "rig-key-pilot: stopped by a signal\n");
  std::printf("rig-key-pilot: %s at plan step %zu of %zu, sim %.1f s: %s\n",
              session_over ? "physics ended the session" : "stopped", runner.next_step(), plan.steps.size(),
              latest.utime * 1e-6, exit_code == 0 ? "the plan did not fail" : "NOT flown through");
  return exit_code;
}
