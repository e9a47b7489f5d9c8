// Contact generation and collision events.
//
// Every step the near callbacks turn touching geoms into ODE contact joints (physical reaction)
// and report clashes as events: a pair that touches now and has not touched during the last
// kEventHoldSteps steps is a new event (a hook scraping along a column chatters in and out of
// contact; that is one event, not fifty). Supports (load on saddles or foundation) and a crane's own slings touching the
// load it carries are contacts, not clashes. Storage is reserved up front: stepping allocates
// only when a scene produces more touching pairs than ever before.
#pragma once

#include <ode/ode.h>

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/geom_tag.h"

namespace rig::physics {

struct CollisionEvent {
  double time_s = 0.0;
  GeomTag a;
  GeomTag b;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // deepest contact point, world
  double depth_m = 0.0;                                  // penetration at first touch
  bool clash = false;                                    // false = support or rigging contact
};

// "main/hook", "steel/1234", "load", ...
std::string DescribeGeom(const GeomTag& tag, const std::vector<std::string>& crane_names);

struct ContactSettings {
  double mu = 0.6;
  double erp = 0.2;
  double cfm = 1e-8;
  int max_contacts_per_pair = 4;
  // Contacts of a rope or sling piece (light beads on tension-only links): soft and damped, so
  // that a line dragged against a member lies on it instead of bouncing off its edges.
  double line_erp = 0.1;
  double line_cfm = 1e-5;
};

class ContactTracker {
 public:
  static constexpr int64_t kEventHoldSteps = 200;

  ContactTracker();

  // Set before each collision pass.
  void Begin(dWorldID world, dJointGroupID group, const ContactSettings& settings, double time_s,
             int64_t step);
  // After the pass: pairs touching now become the reference for the next step.
  void End();

  // The dNearCallback to pass to dSpaceCollide / dSpaceCollide2 / SteelCollisionSet with `this`.
  static void NearCallback(void* self, dGeomID o1, dGeomID o2);

  const std::vector<CollisionEvent>& events() const { return events_; }  // all since start
  int64_t clash_count() const { return clash_count_; }
  int64_t contact_points_last_step() const { return contact_points_; }
  size_t events_seen() const { return events_.size(); }
  // Keeps only the first n events (used when restoring a snapshot).
  void TruncateEvents(size_t n, int64_t clash_count);
  void ClearTouching() { recent_.clear(); }

 private:
  void Handle(dGeomID g1, dGeomID g2);
  // Marks the pair as touching now; returns whether it touched within the hold window.
  bool TouchedRecently(uint64_t key);

  dWorldID world_ = nullptr;
  dJointGroupID group_ = nullptr;
  ContactSettings settings_;
  double time_s_ = 0.0;
  struct Touch {
    uint64_t key;
    int64_t last_step;
  };
  std::vector<Touch> recent_;  // pairs touching within the hold window (few: linear search)
  int64_t step_ = 0;
  std::vector<CollisionEvent> events_;
  int64_t clash_count_ = 0;
  int64_t contact_points_ = 0;
  std::vector<dContact> scratch_;
};

}  // namespace rig::physics
