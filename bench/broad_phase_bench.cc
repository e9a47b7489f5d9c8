// Broad phase cost: one SteelCollisionSet::CollideWith of a dual-crane rig's ~30 geoms against
// the steel frames of configs/scenes/frame_*.yaml, for each BroadPhase, and the time to build
// each set. Results: bench/RESULTS.md ("Broad phase").
//
//   broad_phase_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <ode/ode.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/rig_config.h"
#include "physics/steel_collision.h"
#include "physics/steel_scene.h"

namespace rig::physics {
namespace {

constexpr BroadPhase kBroadPhases[] = {BroadPhase::kOwnQuadTree, BroadPhase::kOdeQuadTree,
                                       BroadPhase::kOdeHash, BroadPhase::kOdeSimple};
constexpr int kSceneSizes[] = {840, 1937, 2682, 26820};

// The shipped scene configs/scenes/frame_<n>.yaml, read the way the rig reads it.
SteelFrameParams SceneParams(int element_count) {
  return rig::config::LoadSteelFrame(std::string(RIG_SOURCE_DIR) + "/configs/scenes/frame_" +
                                     std::to_string(element_count) + ".yaml");
}

const std::vector<SteelElement>& Scene(int element_count) {
  static std::map<int, std::vector<SteelElement>> scenes;
  auto it = scenes.find(element_count);
  if (it == scenes.end()) {
    it = scenes.emplace(element_count, GenerateSteelFrame(SceneParams(element_count))).first;
  }
  return it->second;
}

void Place(dGeomID geom, const Eigen::Vector3d& position_m) {
  dGeomSetPosition(geom, position_m.x(), position_m.y(), position_m.z());
}

// A capsule (ODE: along local z) from a to b.
void AddSegment(dSpaceID space, const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m,
                double radius_m) {
  const Eigen::Vector3d axis = b_m - a_m;
  dGeomID capsule = dCreateCapsule(space, radius_m, axis.norm());
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  const dQuaternion ode_q = {q.w(), q.x(), q.y(), q.z()};
  dGeomSetQuaternion(capsule, ode_q);
  Place(capsule, 0.5 * (a_m + b_m));
}

// The moving geoms of a tailing lift at the west edge of the frame (x = 40 m): two booms of
// three capsules each, two ropes of 11 small spheres, two hook blocks, two spreader bars and
// a 3 m diameter, 10 m long tank lying along y whose side touches two columns of the frame.
// 33 geoms, no bodies (the broad phase does not look at them).
dSpaceID MakeRig() {
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  const double rig_x_m = 38.5;  // 1.3 m short of the column faces at x = 39.8 m
  const Eigen::Vector3d feet_m[2] = {{15.0, 10.0, 3.0}, {20.0, 15.0, 3.0}};
  const double rope_y_m[2] = {49.0, 57.0};
  for (int crane = 0; crane < 2; ++crane) {
    const Eigen::Vector3d tip_m(rig_x_m, rope_y_m[crane], 36.0);
    for (int segment = 0; segment < 3; ++segment) {
      AddSegment(space, feet_m[crane] + (tip_m - feet_m[crane]) * (segment / 3.0),
                 feet_m[crane] + (tip_m - feet_m[crane]) * ((segment + 1) / 3.0), 0.5);
    }
    for (int piece = 0; piece < 11; ++piece) {
      Place(dCreateSphere(space, 0.1),
            Eigen::Vector3d(rig_x_m, rope_y_m[crane], 35.0 - piece * 1.8));
    }
    Place(dCreateBox(space, 0.8, 0.8, 1.2), Eigen::Vector3d(rig_x_m, rope_y_m[crane], 15.8));
    Place(dCreateBox(space, 0.3, 4.0, 0.3), Eigen::Vector3d(rig_x_m, rope_y_m[crane], 13.0));
  }
  dGeomID tank = dCreateCylinder(space, 1.5, 10.0);
  dMatrix3 rotation;
  dRFromAxisAndAngle(rotation, 1.0, 0.0, 0.0, M_PI / 2);  // local z along world y
  dGeomSetRotation(tank, rotation);
  Place(tank, Eigen::Vector3d(rig_x_m, 53.0, 10.2));
  return space;
}

struct NearData {
  int candidates = 0;
  int contacts = 0;
  dContactGeom contact[8];
};

void Near(void* data, dGeomID moving, dGeomID steel) {
  auto* near = static_cast<NearData*>(data);
  ++near->candidates;
  near->contacts += dCollide(moving, steel, 8, near->contact, sizeof(dContactGeom));
}

void BM_CollideWith(benchmark::State& state, int scene, BroadPhase kind) {
  SteelCollisionSet set(Scene(scene), kind);
  dSpaceID rig = MakeRig();
  NearData near;
  for (auto _ : state) {
    near.candidates = 0;
    near.contacts = 0;
    set.CollideWith(rig, &near, &Near);
    benchmark::DoNotOptimize(near.contacts);
  }
  state.counters["candidates"] = near.candidates;
  state.counters["contacts"] = near.contacts;
  state.counters["moving_geoms"] = dSpaceGetNumGeoms(rig);
  dSpaceDestroy(rig);
}

void BM_Build(benchmark::State& state, int scene, BroadPhase kind) {
  const std::vector<SteelElement>& elements = Scene(scene);
  for (auto _ : state) {
    auto set = std::make_unique<SteelCollisionSet>(elements, kind);
    benchmark::DoNotOptimize(set.get());
    state.PauseTiming();  // destruction is not building
    set.reset();
    state.ResumeTiming();
  }
  state.counters["elements"] = static_cast<double>(elements.size());
}

void RegisterAll() {
  for (int scene : kSceneSizes) {
    for (BroadPhase kind : kBroadPhases) {
      const std::string suffix = "/" + std::to_string(scene) + "/" + BroadPhaseName(kind);
      benchmark::RegisterBenchmark(("CollideWith" + suffix).c_str(), BM_CollideWith, scene, kind)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  for (int scene : kSceneSizes) {
    for (BroadPhase kind : kBroadPhases) {
      const std::string suffix = "/" + std::to_string(scene) + "/" + BroadPhaseName(kind);
      benchmark::RegisterBenchmark(("Build" + suffix).c_str(), BM_Build, scene, kind)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace rig::physics

int main(int argc, char** argv) {
  dInitODE2(0);
  rig::physics::RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  dCloseODE();
  return 0;
}
