#include "physics/suspension.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rig::physics {
namespace {

constexpr double kBeadRadius_m = 0.15;
constexpr double kMinBeadMass_kg = 1e-3;
constexpr double kBoomRadius_m = 0.6;
constexpr int kBoomSegments = 4;

Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

void SetRotation(dBodyID body, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0.0;
  }
  dBodySetRotation(body, m);
}

void SetGeomRotation(dGeomID geom, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0.0;
  }
  dGeomSetRotation(geom, m);
}

// Rotation whose z axis is `axis` (unit).
Eigen::Matrix3d FrameFromZ(const Eigen::Vector3d& axis) {
  Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  Eigen::Vector3d x = helper.cross(axis).normalized();
  Eigen::Vector3d y = axis.cross(x);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = axis;
  return r;
}

void SetBoxMass(dBodyID body, double mass_kg, const Eigen::Vector3d& size_m) {
  dMass m;
  dMassSetBoxTotal(&m, std::max(mass_kg, kMinBeadMass_kg), size_m.x(), size_m.y(), size_m.z());
  dBodySetMass(body, &m);
}

}  // namespace

Suspension::Suspension(const Scenario& scenario, const std::vector<Eigen::Vector3d>& tips_world_m,
                       const std::vector<double>& rope_lengths_m, BroadPhase broad_phase)
    : scenario_(scenario) {
  if (tips_world_m.size() != scenario.cranes.size() || rope_lengths_m.size() != scenario.cranes.size()) {
    throw std::invalid_argument("Suspension: one boom tip and rope length per crane required");
  }
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -scenario.sim.gravity_m_s2);
  dWorldSetERP(world_, scenario.sim.erp);
  dWorldSetCFM(world_, scenario.sim.cfm);
  dWorldSetAutoDisableFlag(world_, 0);
  moving_space_ = dSimpleSpaceCreate(nullptr);
  site_space_ = dSimpleSpaceCreate(nullptr);
  contact_group_ = dJointGroupCreate(0);
  steel_ = std::make_unique<SteelCollisionSet>(scenario.steel, broad_phase);

  BuildSite();
  BuildLoad();
  rigs_.resize(scenario.cranes.size());
  for (size_t i = 0; i < scenario.cranes.size(); ++i) {
    BuildCrane(static_cast<int>(i), scenario.cranes[i], tips_world_m[i], rope_lengths_m[i]);
  }
}

Suspension::~Suspension() {
  dJointGroupDestroy(contact_group_);
  steel_.reset();
  dSpaceDestroy(moving_space_);  // destroys the geoms it holds (cleanup mode on by default)
  dSpaceDestroy(site_space_);
  dWorldDestroy(world_);
}

void Suspension::BuildSite() {
  site_tags_.reserve(2 + scenario_.saddles.size());
  site_tags_.push_back({GeomKind::kGround, -1, 0});
  dGeomID ground = dCreatePlane(site_space_, 0, 0, 1, 0);
  dGeomSetData(ground, &site_tags_.back());
  for (size_t i = 0; i < scenario_.saddles.size(); ++i) {
    const BoxSite& s = scenario_.saddles[i];
    site_tags_.push_back({GeomKind::kSaddle, -1, static_cast<int32_t>(i)});
    dGeomID g = dCreateBox(site_space_, s.size_m.x(), s.size_m.y(), s.size_m.z());
    dGeomSetPosition(g, s.center_m.x(), s.center_m.y(), s.center_m.z());
    dGeomSetData(g, &site_tags_.back());
  }
  const BoxSite& f = scenario_.foundation;
  site_tags_.push_back({GeomKind::kFoundation, -1, 0});
  dGeomID g = dCreateBox(site_space_, f.size_m.x(), f.size_m.y(), f.size_m.z());
  dGeomSetPosition(g, f.center_m.x(), f.center_m.y(), f.center_m.z());
  dGeomSetData(g, &site_tags_.back());
}

