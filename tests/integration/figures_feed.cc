// rig-figures-feed: a stand-in for physics-proc that publishes world states of a known, changing
// tandem lift, signed with physics' roster key, for the console figures test
// (tests/integration/console_figures.sh). No physics: every field is a closed-form function of
// the sim time t (below), so each world state differs from the one before and a console that drew
// the wrong one, or a wrong field, shows in the figures it dumps.
//
//   rig-figures-feed --roster ROSTER --key PHYSICS.key --lcm-url URL [--seconds S] [--hz F]
//                    [--start-s T]
//       publishes lcmt_world_state on "world_state" at F Hz (default 30) for S s of wall time
//       (default 4), sim time from T (default 120) at one sim second per wall second.
// Refuses to run while a non-loopback interface is up: it is meant for private network
// namespaces only. Exit 0 when everything was sent or a signal (SIGINT, SIGTERM) ended it
// early, 2 on bad arguments, 1 on failure.
//
// The lift, world frame (z up, metres, radians), t in sim seconds, s = sin(t), c = cos(t):
//   main (crane 0, owned by station-a, running): base (29.5, 0, 0); slew 178 deg + 0.6 deg s;
//     boom 76.02 deg + 0.05 deg s; radius 16 + 0.2 c; rope 25.709 + 0.3 sin(t/2); travel 1.234;
//     hook load 61.37 t + 0.8 t sin(2t) (t of 1000 kg at 9.80665 m/s^2); chart 96.4 t;
//     LMI reading 63.2 + 0.3 s %; two slings pulling 48 % and 47 % of the hook load; hook block
//     at the tip less the rope less 1.1 m, 0.35 m out; cable angle 1.91 deg + 0.1 deg c;
//     rates: slew 0.004 rad/s, luff -0.0011 rad/s, rope -0.0523 m/s (hoisting).
//   tail (crane 1, owned by station-b, running): travel 12.36 + 0.05 t' (t' = t - T, the start)
//     at 0.05 m/s, base (-26 + travel, 0, 0); slew -41 deg - 0.4 deg s; boom 64.5 deg; radius
//     12.8 + 0.1 s; rope 30.497 - 0.2 c;
//     hook load 58.9 t - 0.6 t c; chart 66.0 t (tandem factor 1.4 in the test's scenario: margin
//     below 0, tandem_ok 0); LMI reading 91.3 + 0.2 c % (warning); one sling; rope -0.034 m/s.
//   load: body kind 3 at (8.7 + 0.02 t', -4.2, 12.6 + 0.3 s), its axis tilted
//     tilt = 37 + 2 sin(0.3 t) deg from the horizontal and turned 20 deg about z; clearance
//     2.437 + 0.1 s m; speed 0.083 + 0.01 c + 0.002 (n mod 10) m/s for the n-th state sent (a
//     figure that steps at least 2 mm/s from each state to the next, so that no two neighbours
//     read alike); 4.2 % on supports;
//     wind (-4.1 + 0.5 s, -6.05, 0.1) m/s; clearances: the load 4.56 m from steel/1234 (column),
//     the main hook 6.54 + 0.1 s m and rope 7.89 m from steel, the tail boom 2.71 m from
//     main/boom (warning); one active alarm: LMI warning on the tail.
#include <ifaddrs.h>
#include <net/if.h>

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/publisher.h"

namespace {

using namespace rig::transport;

constexpr double kDeg = M_PI / 180.0;
constexpr double kTonne_n = 9.80665e3;  // one tonne's weight at standard gravity
constexpr int64_t kBootId = 0x5eedf00d;

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }  // a test's SIGINT (ignored by default in a background job)

