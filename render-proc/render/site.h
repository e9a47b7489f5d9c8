// The static site as render-proc needs it: crane dimensions, the load's shape, saddles and
// foundation, and the bounds used to frame the orbit camera. Built from the assembled
// scene_description (scene_cache.h); constant until the scene hash changes.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace rig::render {

struct Aabb3f {
  Eigen::Vector3f min_m = Eigen::Vector3f::Constant(1e30f);
  Eigen::Vector3f max_m = Eigen::Vector3f::Constant(-1e30f);

  bool empty() const { return (min_m.array() > max_m.array()).any(); }
  void Extend(const Eigen::Vector3f& p) {
    min_m = min_m.cwiseMin(p);
    max_m = max_m.cwiseMax(p);
  }
  void Extend(const Aabb3f& other) {
    if (other.empty()) {
      return;
    }
    Extend(other.min_m);
    Extend(other.max_m);
  }
  Eigen::Vector3f centre() const { return 0.5f * (min_m + max_m); }
};

// Distance from p to the box (0 inside), m.
float DistanceToAabb(const Aabb3f& box, const Eigen::Vector3f& p);

// One crane's fixed drawing dimensions (lcmt_crane_geometry), metres.
struct CraneDrawParams {
  std::string name;
  float d1_m = 3.0f;  // slew ring height
  float a2_m = 1.5f;  // boom foot offset from the slew axis, toward the boom
  float boom_length_m = 60.0f;
  float track_length_m = 10.0f;
  float track_gauge_m = 8.0f;
  Eigen::Vector3f hook_block_size_m = Eigen::Vector3f(1.0f, 0.8f, 1.6f);  // z = rope axis
  float spreader_length_m = 0.0f;                                         // 0 = none
  float sling_length_m = 3.0f;
};

struct BoxSite {
  Eigen::Vector3f centre_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f size_m = Eigen::Vector3f::Ones();
};

struct SiteInfo {
  std::vector<CraneDrawParams> cranes;  // indexed by crane_index
  float load_length_m = 30.0f;
  float load_diameter_m = 4.5f;
  BoxSite foundation;  // centre of the box (the message gives the top centre)
  std::vector<BoxSite> saddles;
  Aabb3f steel_bounds;
  Aabb3f site_bounds;                                  // steel, foundation, saddles and the crane bases at travel 0
  Eigen::Vector3f centre_m = Eigen::Vector3f::Zero();  // orbit centre
  float radius_m = 50.0f;                              // bounding radius around centre_m

  const CraneDrawParams* Crane(int crane_index) const {
    return crane_index >= 0 && crane_index < static_cast<int>(cranes.size()) ? &cranes[static_cast<size_t>(crane_index)]
                                                                             : nullptr;
  }
};

}  // namespace rig::render