void Suspension::BuildLoad() {
  const LoadParams& p = scenario_.load;
  load_ = dBodyCreate(world_);
  const double r = 0.5 * p.diameter_m;
  // Thin-walled shell with heads: axial inertia m r^2, transverse m (r^2 / 2 + L^2 / 12).
  dMass m;
  dMassSetZero(&m);
  const double i_axial = p.mass_kg * r * r;
  const double i_trans = p.mass_kg * (0.5 * r * r + p.length_m * p.length_m / 12.0);
  dMassSetParameters(&m, p.mass_kg, 0, 0, 0, i_trans, i_trans, i_axial, 0, 0, 0);
  dBodySetMass(load_, &m);
  const Eigen::Matrix3d rot = InitialLoadRotation(p);
  // The body origin is the centre of mass; the cylinder geom sits at -cog in the body frame.
  const Eigen::Vector3d cog_world = p.initial_position_m + rot * p.cog_load_m;
  dBodySetPosition(load_, cog_world.x(), cog_world.y(), cog_world.z());
  SetRotation(load_, rot);
  load_tag_ = {GeomKind::kLoad, -1, 0};
  dGeomID g = dCreateCylinder(moving_space_, r, p.length_m);
  dGeomSetBody(g, load_);
  dGeomSetOffsetPosition(g, -p.cog_load_m.x(), -p.cog_load_m.y(), -p.cog_load_m.z());
  dGeomSetData(g, &load_tag_);
  bodies_.push_back({load_, BodyKind::kLoad, -1});
}