[[noreturn]] void Usage(const std::string& why) {
  std::fprintf(stderr, "rig-figures-feed: %s (see the header of tests/integration/figures_feed.cc)\n", why.c_str());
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

struct CraneShape {
  double base[3], slew_rad, boom_rad, radius_m, rope_m;
};

// Joints and the geometry they give (tip, hook) of one crane.
void Place(const CraneShape& s, crane_msgs::lcmt_crane_state* c) {
  c->slew_rad = s.slew_rad;
  c->boom_angle_rad = s.boom_rad;
  c->luff_rad = M_PI / 2 - s.boom_rad;
  c->working_radius_m = s.radius_m;
  c->rope_length_m = s.rope_m;
  for (int i = 0; i < 3; ++i) c->base_world_m[i] = s.base[i];
  c->boom_tip_world_m[0] = s.base[0] + s.radius_m * std::cos(s.slew_rad);
  c->boom_tip_world_m[1] = s.base[1] + s.radius_m * std::sin(s.slew_rad);
  c->boom_tip_world_m[2] = 2.0 + 60.0 * std::sin(s.boom_rad);
  c->hook_world_m[0] = c->boom_tip_world_m[0] + 0.35;
  c->hook_world_m[1] = c->boom_tip_world_m[1];
  c->hook_world_m[2] = c->boom_tip_world_m[2] - s.rope_m - 1.1;
}

crane_msgs::lcmt_clearance Clearance(const char* part, int crane, const char* nearest, int kind, double distance_m,
                                     int level) {
  crane_msgs::lcmt_clearance c{};
  c.part = part;
  c.crane_index = static_cast<int8_t>(crane);
  c.nearest = nearest;
  c.nearest_kind = static_cast<int8_t>(kind);
  c.distance_m = distance_m;
  c.level = static_cast<int8_t>(level);
  return c;
}

// The n-th world state sent, at sim time t.
crane_msgs::lcmt_world_state WorldAt(int64_t n, double t, double start_s, const std::string& session_id) {
  const double s = std::sin(t), c = std::cos(t);
  crane_msgs::lcmt_world_state w{};
  w.utime = std::llround(t * 1e6);
  w.step = std::llround(t * 1e3);
  w.real_time_factor = 1.0;
  w.run_state = 0;
  w.session_id = session_id;
  w.boot_id = kBootId;
  w.epoch = 0;

  crane_msgs::lcmt_crane_state main{};
  main.utime = w.utime;
  main.name = "main";
  main.crane_index = 0;
  Place({{29.5, 0.0, 0.0}, (178.0 + 0.6 * s) * kDeg, (76.02 + 0.05 * s) * kDeg, 16.0 + 0.2 * c,
         25.709 + 0.3 * std::sin(0.5 * t)},
        &main);
  main.travel_m = 1.234;
  main.slew_rate_rad_s = 0.004;
  main.luff_rate_rad_s = -0.0011;
  main.rope_rate_m_s = -0.0523;
  main.hook_load_n = (61.37 + 0.8 * std::sin(2.0 * t)) * kTonne_n;
  main.rated_capacity_n = 96.4 * kTonne_n;
  main.capacity_pct = 63.2 + 0.3 * s;
  main.dynamic_capacity_pct = 100.0 * main.hook_load_n / main.rated_capacity_n;
  main.lmi_rated = 1;
  main.lmi_state = 0;
  main.tandem_ok = 1;
  main.cable_angle_rad = (1.91 + 0.1 * c) * kDeg;
  main.rigging_attached = 2;
  main.sling_tension_n[0] = 0.48 * main.hook_load_n;
  main.sling_tension_n[1] = 0.47 * main.hook_load_n;
  main.control_state = 0;
  main.owner_station = "station-a";

  crane_msgs::lcmt_crane_state tail{};
  tail.utime = w.utime;
  tail.name = "tail";
  tail.crane_index = 1;
  tail.travel_m = 12.36 + 0.05 * (t - start_s);
  Place({{-26.0 + tail.travel_m, 0.0, 0.0}, (-41.0 - 0.4 * s) * kDeg, 64.5 * kDeg, 12.8 + 0.1 * s, 30.497 - 0.2 * c},
        &tail);
  tail.travel_rate_m_s = 0.05;
  tail.rope_rate_m_s = -0.034;
  tail.hook_load_n = (58.9 - 0.6 * c) * kTonne_n;
  tail.rated_capacity_n = 66.0 * kTonne_n;
  tail.capacity_pct = 91.3 + 0.2 * c;
  tail.dynamic_capacity_pct = 100.0 * tail.hook_load_n / tail.rated_capacity_n;
  tail.lmi_rated = 1;
  tail.lmi_state = 1;
  tail.tandem_ok = 0;
  tail.cable_angle_rad = 0.8 * kDeg;
  tail.rigging_attached = 1;
  tail.sling_tension_n[0] = tail.hook_load_n;
  tail.control_state = 0;
  tail.owner_station = "station-b";
  w.cranes = {main, tail};
  w.num_cranes = 2;

  // The load: its axis (body z) tilted from the vertical by 90 deg - tilt about y, then turned
  // 20 deg about z: q = q_z(20 deg) q_y(90 deg - tilt).
  const double tilt = (37.0 + 2.0 * std::sin(0.3 * t)) * kDeg;
  const double a = 0.5 * (M_PI / 2 - tilt), b = 0.5 * 20.0 * kDeg;
  crane_msgs::lcmt_body_pose load{};
  load.id = 0;
  load.kind = 3;
  load.crane_index = -1;
  load.position_m[0] = static_cast<float>(8.7 + 0.02 * (t - start_s));
  load.position_m[1] = -4.2f;
  load.position_m[2] = static_cast<float>(12.6 + 0.3 * s);
  load.quaternion_wxyz[0] = static_cast<float>(std::cos(b) * std::cos(a));
  load.quaternion_wxyz[1] = static_cast<float>(-std::sin(b) * std::sin(a));
  load.quaternion_wxyz[2] = static_cast<float>(std::cos(b) * std::sin(a));
  load.quaternion_wxyz[3] = static_cast<float>(std::sin(b) * std::cos(a));
  w.bodies = {load};
  w.num_bodies = 1;
  w.load_tilt_rad = tilt;
  for (int i = 0; i < 3; ++i) w.load_cog_world_m[i] = load.position_m[i];
  w.load_speed_m_s = 0.083 + 0.01 * c + 0.002 * static_cast<double>(n % 10);
  w.load_clearance_m = 2.437 + 0.1 * s;
  w.load_supported_fraction = 0.042;
  w.wind_world_m_s[0] = -4.1 + 0.5 * s;
  w.wind_world_m_s[1] = -6.05;
  w.wind_world_m_s[2] = 0.1;

  crane_msgs::lcmt_alarm warning{};
  warning.utime = std::llround((start_s + 0.5) * 1e6);
  warning.code = 1;
  warning.severity = 1;
  warning.crane_index = 1;
  warning.value = static_cast<float>(tail.capacity_pct);
  warning.text = "tail LMI warning: 91 % of chart";
  w.alarms = {warning};
  w.num_alarms = 1;
  w.clearances = {Clearance("load", -1, "steel/1234 (column)", 1, 4.56, 0),
                  Clearance("main/hook", 0, "steel/88 (beam)", 1, 6.54 + 0.1 * s, 0),
                  Clearance("main/rope", 0, "steel/88 (beam)", 1, 7.89, 0),
                  Clearance("tail/boom", 1, "main/boom", 2, 2.71, 1)};
  w.num_clearances = static_cast<int8_t>(w.clearances.size());
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  std::string roster_file, key_file, url;
  double seconds = 4.0, hz = 30.0, start_s = 120.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) Usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--roster") roster_file = next();
    else if (a == "--key") key_file = next();
    else if (a == "--lcm-url") url = next();
    else if (a == "--seconds") seconds = std::atof(next().c_str());
    else if (a == "--hz") hz = std::atof(next().c_str());
    else if (a == "--start-s") start_s = std::atof(next().c_str());
    else Usage("unknown argument '" + a + "'");
  }
  if (roster_file.empty() || key_file.empty() || url.empty()) Usage("--roster, --key and --lcm-url are required");
  if (!(seconds > 0 && seconds <= 60) || !(hz > 0 && hz <= 100)) Usage("--seconds in (0, 60], --hz in (0, 100]");
  if (NonLoopbackUp()) {
    std::fprintf(stderr, "rig-figures-feed: a non-loopback interface is up: run me in a private network namespace\n");
    return 1;
  }
  try {
    const SessionIdentity identity = LoadSessionIdentity(roster_file, key_file);
    lcm::LCM lcm(ResolveLcmUrl(url));
    if (!lcm.good()) {
      std::fprintf(stderr, "rig-figures-feed: cannot open LCM at %s\n", url.c_str());
      return 1;
    }
    Publisher publisher(&lcm, std::make_unique<Signer>(*identity.roster, identity.key));
    const auto start = std::chrono::steady_clock::now();
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    const int64_t count = std::llround(seconds * hz);
    int64_t n = 0;
    for (; n < count && !g_stop.load(); ++n) {
      const double t = start_s + static_cast<double>(n) / hz;
      if (!publisher.Publish(kWorldStateChannel, WorldAt(n, t, start_s, identity.roster->session_id))) {
        std::fprintf(stderr, "rig-figures-feed: publishing world state %lld failed\n", static_cast<long long>(n));
        return 1;
      }
      std::this_thread::sleep_until(start + std::chrono::microseconds(std::llround((n + 1) * 1e6 / hz)));
    }
    std::printf("rig-figures-feed: %lld world states from sim %.3f s%s\n", static_cast<long long>(n), start_s,
                g_stop.load() ? " (stopped by a signal)" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig-figures-feed: %s\n", e.what());
    return 1;
  }
  return 0;
}
