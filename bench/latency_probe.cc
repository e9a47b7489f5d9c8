// latency_probe: input -> physics -> world_state latency of a running physics-proc, with the raw
// LCM round trip measured in the same run as the baseline. Run by bench/latency_bench.sh inside a
// private network namespace (never on a real interface).
//
//   latency_probe --roster ROSTER --key STATION.key [--lcm-url URL] [--samples N] [--pings N]
//                 [--crane INDEX] [--timeout-s S] [--raw FILE.csv]
//                 [--frame-log NAME=FILE ...] [--frame-wait-s S]
//     --roster, --key  the session and the operator key the probe drives with (its station id;
//                 the crane must be that operator's); commands are signed, states verified
//     --lcm-url   default udpm://239.255.76.67:7667?ttl=0 (ttl > 1 refused)
//     --samples   input edges to time (default 100: half stick-on, half stick-off)
//     --pings     raw LCM round trips (default 1000)
//     --crane     crane to drive (default 0, main); it must be free: no console may own it
//     --timeout-s give up after S s wall (default 240)
//     --raw       every sample as CSV: kind,latency_ms
//     --frame-log a running render-proc's --frame-log (render-proc/render/frame_log.h), named
//                 NAME in the output; repeatable (up to 8 renderers)
//     --frame-wait-s  after the last input, wait up to S s for every frame log to show it (3)
//     --drive keys --station ID  end to end through an operator console's window instead of
//                 publishing: the probe presses real keys on the X display ($DISPLAY, XTEST, as
//                 a keyboard does) in the window that has the focus, the console of station ID
//                 (which must own nothing yet): C claims, Space held is the dead-man, W / S are
//                 the hoist stick's edges. The console reads them, sends the command and physics
//                 applies it; each input's time is taken just before its key event is sent.
//                 --key is not needed then (the console signs its own commands)
//
// 1. Baseline: one lcm::LCM publishes a 16-byte message on channel "bench_ping"; a second
//    lcm::LCM in the same process (its own socket) receives it; latency = receive - publish on the
//    steady clock. That is LCM's publish -> multicast loopback -> receive path with no physics.
// 2. Input -> world_state: the probe claims the crane and arms it (neutral sticks, dead-man held,
//    commands at 50 Hz as a console sends them). Then, alternately up and down, it steps the hoist
//    stick from 0 to 0.5 (published at once, between the 50 Hz messages, at a random phase
//    within one world-state period after the last world state) and measures the time to
//    the first world_state in which that crane's rope_rate_m_s has left 0; 0.3 s later it steps
//    the stick back to 0 and measures the time to the first world_state whose |rope_rate| grew
//    by less than 0.9 of the previous state's growth (the hoist is still accelerating then).
//    The hoist's acceleration limit makes the rate change on the very next physics step,
//    so the figure is the transport + physics loop + world_state publication delay, not the
//    crane's dynamics; its resolution is one world_state period (60 Hz: 16.7 ms).
// 3. Input -> pixel (with --frame-log): each edge of 2 also keeps the sim utime of that first
//    world state S that shows it. After the run the probe reads each renderer's frame log and
//    takes the first frame presented after the input (present_us > input time, both on the
//    steady clock, CLOCK_MONOTONIC, which all processes of one Linux machine share) whose newest
//    drawn world state is S or later: latency = that frame's present time - input time.
//    "input_to_pixel_at_state_time" is the same with the frame's sampling time >= S's utime
//    (the live view samples one state interval behind the newest state, so this is the frame
//    that shows S fully rather than the first one that blends towards it). Resolution: the
//    present times are exact to ~1 us; the figure includes the frame phase (at a 60 fps cap
//    the frames are 16.7 ms apart) because a trainee sees only presented frames. Not included:
//    the X server copying the image into its framebuffer and the monitor's scan-out.
//    "world_state_to_pixel" (S's arrival at the probe -> that frame) splits into
//    "world_state_to_frame_start" (waiting for the renderer's next frame; slightly negative when
//    the frame began just before S arrived and took it in its packet poll) and "frame_draw"
//    (that frame's start -> present: packets, draw, swap).
// Output: one JSON line on stdout with p50 / p90 / p99 / max of each, in milliseconds.
#include <lcm/lcm-cpp.hpp>
#ifdef RIG_PROBE_XTEST
#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "crane_msgs/lcmt_operator_command.hpp"
#include "render/frame_log.h"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/publisher.h"
#include "transport/subscriber.h"