void Suspension::BuildCrane(int index, const CraneSetup& setup, const Eigen::Vector3d& tip,
                            double rope_length_m) {
  CraneRig& rig = rigs_[index];
  const int pieces = std::max(1, scenario_.sim.rope_pieces);
  const RiggingParams& rp = setup.rigging;
  rig.tags.reserve(pieces + 2 + kBoomSegments);  // stable addresses for dGeomSetData
  rig.rope_length_m = rope_length_m;
  rig.hook_half_height_m = 0.5 * rp.hook_block_size_m.z();
  const double link = rope_length_m / (pieces + 1);

  rig.tip = dBodyCreate(world_);
  dBodySetKinematic(rig.tip);
  dBodySetPosition(rig.tip, tip.x(), tip.y(), tip.z());

  const double bead_mass = std::max(kMinBeadMass_kg, setup.crane.rope_mass_kg_per_m * rope_length_m / pieces);
  for (int k = 0; k < pieces; ++k) {
    dBodyID bead = dBodyCreate(world_);
    dMass m;
    dMassSetSphereTotal(&m, bead_mass, kBeadRadius_m);
    dBodySetMass(bead, &m);
    const Eigen::Vector3d p = tip - (k + 1) * link * Eigen::Vector3d::UnitZ();
    dBodySetPosition(bead, p.x(), p.y(), p.z());
    rig.tags.push_back({GeomKind::kRopePiece, static_cast<int8_t>(index), k});
    dGeomID g = dCreateSphere(moving_space_, kBeadRadius_m);
    dGeomSetBody(g, bead);
    dGeomSetData(g, &rig.tags.back());
    rig.beads.push_back(bead);
    bodies_.push_back({bead, BodyKind::kRopePiece, static_cast<int8_t>(index)});
  }

  rig.hook = dBodyCreate(world_);
  SetBoxMass(rig.hook, setup.crane.hook_block_mass_kg, rp.hook_block_size_m);
  const Eigen::Vector3d hook_top = tip - rope_length_m * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d hook_center = hook_top - rig.hook_half_height_m * Eigen::Vector3d::UnitZ();
  dBodySetPosition(rig.hook, hook_center.x(), hook_center.y(), hook_center.z());
  rig.tags.push_back({GeomKind::kHookBlock, static_cast<int8_t>(index), 0});
  dGeomID hook_geom = dCreateBox(moving_space_, rp.hook_block_size_m.x(), rp.hook_block_size_m.y(),
                                 rp.hook_block_size_m.z());
  dGeomSetBody(hook_geom, rig.hook);
  dGeomSetData(hook_geom, &rig.tags.back());
  bodies_.push_back({rig.hook, BodyKind::kHookBlock, static_cast<int8_t>(index)});

  // Rope links, top to bottom. body 1 is always the lower body so feedback f1 is the pull on it.
  for (int k = 0; k <= pieces; ++k) {
    dBodyID lower = k < pieces ? rig.beads[k] : rig.hook;
    dBodyID upper = k == 0 ? rig.tip : rig.beads[k - 1];
    dJointID j = dJointCreateDBall(world_, nullptr);
    dJointAttach(j, lower, upper);
    const Eigen::Vector3d a1 = k < pieces ? Position_m(lower) : hook_top;
    const Eigen::Vector3d a2 = Position_m(upper);
    dJointSetDBallAnchor1(j, a1.x(), a1.y(), a1.z());
    dJointSetDBallAnchor2(j, a2.x(), a2.y(), a2.z());
    dJointSetDBallDistance(j, link);
    rig.rope_links.push_back(j);
  }
  dJointSetFeedback(rig.rope_links[0], &rig.top_feedback);

  // Lugs this crane ties to.
  for (const std::string& lug : rp.lugs) {
    auto it = std::find_if(scenario_.load.lugs.begin(), scenario_.load.lugs.end(),
                           [&](const Lug& l) { return l.name == lug; });
    if (it == scenario_.load.lugs.end()) {
      throw std::invalid_argument("crane '" + setup.crane.name + "': unknown lug '" + lug + "'");
    }
    rig.lug_index.push_back(static_cast<int>(it - scenario_.load.lugs.begin()));
  }
  const int slings = static_cast<int>(rig.lug_index.size());
  rig.slings.assign(slings, nullptr);
  rig.sling_length_m.assign(slings, rp.sling_length_m);
  rig.sling_feedback.assign(slings, dJointFeedback{});

  const Eigen::Vector3d hook_bottom = hook_center - rig.hook_half_height_m * Eigen::Vector3d::UnitZ();
  if (rp.spreader_length_m > 0.0) {
    rig.spreader = dBodyCreate(world_);
    const Eigen::Vector3d size(rp.spreader_length_m, rp.spreader_section_m, rp.spreader_section_m);
    SetBoxMass(rig.spreader, rp.spreader_mass_kg, size);
    const Eigen::Vector3d center = hook_bottom - 0.5 * rp.spreader_section_m * Eigen::Vector3d::UnitZ();
    dBodySetPosition(rig.spreader, center.x(), center.y(), center.z());
    // Turn the bar toward its lugs: body x along the horizontal line between the first two.
    double yaw = 0.0;
    if (slings >= 2) {
      const Eigen::Vector3d d = LugWorld_m(rig.lug_index[1]) - LugWorld_m(rig.lug_index[0]);
      yaw = std::atan2(d.y(), d.x());
    }
    SetRotation(rig.spreader, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    rig.tags.push_back({GeomKind::kSpreader, static_cast<int8_t>(index), 0});
    dGeomID g = dCreateBox(moving_space_, size.x(), size.y(), size.z());
    dGeomSetBody(g, rig.spreader);
    dGeomSetData(g, &rig.tags.back());
    bodies_.push_back({rig.spreader, BodyKind::kSpreader, static_cast<int8_t>(index)});
    rig.hook_spreader = dJointCreateBall(world_, nullptr);
    dJointAttach(rig.hook_spreader, rig.spreader, rig.hook);
    dJointSetBallAnchor(rig.hook_spreader, hook_bottom.x(), hook_bottom.y(), hook_bottom.z());
    for (int s = 0; s < slings; ++s) {
      const double sign = slings == 1 ? 0.0 : (s == 0 ? -1.0 : 1.0);
      rig.sling_top_body_m.emplace_back(sign * 0.5 * rp.spreader_length_m, 0.0, 0.0);
    }
  } else {
    for (int s = 0; s < slings; ++s) rig.sling_top_body_m.emplace_back(0.0, 0.0, -rig.hook_half_height_m);
  }

  for (int s = 0; s < kBoomSegments; ++s) {
    rig.tags.push_back({GeomKind::kBoom, static_cast<int8_t>(index), s});
    dGeomID g = dCreateCapsule(moving_space_, kBoomRadius_m, 1.0);
    dGeomSetData(g, &rig.tags.back());
    rig.boom_geoms.push_back(g);
  }
}

dBodyID Suspension::SlingTopBody(int crane) const {
  const CraneRig& rig = rigs_[crane];
  return rig.spreader ? rig.spreader : rig.hook;
}

Eigen::Vector3d Suspension::SlingTopWorld_m(int crane, int sling) const {
  const Eigen::Vector3d& local = rigs_[crane].sling_top_body_m[sling];
  dVector3 w;
  dBodyGetRelPointPos(SlingTopBody(crane), local.x(), local.y(), local.z(), w);
  return ToEigen(w);
}

Eigen::Vector3d Suspension::LugWorld_m(int lug_index) const {
  const LoadParams& p = scenario_.load;
  const Eigen::Vector3d local = p.lugs[lug_index].position_load_m - p.cog_load_m;
  dVector3 w;
  dBodyGetRelPointPos(load_, local.x(), local.y(), local.z(), w);
  return ToEigen(w);
}

void Suspension::MakeSling(int crane, int sling, double length_m) {
  CraneRig& rig = rigs_[crane];
  const Eigen::Vector3d lug = LugWorld_m(rig.lug_index[sling]);
  const Eigen::Vector3d top = SlingTopWorld_m(crane, sling);
  dJointID j = dJointCreateDBall(world_, nullptr);
  dJointAttach(j, load_, SlingTopBody(crane));
  dJointSetDBallAnchor1(j, lug.x(), lug.y(), lug.z());
  dJointSetDBallAnchor2(j, top.x(), top.y(), top.z());
  dJointSetDBallDistance(j, length_m);
  dJointSetFeedback(j, &rig.sling_feedback[sling]);
  rig.slings[sling] = j;
  rig.sling_length_m[sling] = length_m;
}

bool Suspension::Tie(int crane, double max_distance_m) {
  CraneRig& rig = rigs_[crane];
  const double rigged = scenario_.cranes[crane].rigging.sling_length_m;
  std::vector<double> lengths;
  for (size_t s = 0; s < rig.slings.size(); ++s) {
    const double d = (LugWorld_m(rig.lug_index[s]) - SlingTopWorld_m(crane, static_cast<int>(s))).norm();
    if (std::abs(d - rigged) > max_distance_m) return false;
    lengths.push_back(d);
  }
  for (size_t s = 0; s < rig.slings.size(); ++s) {
    if (!rig.slings[s]) MakeSling(crane, static_cast<int>(s), lengths[s]);
  }
  return true;
}

void Suspension::Release(int crane) {
  for (dJointID& j : rigs_[crane].slings) {
    if (j) dJointDestroy(j);
    j = nullptr;
  }
}

int Suspension::TiedSlings(int crane) const {
  return static_cast<int>(std::count_if(rigs_[crane].slings.begin(), rigs_[crane].slings.end(),
                                        [](dJointID j) { return j != nullptr; }));
}

std::vector<bool> Suspension::SlingsTied(int crane) const {
  std::vector<bool> tied;
  for (dJointID j : rigs_[crane].slings) tied.push_back(j != nullptr);
  return tied;
}

void Suspension::RestoreSlings(int crane, const std::vector<double>& lengths_m,
                               const std::vector<bool>& tied) {
  // Joints whose tie state is unchanged are kept as they are: recreating one would recompute
  // its body-relative anchors from world positions and change the last bits of the state.
  CraneRig& rig = rigs_[crane];
  for (size_t s = 0; s < rig.slings.size() && s < tied.size(); ++s) {
    const bool now = rig.slings[s] != nullptr;
    if (now && (!tied[s] || rig.sling_length_m[s] != lengths_m[s])) {
      dJointDestroy(rig.slings[s]);
      rig.slings[s] = nullptr;
    }
    if (tied[s] && !rig.slings[s]) MakeSling(crane, static_cast<int>(s), lengths_m[s]);
    rig.sling_length_m[s] = lengths_m[s];
  }
}

void Suspension::SetTipMotion(int crane, const Eigen::Vector3d& tip_next_world_m, double dt_s) {
  const Eigen::Vector3d now = Position_m(rigs_[crane].tip);
  const Eigen::Vector3d v = (tip_next_world_m - now) / dt_s;
  dBodySetLinearVel(rigs_[crane].tip, v.x(), v.y(), v.z());
}

void Suspension::SetBoomLine(int crane, const Eigen::Vector3d& foot_world_m,
                             const Eigen::Vector3d& tip_world_m) {
  const CraneRig& rig = rigs_[crane];
  const Eigen::Vector3d axis = tip_world_m - foot_world_m;
  const double length = axis.norm();
  if (length < 1e-6) return;
  const Eigen::Matrix3d r = FrameFromZ(axis / length);
  const double segment = length / kBoomSegments;
  // The top segment stops short of the sheave so the rope leaving the tip does not touch it.
  for (int s = 0; s < kBoomSegments; ++s) {
    const double start = s * segment, end = (s + 1) * segment - (s + 1 == kBoomSegments ? 1.0 : 0.0);
    const Eigen::Vector3d mid = foot_world_m + axis / length * (0.5 * (start + end));
    dGeomCapsuleSetParams(rig.boom_geoms[s], kBoomRadius_m, std::max(0.1, end - start - 2 * kBoomRadius_m));
    dGeomSetPosition(rig.boom_geoms[s], mid.x(), mid.y(), mid.z());
    SetGeomRotation(rig.boom_geoms[s], r);
  }
}

void Suspension::SetRopeLength(int crane, double length_m) {
  CraneRig& rig = rigs_[crane];
  rig.rope_length_m = length_m;
  const int pieces = static_cast<int>(rig.beads.size());
  const double link = length_m / (pieces + 1);
  for (dJointID j : rig.rope_links) dJointSetDBallDistance(j, link);
  const double bead_mass =
      std::max(kMinBeadMass_kg, scenario_.cranes[crane].crane.rope_mass_kg_per_m * length_m / pieces);
  for (dBodyID bead : rig.beads) {
    dMass m;
    dMassSetSphereTotal(&m, bead_mass, kBeadRadius_m);
    dBodySetMass(bead, &m);
  }
}

void Suspension::ApplyWind() {
  const WindParams& w = scenario_.wind;
  const LoadParams& p = scenario_.load;
  if (w.speed_m_s > 0.0) {
    const Eigen::Vector3d wind(w.speed_m_s * std::cos(w.direction_rad), w.speed_m_s * std::sin(w.direction_rad), 0.0);
    const Eigen::Vector3d rel = wind - ToEigen(dBodyGetLinearVel(load_));
    const Eigen::Vector3d axis = Rotation(load_).col(2);
    const Eigen::Vector3d cross_flow = rel - rel.dot(axis) * axis;
    const Eigen::Vector3d f = 0.5 * w.air_density_kg_m3 * p.drag_coefficient * p.length_m * p.diameter_m *
                              cross_flow.norm() * cross_flow;
    dBodyAddForce(load_, f.x(), f.y(), f.z());
  }
  const double c = scenario_.sim.rope_damping_n_s_m;
  if (c > 0.0) {
    for (const CraneRig& rig : rigs_) {
      for (dBodyID bead : rig.beads) {
        const dReal* v = dBodyGetLinearVel(bead);
        dBodyAddForce(bead, -c * v[0], -c * v[1], -c * v[2]);
      }
    }
  }
}

void Suspension::Step(double dt_s, double time_s, int64_t step) {
  ApplyWind();
  ContactSettings settings{scenario_.sim.contact_mu, scenario_.sim.contact_erp, scenario_.sim.contact_cfm,
                           scenario_.sim.max_contacts_per_pair};
  contacts_.Begin(world_, contact_group_, settings, time_s, step);
  dSpaceCollide(moving_space_, &contacts_, &ContactTracker::NearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(site_space_), reinterpret_cast<dGeomID>(moving_space_), &contacts_,
                 &ContactTracker::NearCallback);
  steel_->CollideWith(moving_space_, &contacts_, &ContactTracker::NearCallback);
  contacts_.End();
  dWorldStep(world_, dt_s);
  dJointGroupEmpty(contact_group_);
  CanonicalizeRotations();
}

namespace {

// Sets q and reports whether ODE kept it bit for bit (q is a fixed point of its normalisation).
bool SetsExactly(dBodyID body, const dQuaternion q) {
  dQuaternion copy = {q[0], q[1], q[2], q[3]};
  dBodySetQuaternion(body, copy);
  const dReal* after = dBodyGetQuaternion(body);
  return after[0] == q[0] && after[1] == q[1] && after[2] == q[2] && after[3] == q[3];
}

}  // namespace

void Suspension::CanonicalizeRotations() {
  // dBodySetQuaternion normalises its argument, and Restore() sets quaternions. For a restore to
  // reproduce the run bit for bit, every quaternion left by a step must be a fixed point of that
  // normalisation. About 15 % of unit quaternions are not (normalising them again cycles in the
  // last bit); a neighbour a few ulps away almost always is (all but 1 in 200,000 random ones).
  // Moving a unit quaternion by 1e-16 is far below anything the physics can feel.
  for (const BodyInfo& b : bodies_) {
    const dReal* q = dBodyGetQuaternion(b.body);
    const dQuaternion start = {q[0], q[1], q[2], q[3]};
    if (SetsExactly(b.body, start)) continue;
    bool found = false;
    for (int k = 0; k < 4 && !found; ++k) {
      for (double toward : {INFINITY, -INFINITY}) {
        dQuaternion t = {start[0], start[1], start[2], start[3]};
        for (int ulp = 0; ulp < 4 && !found; ++ulp) {
          t[k] = std::nextafter(t[k], toward);
          found = SetsExactly(b.body, t);
        }
        if (found) break;
      }
    }
    if (!found) SetsExactly(b.body, start);  // rare: this body restores to within an ulp
  }
}

double Suspension::TopTension_n(int crane) const {
  return ToEigen(rigs_[crane].top_feedback.f1).norm();
}

Eigen::Vector3d Suspension::SlingForceOnLoad_n(int crane, int sling) const {
  const CraneRig& rig = rigs_[crane];
  if (!rig.slings[sling]) return Eigen::Vector3d::Zero();
  return ToEigen(rig.sling_feedback[sling].f1);
}

double Suspension::MaxJointError_m() const {
  double worst = 0.0;
  auto dball = [&](dJointID j) {
    dVector3 a, b;
    dJointGetDBallAnchor1(j, a);
    dJointGetDBallAnchor2(j, b);
    worst = std::max(worst, std::abs((ToEigen(a) - ToEigen(b)).norm() - dJointGetDBallDistance(j)));
  };
  for (const CraneRig& rig : rigs_) {
    for (dJointID j : rig.rope_links) dball(j);
    for (dJointID j : rig.slings) {
      if (j) dball(j);
    }
    if (rig.hook_spreader) {
      dVector3 a, b;
      dJointGetBallAnchor(rig.hook_spreader, a);
      dJointGetBallAnchor2(rig.hook_spreader, b);
      worst = std::max(worst, (ToEigen(a) - ToEigen(b)).norm());
    }
  }
  return worst;
}

bool Suspension::AllFinite() const {
  for (const BodyInfo& b : bodies_) {
    const dReal* p = dBodyGetPosition(b.body);
    const dReal* v = dBodyGetLinearVel(b.body);
    const dReal* w = dBodyGetAngularVel(b.body);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) return false;
    }
  }
  return true;
}

