// world_state publish -> receive latency over real LCM multicast, plain and signed, in one run.
// One process: a publisher sends a real tailing-lift world state at 60 Hz on two channels in
// turn, plain (decoded with SafeDecode) and signed (opened by the Verifier, then SafeDecode);
// two receivers, each on its own LCM instance and thread, time the arrival after decoding.
// Latency = receive time - send time on the same steady clock. Prints one JSON line:
//   {"count": N, "plain": {"p50_ms", "p99_ms", "max_ms"}, "signed": {...}, "p50_ratio": s/p}
// Run it inside a private network namespace (bench/signing_bench.sh does):
//   tools/netns/run_private.sh build/bench/signed_latency [--count 1200]
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "config/rig_config.h"
#include "physics-proc/world_messages.h"
#include "physics/simulation.h"
#include "transport/envelope.h"
#include "transport/keys.h"
#include "transport/subscriber.h"

namespace {

using namespace rig;
using Clock = std::chrono::steady_clock;
constexpr const char* kUrl = "udpm://239.255.76.67:7671?ttl=0";
constexpr const char* kPlainChannel = "bench_world_plain";
constexpr const char* kSignedChannel = "world_state";

int64_t NowUs() { return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count(); }

struct Stats {
  std::mutex mutex;
  std::vector<double> latency_ms;
};

// Receives on `channel` until `stop`; the world state's `step` carries the send time (us).
void Receive(lcm::LCM* lcm, std::shared_ptr<transport::Verifier> verifier, const char* channel, Stats* stats,
             const std::atomic<bool>* stop) {
  transport::SafeSubscriberOptions options = transport::DefaultSafeSubscriberOptions();
  options.verifier = std::move(verifier);
  transport::SafeSubscriber sub(lcm, options);
  sub.Subscribe<crane_msgs::lcmt_world_state>(channel, [&](const crane_msgs::lcmt_world_state& ws, const lcm::ReceiveBuffer&) {
    const double ms = (NowUs() - ws.step) * 1e-3;
    std::lock_guard<std::mutex> lock(stats->mutex);
    stats->latency_ms.push_back(ms);
  });
  while (!stop->load()) sub.HandleFor(20);
}

std::string Describe(std::vector<double> v) {
  if (v.empty()) return "{}";
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))]; };
  char text[160];
  std::snprintf(text, sizeof text, "{\"received\": %zu, \"p50_ms\": %.3f, \"p99_ms\": %.3f, \"max_ms\": %.3f}", v.size(),
                at(0.5), at(0.99), v.back());
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 1200;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--count") count = std::atoi(argv[i + 1]);
  }
  const transport::MemberKey physics = transport::GenerateKey("physics");
  transport::Roster roster;
  roster.session_id = transport::RandomSessionId();
  roster.lcm_url = kUrl;
  roster.members = {{"physics", transport::Role::kPhysics, "", physics.public_key()}};
  const physics::Scenario scenario = config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
  physics::Simulation sim(scenario);
  sim.Tie(0);
  sim.Tie(1);
  for (int i = 0; i < 100; ++i) sim.Step();
  crane_msgs::lcmt_world_state world = physics_proc::MakeWorldState(sim, 1.0, 0, {}, {}, {roster.session_id, 1, 0});

  lcm::LCM out(kUrl), in_plain(kUrl), in_signed(kUrl);
  if (!out.good() || !in_plain.good() || !in_signed.good()) {
    std::fprintf(stderr, "signed_latency: no LCM at %s (run it in tools/netns/run_private.sh)\n", kUrl);
    return 1;
  }
  Stats plain, signed_;
  std::atomic<bool> stop{false};
  std::thread rp(Receive, &in_plain, nullptr, kPlainChannel, &plain, &stop);
  std::thread rs(Receive, &in_signed, std::make_shared<transport::Verifier>(roster), kSignedChannel, &signed_, &stop);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  transport::Signer signer(roster, physics);
  std::vector<uint8_t> bytes(static_cast<size_t>(world.getEncodedSize()));
  auto next = Clock::now();
  for (int i = 0; i < 2 * count; ++i) {
    next += std::chrono::microseconds(1000000 / 120);  // 60 Hz per channel, interleaved
    std::this_thread::sleep_until(next);
    world.step = NowUs();
    if (i % 2 == 0) {
      world.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      out.publish(kPlainChannel, bytes.data(), static_cast<unsigned>(bytes.size()));
    } else {
      const std::vector<uint8_t>* sealed = nullptr;
      signer.Seal(kSignedChannel, world, 0, &sealed);
      out.publish(kSignedChannel, sealed->data(), static_cast<unsigned>(sealed->size()));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  stop = true;
  rp.join();
  rs.join();
  std::vector<double> p = plain.latency_ms, s = signed_.latency_ms;
  std::sort(p.begin(), p.end());
  std::sort(s.begin(), s.end());
  const double ratio = p.empty() || s.empty() ? 0.0 : s[s.size() / 2] / p[p.size() / 2];
  std::printf("{\"count\": %d, \"world_state_bytes\": %zu, \"plain\": %s, \"signed\": %s, \"p50_ratio\": %.3f}\n", count,
              bytes.size(), Describe(p).c_str(), Describe(s).c_str(), ratio);
  return 0;
}