namespace {

using Clock = std::chrono::steady_clock;

int64_t NowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
}

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Flags {
  std::string lcm_url;
  int samples = 100;
  int pings = 1000;
  int crane = 0;
  std::string roster_file, key_file;
  double timeout_s = 240.0;
  std::string raw_file;
  std::vector<std::pair<std::string, std::string>> frame_logs;  // name, file
  double frame_wait_s = 3.0;
  bool keys = false;    // --drive keys: through a console window's keyboard
  std::string station;  // --station: that console's station id
};

// The stick input of the probe: published as signed commands (the probe is the console), or
// typed as X key events into the focused console window (--drive keys).
class Driver {
 public:
  virtual ~Driver() = default;
  virtual bool Start() = 0;                      // claims the crane and holds the dead-man
  virtual void Hoist(float value) = 0;           // the hoist stick: 0, +x, -x
  virtual void KeepAlive() {}                    // between inputs (the 50 Hz stream)
  virtual void Stop() = 0;                       // hands off: dead-man released, claim released
};

class LcmDriver : public Driver {
 public:
  LcmDriver(rig::transport::Publisher* publisher, const std::string& station, int crane) : publisher_(publisher) {
    cmd_.station_id = station;
    cmd_.crane_index = static_cast<int8_t>(crane);
    cmd_.claim = 1;
    cmd_.dead_man = 1;
  }
  bool Start() override {
    Send();
    return true;
  }
  void Hoist(float value) override {
    cmd_.hoist_up = value;
    Send();
  }
  void KeepAlive() override {
    if (NowUs() >= next_send_us_) Send();
  }
  void Stop() override {
    cmd_.release_claim = 1;
    cmd_.hoist_up = 0.0f;
    Send();
  }

 private:
  void Send() {
    cmd_.utime = WallUs();
    cmd_.sequence = sequence_++;
    publisher_->Publish(rig::transport::kOperatorCommandChannel, cmd_);
    next_send_us_ = NowUs() + 20000;  // 50 Hz
  }
  rig::transport::Publisher* publisher_;
  crane_msgs::lcmt_operator_command cmd_{};
  int64_t sequence_ = WallUs();
  int64_t next_send_us_ = 0;
};

#ifdef RIG_PROBE_XTEST
class KeyDriver : public Driver {
 public:
  ~KeyDriver() override {
    if (display_ != nullptr) XCloseDisplay(display_);
  }
  bool Start() override {
    display_ = XOpenDisplay(nullptr);
    int event = 0, error = 0, major = 0, minor = 0;
    if (display_ == nullptr || !XTestQueryExtension(display_, &event, &error, &major, &minor)) {
      std::fprintf(stderr, "latency_probe: --drive keys needs an X display with XTEST ($DISPLAY)\n");
      return false;
    }
    Tap(XK_c);  // claim
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    Key(XK_space, true);  // the dead-man, held from now on
    return true;
  }
  void Hoist(float value) override {
    if (held_ != 0) Key(held_, false);
    held_ = value > 0 ? XK_w : value < 0 ? XK_s : 0;
    if (held_ != 0) Key(held_, true);
  }
  void Stop() override {
    Hoist(0.0f);
    Key(XK_space, false);
    Tap(XK_x);  // release the claim
  }

 private:
  void Key(KeySym sym, bool down) {
    XTestFakeKeyEvent(display_, XKeysymToKeycode(display_, sym), down ? True : False, CurrentTime);
    XFlush(display_);
  }
  void Tap(KeySym sym) {
    Key(sym, true);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    Key(sym, false);
  }
  Display* display_ = nullptr;
  KeySym held_ = 0;
};
#endif

// One timed input edge: when it was sent, when the first world state showing it arrived at the
// probe, and that state's sim time.
struct Edge {
  int64_t input_us = 0;     // steady clock, just before the input (command or key event) was sent
  int64_t arrived_us = 0;   // steady clock
  int64_t state_utime = 0;  // sim time of the first world state that shows the edge
};

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::ceil(p / 100.0 * v.size())) - (p > 0 ? 1 : 0));
  return v[i];
}

