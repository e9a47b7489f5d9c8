// Cost of signing and verifying the rig's messages (libsodium Ed25519, libs/transport/envelope.h),
// next to plain encoding and SafeDecode in the same run. The world state is a real one of the
// shipped tailing lift (2 cranes, 33 bodies), the command a real console's.
//
//   build/bench/signing_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "config/rig_config.h"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "physics-proc/world_messages.h"
#include "physics/simulation.h"
#include "transport/channels.h"
#include "transport/envelope.h"
#include "transport/keys.h"

namespace {

using namespace rig;

struct Fixture {
  transport::MemberKey physics = transport::GenerateKey("physics");
  transport::MemberKey station = transport::GenerateKey("station-a");
  transport::Roster roster;
  crane_msgs::lcmt_world_state world;
  crane_msgs::lcmt_operator_command command{};
  Fixture() {
    roster.session_id = transport::RandomSessionId();
    roster.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
    roster.members = {{"physics", transport::Role::kPhysics, "", physics.public_key()},
                      {"station-a", transport::Role::kOperator, "main", station.public_key()}};
    const physics::Scenario scenario = config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
    physics::Simulation sim(scenario);
    sim.Tie(0);
    sim.Tie(1);
    for (int i = 0; i < 100; ++i) sim.Step();
    world = physics_proc::MakeWorldState(sim, 1.0, 0, {}, {}, {roster.session_id, 1, 0});
    command.station_id = "station-a";
    command.sequence = 1;
    command.dead_man = 1;
    command.claim = 1;
    command.hoist_up = 0.5f;
  }
};

Fixture& F() {
  static Fixture f;
  return f;
}

template <class T>
std::vector<uint8_t> Plain(const T& m) {
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

template <class T>
void BM_EncodePlain(benchmark::State& state, const T& message) {
  for (auto _ : state) benchmark::DoNotOptimize(Plain(message));
  state.counters["bytes"] = static_cast<double>(message.getEncodedSize());
}

template <class T>
void BM_Seal(benchmark::State& state, const T& message, const transport::MemberKey& key, const char* channel) {
  transport::Signer signer(F().roster, key);
  const std::vector<uint8_t>* out = nullptr;
  for (auto _ : state) benchmark::DoNotOptimize(signer.Seal(channel, message, 0, &out));
  state.counters["bytes"] = static_cast<double>(out->size());
}

template <class T>
void BM_OpenAndDecode(benchmark::State& state, const T& message, const transport::MemberKey& key, const char* channel,
                      bool signed_) {
  transport::Signer signer(F().roster, key);
  // A fresh envelope per iteration would measure signing too: seal a stock of them first.
  std::vector<std::vector<uint8_t>> stock;
  for (int i = 0; i < 4096; ++i) {
    const std::vector<uint8_t>* out = nullptr;
    signer.Seal(channel, message, 0, &out);
    stock.push_back(signed_ ? *out : Plain(message));
  }
  transport::VerifierSettings settings;
  settings.good_budget_per_s = 1e12;  // no rate limit here: the cost is what is measured
  settings.max_age_s = 0.0;           // the stock is older than a run may last
  transport::Verifier verifier(F().roster, settings);
  T decoded;
  size_t i = 0;
  int64_t failures = 0;
  for (auto _ : state) {
    if (i > 0 && i % stock.size() == 0) {
      state.PauseTiming();
      verifier = transport::Verifier(F().roster, settings);  // counters start over with the stock
      state.ResumeTiming();
    }
    const std::vector<uint8_t>& bytes = stock[i++ % stock.size()];
    if (signed_) {
      const uint8_t* payload = nullptr;
      int64_t size = 0;
      const transport::RosterMember* sender = nullptr;
      if (verifier.Open(channel, bytes.data(), static_cast<int64_t>(bytes.size()), static_cast<int64_t>(i), &payload,
                        &size, &sender, nullptr) != transport::DecodeError::kOk) {
        ++failures;  // must stay 0: a refused envelope would time the fast path
        continue;
      }
      benchmark::DoNotOptimize(transport::SafeDecode(payload, size, &decoded, nullptr));
    } else {
      benchmark::DoNotOptimize(transport::SafeDecode(bytes.data(), static_cast<int64_t>(bytes.size()), &decoded, nullptr));
    }
  }
  state.counters["refused"] = static_cast<double>(failures);
}

void WorldPlain(benchmark::State& s) { BM_EncodePlain(s, F().world); }
void WorldSeal(benchmark::State& s) { BM_Seal(s, F().world, F().physics, transport::kWorldStateChannel); }
void WorldDecodePlain(benchmark::State& s) {
  BM_OpenAndDecode(s, F().world, F().physics, transport::kWorldStateChannel, false);
}
void WorldVerifyAndDecode(benchmark::State& s) {
  BM_OpenAndDecode(s, F().world, F().physics, transport::kWorldStateChannel, true);
}
void CommandPlain(benchmark::State& s) { BM_EncodePlain(s, F().command); }
void CommandSeal(benchmark::State& s) { BM_Seal(s, F().command, F().station, transport::kOperatorCommandChannel); }
void CommandDecodePlain(benchmark::State& s) {
  BM_OpenAndDecode(s, F().command, F().station, transport::kOperatorCommandChannel, false);
}
void CommandVerifyAndDecode(benchmark::State& s) {
  BM_OpenAndDecode(s, F().command, F().station, transport::kOperatorCommandChannel, true);
}

BENCHMARK(WorldPlain)->Unit(benchmark::kMicrosecond);
BENCHMARK(WorldSeal)->Unit(benchmark::kMicrosecond);
BENCHMARK(WorldDecodePlain)->Unit(benchmark::kMicrosecond);
BENCHMARK(WorldVerifyAndDecode)->Unit(benchmark::kMicrosecond);
BENCHMARK(CommandPlain)->Unit(benchmark::kMicrosecond);
BENCHMARK(CommandSeal)->Unit(benchmark::kMicrosecond);
BENCHMARK(CommandDecodePlain)->Unit(benchmark::kMicrosecond);
BENCHMARK(CommandVerifyAndDecode)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