Eigen::Vector3d Suspension::Position_m(dBodyID body) const { return ToEigen(dBodyGetPosition(body)); }

Eigen::Matrix3d Suspension::Rotation(dBodyID body) const {
  const dReal* m = dBodyGetRotation(body);
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m[i * 4 + j];
  }
  return r;
}

double Suspension::load_tilt_rad() const {
  const double z = std::clamp(Rotation(load_)(2, 2), -1.0, 1.0);
  return std::asin(z);
}

std::vector<BodyState> Suspension::SaveBodies() const {
  std::vector<BodyState> out;
  auto save = [&](dBodyID b) {
    BodyState s;
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) {
      s.position[i] = p[i];
      s.linear_velocity[i] = v[i];
      s.angular_velocity[i] = w[i];
    }
    for (int i = 0; i < 4; ++i) s.quaternion[i] = q[i];
    out.push_back(s);
  };
  for (const CraneRig& rig : rigs_) save(rig.tip);
  for (const BodyInfo& b : bodies_) save(b.body);
  return out;
}

void Suspension::RestoreBodies(const std::vector<BodyState>& states) {
  size_t i = 0;
  auto restore = [&](dBodyID b) {
    const BodyState& s = states.at(i++);
    dBodySetPosition(b, s.position[0], s.position[1], s.position[2]);
    dQuaternion q = {s.quaternion[0], s.quaternion[1], s.quaternion[2], s.quaternion[3]};
    dBodySetQuaternion(b, q);
    dBodySetLinearVel(b, s.linear_velocity[0], s.linear_velocity[1], s.linear_velocity[2]);
    dBodySetAngularVel(b, s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2]);
  };
  for (const CraneRig& rig : rigs_) restore(rig.tip);
  for (const BodyInfo& b : bodies_) restore(b.body);
  contacts_.ClearTouching();
}

}  // namespace rig::physics