std::string Stats(const char* name, const std::vector<double>& ms) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "\"%s\":{\"n\":%zu,\"p50_ms\":%.3f,\"p90_ms\":%.3f,\"p99_ms\":%.3f,\"max_ms\":%.3f}", name,
                ms.size(), Percentile(ms, 50), Percentile(ms, 90), Percentile(ms, 99),
                ms.empty() ? NAN : *std::max_element(ms.begin(), ms.end()));
  return buf;
}

// Input -> pixel figures of one renderer (milliseconds).
struct PixelFigures {
  std::vector<double> to_pixel_ms;        // input -> first frame whose newest drawn state >= S
  std::vector<double> at_state_time_ms;   // input -> first frame sampled at or after S's sim time
  std::vector<double> state_to_pixel_ms;  // S's arrival at the probe -> that first frame
  // ... split in two: S's arrival -> that frame's start (waiting for the next frame), and the
  // frame's start -> its present time (taking packets, drawing, swapping)
  std::vector<double> state_to_frame_start_ms;
  std::vector<double> frame_draw_ms;
  std::vector<double> frame_interval_ms;  // between consecutive presented frames, during the inputs
  int unmatched = 0;                      // edges no logged frame showed
  int64_t frames = 0;
};

// Matches every edge (time order) with the first frame presented after its input that drew its
// world state. Frames are in present order (one writer, one line per frame). A renderer that
// restarted its interpolation (new physics boot or epoch) would draw smaller utimes again; the
// bench runs one boot and one epoch, so the utimes only grow.
PixelFigures MatchFrames(const std::vector<Edge>& edges, const std::vector<rig::render::FrameRecord>& frames) {
  PixelFigures out;
  out.frames = static_cast<int64_t>(frames.size());
  // Frame intervals while the inputs ran (not the start-up frames before them).
  const int64_t from_us = edges.empty() ? 0 : edges.front().input_us;
  const int64_t to_us = edges.empty() ? 0 : edges.back().input_us + 1000000;
  for (size_t i = 1; i < frames.size(); ++i) {
    if (frames[i - 1].present_us < from_us || frames[i].present_us > to_us) continue;
    out.frame_interval_ms.push_back((frames[i].present_us - frames[i - 1].present_us) / 1000.0);
  }
  size_t after_input = 0;
  for (const Edge& e : edges) {
    while (after_input < frames.size() && frames[after_input].present_us <= e.input_us) ++after_input;
    size_t drawn = after_input;
    while (drawn < frames.size() && frames[drawn].state_utime < e.state_utime) ++drawn;
    if (drawn == frames.size()) {
      ++out.unmatched;
      continue;
    }
    out.to_pixel_ms.push_back((frames[drawn].present_us - e.input_us) / 1000.0);
    out.state_to_pixel_ms.push_back((frames[drawn].present_us - e.arrived_us) / 1000.0);
    out.state_to_frame_start_ms.push_back((frames[drawn].start_us - e.arrived_us) / 1000.0);
    out.frame_draw_ms.push_back((frames[drawn].present_us - frames[drawn].start_us) / 1000.0);
    size_t sampled = drawn;
    while (sampled < frames.size() && frames[sampled].render_utime < e.state_utime) ++sampled;
    if (sampled < frames.size()) out.at_state_time_ms.push_back((frames[sampled].present_us - e.input_us) / 1000.0);
  }
  return out;
}

// Raw handler of the ping baseline: the payload is the publish time.
struct PingReceiver {
  int64_t received_sent_us = -1;
  void OnPing(const lcm::ReceiveBuffer* buffer, const std::string&) {
    if (buffer->data_size >= 8) std::memcpy(&received_sent_us, buffer->data, 8);
  }
};

bool ParseFlags(int argc, char** argv, Flags* f) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "latency_probe: %s needs a value\n", a.c_str());
      return false;
    }
    const char* v = argv[++i];
    if (a == "--lcm-url") f->lcm_url = v;
    else if (a == "--samples") f->samples = std::atoi(v);
    else if (a == "--pings") f->pings = std::atoi(v);
    else if (a == "--crane") f->crane = std::atoi(v);
    else if (a == "--roster") f->roster_file = v;
    else if (a == "--key") f->key_file = v;
    else if (a == "--timeout-s") f->timeout_s = std::atof(v);
    else if (a == "--raw") f->raw_file = v;
    else if (a == "--frame-wait-s") f->frame_wait_s = std::atof(v);
    else if (a == "--station") f->station = v;
    else if (a == "--drive") {
      if (std::strcmp(v, "keys") != 0 && std::strcmp(v, "lcm") != 0) {
        std::fprintf(stderr, "latency_probe: --drive keys|lcm, got '%s'\n", v);
        return false;
      }
      f->keys = std::strcmp(v, "keys") == 0;
    }
    else if (a == "--frame-log") {
      const std::string value = v;
      const size_t eq = value.find('=');
      if (eq == 0 || eq + 1 >= value.size() || f->frame_logs.size() >= 8) {
        std::fprintf(stderr, "latency_probe: --frame-log NAME=FILE (up to 8), got '%s'\n", v);
        return false;
      }
      if (eq == std::string::npos) f->frame_logs.push_back({value, value});
      else f->frame_logs.push_back({value.substr(0, eq), value.substr(eq + 1)});
    } else {
      std::fprintf(stderr, "latency_probe: unknown argument '%s'\n", a.c_str());
      return false;
    }
  }
  if (f->roster_file.empty()) {
    std::fprintf(stderr, "latency_probe: --roster is required (every world state is verified)\n");
    return false;
  }
  if (f->key_file.empty() && !f->keys) {
    std::fprintf(stderr, "latency_probe: --key is required to publish commands (physics verifies every one)\n");
    return false;
  }
  if (f->keys && f->station.empty()) {
    std::fprintf(stderr, "latency_probe: --drive keys needs --station (the console whose window has the focus)\n");
    return false;
  }
#ifndef RIG_PROBE_XTEST
  if (f->keys) {
    std::fprintf(stderr, "latency_probe: built without XTEST (libxtst-dev): --drive keys is not available\n");
    return false;
  }
#endif
  if (f->samples < 2 || f->samples > 100000 || f->pings < 1 || f->pings > 1000000 || f->crane < 0 ||
      f->crane > 7 || !(f->timeout_s > 0) || !(f->frame_wait_s >= 0 && f->frame_wait_s <= 60)) {
    std::fprintf(stderr,
                 "latency_probe: --samples 2..100000, --pings 1..1000000, --crane 0..7, --timeout-s > 0, "
                 "--frame-wait-s 0..60\n");
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  if (!ParseFlags(argc, argv, &flags)) return 2;
  std::string url;
  try {
    url = rig::transport::ResolveLcmUrl(flags.lcm_url);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "latency_probe: %s\n", e.what());
    return 2;
  }
  lcm::LCM lcm(url), echo(url);
  if (!lcm.good() || !echo.good()) {
    std::fprintf(stderr, "latency_probe: cannot open LCM at %s\n", url.c_str());
    return 1;
  }
  const int64_t deadline_us = NowUs() + static_cast<int64_t>(flags.timeout_s * 1e6);
  std::vector<std::pair<std::string, double>> raw;

  // 1. Raw LCM round trip.
  PingReceiver receiver;
  echo.subscribe("bench_ping", &PingReceiver::OnPing, &receiver);
  std::vector<double> ping_ms;
  for (int i = 0; i < flags.pings && NowUs() < deadline_us; ++i) {
    const int64_t sent = NowUs();
    int64_t payload[2] = {sent, i};
    receiver.received_sent_us = -1;
    lcm.publish("bench_ping", payload, sizeof payload);
    while (receiver.received_sent_us != sent && NowUs() - sent < 200000) echo.handleTimeout(50);
    if (receiver.received_sent_us == sent) {
      ping_ms.push_back((NowUs() - sent) / 1000.0);
      raw.push_back({"ping", ping_ms.back()});
    }
    while (NowUs() - sent < 2000) {}  // 2 ms apart: one message in flight at a time
  }

  // 2. Input -> world_state.
  std::shared_ptr<const rig::transport::Roster> roster;
  std::unique_ptr<rig::transport::Publisher> publisher;
  std::string station = flags.station;
  std::unique_ptr<Driver> driver;
  if (flags.keys) {
    roster = std::make_shared<const rig::transport::Roster>(rig::transport::LoadRoster(flags.roster_file));
#ifdef RIG_PROBE_XTEST
    driver = std::make_unique<KeyDriver>();
#endif
  } else {
    const rig::transport::SessionIdentity identity =
        rig::transport::LoadSessionIdentity(flags.roster_file, flags.key_file);
    roster = identity.roster;
    station = identity.key.id;
    publisher = std::make_unique<rig::transport::Publisher>(
        &lcm, std::make_unique<rig::transport::Signer>(*identity.roster, identity.key));
    driver = std::make_unique<LcmDriver>(publisher.get(), station, flags.crane);
  }
  rig::transport::SafeSubscriberOptions subscriber_options = rig::transport::DefaultSafeSubscriberOptions();
  subscriber_options.verifier = std::make_shared<rig::transport::Verifier>(*roster);
  rig::transport::SafeSubscriber subscriber(&lcm, subscriber_options);
  struct Latest {
    bool have = false;
    double rope_rate = 0.0;
    double speed_increment = 0.0;  // |rope_rate| minus that of the previous world state
    int control_state = 1;
    std::string owner;
    int64_t arrived_us = 0;
    int64_t count = 0;
    int64_t utime = 0;  // sim time of the state
  } latest;
  std::vector<double> world_interval_ms;
  subscriber.Subscribe<crane_msgs::lcmt_world_state>(
      rig::transport::kWorldStateChannel,
      [&](const crane_msgs::lcmt_world_state& ws, const lcm::ReceiveBuffer&) {
        for (const auto& c : ws.cranes) {
          if (c.crane_index != flags.crane) continue;
          const int64_t now = NowUs();
          if (latest.have) world_interval_ms.push_back((now - latest.arrived_us) / 1000.0);
          const double increment = latest.have ? std::abs(c.rope_rate_m_s) - std::abs(latest.rope_rate) : 0.0;
          latest = {true, c.rope_rate_m_s, increment, c.control_state, c.owner_station, now, latest.count + 1,
                    ws.utime};
        }
      });
  // Keeps the 50 Hz stream going and handles traffic until `done` or the deadline.
  auto pump_until = [&](auto done, double max_s) {
    const int64_t until = std::min(deadline_us, NowUs() + static_cast<int64_t>(max_s * 1e6));
    while (!done()) {
      if (NowUs() > until) return false;
      driver->KeepAlive();
      subscriber.HandleFor(1);
    }
    return true;
  };
  if (!driver->Start()) return 1;
  if (!pump_until([&] { return latest.have && latest.control_state == 0 && latest.owner == station; }, 20.0)) {
    std::fprintf(stderr, "latency_probe: could not claim and arm crane %d (world state %s, owner '%s')\n", flags.crane,
                 latest.have ? "seen" : "never seen", latest.owner.c_str());
    driver->Stop();  // no key left held on the display
    return 1;
  }
  std::vector<double> on_ms, off_ms;
  std::vector<Edge> edges;  // both kinds, in time order
  float direction = 0.5f;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int64_t> phase_us(0, 16667);  // one world-state period at 60 Hz
  for (int cycle = 0; cycle < flags.samples / 2 && NowUs() < deadline_us; ++cycle) {
    // At rest for at least 100 ms.
    int64_t rest_since = -1;
    if (!pump_until(
            [&] {
              if (std::abs(latest.rope_rate) > 1e-9) rest_since = -1;
              else if (rest_since < 0) rest_since = NowUs();
              return rest_since >= 0 && NowUs() - rest_since > 100000;
            },
            10.0))
      break;
    // The probe wakes on world-state arrivals; an input sent right after one would always wait
    // a whole period. A random delay within one period samples the phase a trainee's input has.
    pump_until([&, until = NowUs() + phase_us(rng)] { return NowUs() >= until; }, 1.0);
    const int64_t seen_before = latest.count;
    const int64_t t_on = NowUs();
    driver->Hoist(direction);
    if (!pump_until([&] { return latest.count > seen_before && std::abs(latest.rope_rate) > 1e-9; }, 2.0)) break;
    on_ms.push_back((latest.arrived_us - t_on) / 1000.0);
    edges.push_back({t_on, latest.arrived_us, latest.utime});
    raw.push_back({"stick_on", on_ms.back()});
    pump_until([&, until = t_on + 300000 + phase_us(rng)] { return NowUs() >= until; }, 1.0);
    // Still accelerating (the stick's target speed takes 0.75 s to reach): each world state
    // adds the same speed increment. The first one that adds clearly less saw the stick off,
    // even if the stick went off late in its period and the speed has not fallen yet.
    const double full_increment = latest.speed_increment;
    const int64_t count_off = latest.count;
    const int64_t t_off = NowUs();
    driver->Hoist(0.0f);
    if (full_increment <= 1e-6) {
      std::fprintf(stderr, "latency_probe: hoist not accelerating before stick-off; skipped\n");
    } else if (!pump_until([&] { return latest.count > count_off && latest.speed_increment < 0.9 * full_increment; },
                           2.0)) {
      break;
    } else {
      off_ms.push_back((latest.arrived_us - t_off) / 1000.0);
      edges.push_back({t_off, latest.arrived_us, latest.utime});
      raw.push_back({"stick_off", off_ms.back()});
    }
    direction = -direction;
    continue;
  }
  // Hands off: release the claim so that the crane is free again.
  driver->Stop();

  // 3. Input -> pixel: every renderer gets up to --frame-wait-s to present the last edge.
  std::vector<PixelFigures> pixels;
  bool pixels_ok = true;
  for (const auto& [name, file] : flags.frame_logs) {
    std::vector<rig::render::FrameRecord> frames;
    std::string error;
    const int64_t wait_until = NowUs() + static_cast<int64_t>(flags.frame_wait_s * 1e6);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      error.clear();
      const bool read = rig::render::ReadFrameLog(file, &frames, &error);
      const bool shown = read && !edges.empty() && !frames.empty() &&
                         frames.back().state_utime >= edges.back().state_utime &&
                         frames.back().present_us > edges.back().input_us;
      if (shown || NowUs() > wait_until) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!error.empty()) {
      std::fprintf(stderr, "latency_probe: %s\n", error.c_str());
      pixels_ok = false;
    }
    pixels.push_back(MatchFrames(edges, frames));
    const PixelFigures& p = pixels.back();
    if (p.to_pixel_ms.size() < 2) pixels_ok = false;
    if (p.unmatched > 0) {
      std::fprintf(stderr, "latency_probe: %s: %d of %zu inputs never shown in %lld frames of %s\n", name.c_str(),
                   p.unmatched, edges.size(), static_cast<long long>(p.frames), file.c_str());
    }
    for (double ms : p.to_pixel_ms) raw.push_back({"pixel:" + name, ms});
    for (double ms : p.at_state_time_ms) raw.push_back({"pixel_at_state_time:" + name, ms});
  }

  if (!flags.raw_file.empty()) {
    if (FILE* f = std::fopen(flags.raw_file.c_str(), "w")) {
      std::fprintf(f, "kind,latency_ms\n");
      for (const auto& [kind, ms] : raw) std::fprintf(f, "%s,%.3f\n", kind.c_str(), ms);
      std::fclose(f);
    }
  }
  std::vector<double> both = on_ms;
  both.insert(both.end(), off_ms.begin(), off_ms.end());
  std::string line = "{" + Stats("lcm_round_trip", ping_ms) + "," + Stats("input_to_world_state", both) + "," +
                     Stats("stick_on", on_ms) + "," + Stats("stick_off", off_ms) + "," +
                     Stats("world_state_interval", world_interval_ms);
  if (!flags.frame_logs.empty()) {
    // One object per figure, keyed by renderer name.
    auto per_renderer = [&](const char* figure, auto member) {
      std::string out = std::string(",\"") + figure + "\":{";
      for (size_t i = 0; i < pixels.size(); ++i) {
        out += (i ? "," : "") + Stats(flags.frame_logs[i].first.c_str(), pixels[i].*member);
      }
      return out + "}";
    };
    line += per_renderer("input_to_pixel", &PixelFigures::to_pixel_ms);
    line += per_renderer("input_to_pixel_at_state_time", &PixelFigures::at_state_time_ms);
    line += per_renderer("world_state_to_pixel", &PixelFigures::state_to_pixel_ms);
    line += per_renderer("world_state_to_frame_start", &PixelFigures::state_to_frame_start_ms);
    line += per_renderer("frame_draw", &PixelFigures::frame_draw_ms);
    line += per_renderer("frame_interval", &PixelFigures::frame_interval_ms);
    line += ",\"pixel_unmatched\":{";
    for (size_t i = 0; i < pixels.size(); ++i) {
      line += (i ? ",\"" : "\"") + flags.frame_logs[i].first + "\":" + std::to_string(pixels[i].unmatched);
    }
    line += "}";
  }
  std::printf("%s}\n", line.c_str());
  return both.size() >= 2 && !ping_ms.empty() && pixels_ok ? 0 : 1;
}
