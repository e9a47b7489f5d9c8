#include "physics/suspension.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rig::physics {
namespace {

constexpr double kBeadRadius_m = 0.15;
constexpr double kMinBeadMass_kg = 1e-3;
constexpr int kBoomSegments = 4;

Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// A bead stands for the rope round one point: the links meet at its centre and its orientation
// means nothing. Its collision capsule reaches half a link from it, so with a small sphere's
// inertia a contact on the capsule spins the bead instead of pushing the line aside (another
// crane's boom passed through the rope). The inertia is 100 times a rod's of one link about its
// end: a contact anywhere on the capsule moves the bead; rotation stays negligible.
void SetBeadMass(dBodyID bead, double mass_kg, double link_m) {
  const double inertia = 100.0 * mass_kg * std::max(link_m, 2.0 * kBeadRadius_m) * std::max(link_m, 2.0 * kBeadRadius_m) / 3.0;
  dMass m;
  dMassSetParameters(&m, mass_kg, 0.0, 0.0, 0.0, inertia, inertia, inertia, 0.0, 0.0, 0.0);
  dBodySetMass(bead, &m);
}

// ODE's row-major 3x4 rotation from an Eigen rotation.
void ToOde(const Eigen::Matrix3d& r, dMatrix3 m) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0.0;
  }
}

void SetRotation(dBodyID body, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  ToOde(r, m);
  dBodySetRotation(body, m);
}

void SetGeomRotation(dGeomID geom, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  ToOde(r, m);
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
    : scenario_(scenario), elastic_(scenario.sim.elastic_rope) {
  const WindParams& w = scenario.wind;
  wind_m_s_ = Eigen::Vector3d(w.speed_m_s * std::cos(w.direction_rad), w.speed_m_s * std::sin(w.direction_rad), 0.0);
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
  rig.tags.reserve(pieces + 3 + kBoomSegments + rp.lugs.size());  // stable addresses for dGeomSetData
  rig.rope_length_m = rope_length_m;
  rig.hook_half_height_m = 0.5 * rp.hook_block_size_m.z();
  rig.tip = dBodyCreate(world_);
  dBodySetKinematic(rig.tip);
  dBodySetPosition(rig.tip, tip.x(), tip.y(), tip.z());
  BuildRope(index, setup, tip, rope_length_m);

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
  rig.slings.assign(slings, ElasticLink{});
  rig.sling_length_m.assign(slings, rp.sling_length_m);
  for (int s = 0; s < slings && elastic_; ++s) {
    rig.tags.push_back({GeomKind::kSling, static_cast<int8_t>(index), s});
    dGeomID g = dCreateCapsule(moving_space_, rp.sling_radius_m, 1.0);
    dGeomSetBody(g, load_);
    dGeomSetData(g, &rig.tags.back());
    dGeomDisable(g);
    rig.sling_geoms.push_back(g);
  }

  const Eigen::Vector3d hook_bottom = Position_m(rig.hook) - rig.hook_half_height_m * Eigen::Vector3d::UnitZ();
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
  // Each line capsule's upper end, which takes its share of a contact (contact.cc).
  for (GeomTag& tag : rig.tags) {
    if (tag.kind == GeomKind::kRopePiece && elastic_) {
      tag.upper_body = tag.index == 0 ? rig.tip : rig.beads[static_cast<size_t>(tag.index - 1)];
    } else if (tag.kind == GeomKind::kSling) {
      tag.upper_body = SlingTopBody(index);
    }
  }
}

void Suspension::BuildRope(int index, const CraneSetup& setup, const Eigen::Vector3d& tip, double rope_length_m) {
  CraneRig& rig = rigs_[index];
  const int pieces = std::max(1, scenario_.sim.rope_pieces);
  const double link = rope_length_m / (pieces + 1);
  const double bead_mass = std::max(kMinBeadMass_kg, setup.crane.rope_mass_kg_per_m * rope_length_m / pieces);
  // The line hangs plumb and at rest: each link stretched by the weight below it over its
  // stiffness (elastic), so that a crane starts without an axial bounce.
  const double k_link = elastic_ ? setup.rope.falls * setup.rope.wire_ea_n / link : 0.0;
  auto stretch = [&](int k) {
    if (k_link <= 0.0) return 0.0;
    const double spreader_kg = setup.rigging.spreader_length_m > 0.0 ? setup.rigging.spreader_mass_kg : 0.0;
    const double below_kg =
        std::max(setup.crane.hook_block_mass_kg, kMinBeadMass_kg) + spreader_kg + (pieces - k) * bead_mass;
    return below_kg * scenario_.sim.gravity_m_s2 / k_link;
  };
  double depth = 0.0;
  for (int k = 0; k < pieces; ++k) {
    dBodyID bead = dBodyCreate(world_);
    SetBeadMass(bead, bead_mass, link);
    depth += link + stretch(k);
    const Eigen::Vector3d p = tip - depth * Eigen::Vector3d::UnitZ();
    dBodySetPosition(bead, p.x(), p.y(), p.z());
    rig.beads.push_back(bead);
    bodies_.push_back({bead, BodyKind::kRopePiece, static_cast<int8_t>(index)});
  }
  const RiggingParams& rp = setup.rigging;
  rig.hook = dBodyCreate(world_);
  SetBoxMass(rig.hook, setup.crane.hook_block_mass_kg, rp.hook_block_size_m);
  depth += link + stretch(pieces);
  const Eigen::Vector3d hook_top = tip - depth * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d hook_center = hook_top - rig.hook_half_height_m * Eigen::Vector3d::UnitZ();
  dBodySetPosition(rig.hook, hook_center.x(), hook_center.y(), hook_center.z());
  rig.tags.push_back({GeomKind::kHookBlock, static_cast<int8_t>(index), 0});
  dGeomID hook_geom = dCreateBox(moving_space_, rp.hook_block_size_m.x(), rp.hook_block_size_m.y(),
                                 rp.hook_block_size_m.z());
  dGeomSetBody(hook_geom, rig.hook);
  dGeomSetData(hook_geom, &rig.tags.back());
  bodies_.push_back({rig.hook, BodyKind::kHookBlock, static_cast<int8_t>(index)});

  // Links top to bottom; body 1 is always the lower body so that feedback f1 is the pull on it.
  rig.rope_links.assign(pieces + 1, ElasticLink{});
  rig.rope_geometry.assign(pieces + 1, LinkGeometry{});
  for (int k = 0; k <= pieces; ++k) {
    dBodyID lower = k < pieces ? rig.beads[k] : rig.hook;
    dBodyID upper = k == 0 ? rig.tip : rig.beads[k - 1];
    MakeLink(world_, lower, upper, k < pieces ? Position_m(lower) : hook_top, Position_m(upper), link,
             &rig.rope_links[k]);
  }
  SetRopeSprings(index);
  // Collision: a capsule along each link (elastic), or a sphere on each bead (rigid, as before).
  for (int k = 0; k < (elastic_ ? pieces + 1 : pieces); ++k) {
    rig.tags.push_back({GeomKind::kRopePiece, static_cast<int8_t>(index), k});
    dGeomID g = elastic_ ? dCreateCapsule(moving_space_, setup.rope.radius_m, link)
                         : dCreateSphere(moving_space_, kBeadRadius_m);
    dGeomSetBody(g, k < pieces ? rig.beads[k] : rig.hook);
    dGeomSetData(g, &rig.tags.back());
    rig.rope_geoms.push_back(g);
  }
}

void Suspension::SetRopeSprings(int crane) {
  CraneRig& rig = rigs_[crane];
  const RopeParams& rope = scenario_.cranes[crane].rope;
  const double rest = rig.rope_length_m / static_cast<double>(rig.rope_links.size());
  // Each of the n + 1 links in series: falls EA / rest, so that the line is falls EA / L.
  const double k = elastic_ ? rope.falls * rope.wire_ea_n / rest : 0.0;
  for (ElasticLink& link : rig.rope_links) {
    SetSpringDamper(&link, rest, k, rope.damping_s * k, scenario_.sim.dt_s);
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
  const RiggingParams& rp = scenario_.cranes[crane].rigging;
  ElasticLink& link = rig.slings[sling];
  MakeLink(world_, load_, SlingTopBody(crane), LugWorld_m(rig.lug_index[sling]), SlingTopWorld_m(crane, sling),
           length_m, &link);
  const double k = elastic_ ? rp.sling_ea_n / length_m : 0.0;
  link.k_n_m = link.c_n_s_m = 0.0;  // a new joint: set its parameters
  SetSpringDamper(&link, length_m, k, rp.sling_damping_s * k, scenario_.sim.dt_s);
  if (elastic_) dGeomEnable(rig.sling_geoms[sling]);
  rig.sling_length_m[sling] = length_m;
}

bool Suspension::Tie(int crane, double max_distance_m) {
  CraneRig& rig = rigs_[crane];
  const double rigged = scenario_.cranes[crane].rigging.sling_length_m;
  std::vector<double> lengths;
  for (size_t s = 0; s < rig.slings.size(); ++s) {
    const double d = (LugWorld_m(rig.lug_index[s]) - SlingTopWorld_m(crane, static_cast<int>(s))).norm();
    if (std::abs(d - rigged) > max_distance_m) return false;
    // An elastic sling keeps its own length: tied with the hook low it hangs slack until the
    // hoist takes it up. A rigid one can only be made at the distance it spans.
    lengths.push_back(elastic_ ? std::max(d, rigged) : d);
  }
  for (size_t s = 0; s < rig.slings.size(); ++s) {
    if (!rig.slings[s].joint) MakeSling(crane, static_cast<int>(s), lengths[s]);
  }
  return true;
}

void Suspension::Release(int crane) {
  CraneRig& rig = rigs_[crane];
  for (size_t s = 0; s < rig.slings.size(); ++s) {
    if (rig.slings[s].joint) dJointDestroy(rig.slings[s].joint);
    rig.slings[s].joint = nullptr;
    if (elastic_) dGeomDisable(rig.sling_geoms[s]);
  }
}

int Suspension::TiedSlings(int crane) const {
  return static_cast<int>(std::count_if(rigs_[crane].slings.begin(), rigs_[crane].slings.end(),
                                        [](const ElasticLink& l) { return l.joint != nullptr; }));
}

std::vector<bool> Suspension::SlingsTied(int crane) const {
  std::vector<bool> tied;
  for (const ElasticLink& l : rigs_[crane].slings) tied.push_back(l.joint != nullptr);
  return tied;
}

void Suspension::RestoreSlings(int crane, const std::vector<double>& lengths_m,
                               const std::vector<bool>& tied) {
  // Joints whose tie state is unchanged are kept as they are: recreating one would recompute
  // its body-relative anchors from world positions and change the last bits of the state.
  CraneRig& rig = rigs_[crane];
  for (size_t s = 0; s < rig.slings.size() && s < tied.size(); ++s) {
    const bool now = rig.slings[s].joint != nullptr;
    if (now && (!tied[s] || rig.sling_length_m[s] != lengths_m[s])) {
      dJointDestroy(rig.slings[s].joint);
      rig.slings[s].joint = nullptr;
      if (elastic_) dGeomDisable(rig.sling_geoms[s]);
    }
    if (tied[s] && !rig.slings[s].joint) MakeSling(crane, static_cast<int>(s), lengths_m[s]);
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
  if (rig.rope_length_m == length_m) return;
  rig.rope_length_m = length_m;
  SetRopeSprings(crane);
  const int pieces = static_cast<int>(rig.beads.size());
  const double bead_mass =
      std::max(kMinBeadMass_kg, scenario_.cranes[crane].crane.rope_mass_kg_per_m * length_m / pieces);
  for (dBodyID bead : rig.beads) SetBeadMass(bead, bead_mass, length_m / (pieces + 1));
}

void Suspension::AddDrag(dBodyID body, const Eigen::Vector3d& force_n, const Eigen::Vector3d& at_world_m) {
  dBodyAddForceAtPos(body, force_n.x(), force_n.y(), force_n.z(), at_world_m.x(), at_world_m.y(), at_world_m.z());
  dVector3 v;
  dBodyGetPointVel(body, at_world_m.x(), at_world_m.y(), at_world_m.z(), v);
  aero_power_w_ += force_n.dot(ToEigen(v));
}

void Suspension::ApplyAero() {
  aero_power_w_ = 0.0;
  const double rho = scenario_.wind.air_density_kg_m3;
  const LoadParams& p = scenario_.load;
  // The load: cross-flow drag on the shell, at its centre of area (the cylinder's centre).
  dVector3 centre;
  dBodyGetRelPointPos(load_, -p.cog_load_m.x(), -p.cog_load_m.y(), -p.cog_load_m.z(), centre);
  dVector3 v;
  dBodyGetRelPointVel(load_, -p.cog_load_m.x(), -p.cog_load_m.y(), -p.cog_load_m.z(), v);
  AddDrag(load_,
          CylinderCrossflowDrag_n(ToEigen(v) - wind_m_s_, Rotation(load_).col(2), p.length_m, p.diameter_m,
                                  p.drag_coefficient, rho),
          ToEigen(centre));
  const double c = scenario_.sim.rope_damping_n_s_m;
  for (size_t i = 0; i < rigs_.size(); ++i) {
    const CraneRig& rig = rigs_[i];
    const CraneSetup& setup = scenario_.cranes[i];
    const double cd = setup.rope.drag_coefficient;
    const Eigen::Vector3d hook = Position_m(rig.hook);
    AddDrag(rig.hook,
            BoxDrag_n(ToEigen(dBodyGetLinearVel(rig.hook)) - wind_m_s_, Rotation(rig.hook),
                      setup.rigging.hook_block_size_m, cd, rho),
            hook);
    if (rig.spreader) {
      const Eigen::Vector3d size(setup.rigging.spreader_length_m, setup.rigging.spreader_section_m,
                                 setup.rigging.spreader_section_m);
      AddDrag(rig.spreader,
              BoxDrag_n(ToEigen(dBodyGetLinearVel(rig.spreader)) - wind_m_s_, Rotation(rig.spreader), size, cd, rho),
              Position_m(rig.spreader));
    }
    // Each segment of the line: cross-flow drag at its middle, half to each dynamic end.
    for (size_t k = 0; k < rig.rope_links.size() && setup.rope.drag_diameter_m > 0.0; ++k) {
      const LinkGeometry& g = rig.rope_geometry[k];
      if (g.length_m <= 0.0) continue;
      dBodyID lower = dJointGetBody(rig.rope_links[k].joint, 0), upper = dJointGetBody(rig.rope_links[k].joint, 1);
      dVector3 vl, vu;
      dBodyGetPointVel(lower, g.lower_m.x(), g.lower_m.y(), g.lower_m.z(), vl);
      dBodyGetPointVel(upper, g.upper_m.x(), g.upper_m.y(), g.upper_m.z(), vu);
      const Eigen::Vector3d relative = 0.5 * (ToEigen(vl) + ToEigen(vu)) - wind_m_s_;
      const Eigen::Vector3d half =
          0.5 * CylinderCrossflowDrag_n(relative, (g.upper_m - g.lower_m) / g.length_m, g.length_m,
                                        setup.rope.drag_diameter_m, cd, rho);
      AddDrag(lower, half, g.lower_m);
      if (!dBodyIsKinematic(upper)) AddDrag(upper, half, g.upper_m);
    }
    for (dBodyID bead : rig.beads) {  // optional extra viscous damping of the beads (tests)
      if (c <= 0.0) break;
      const Eigen::Vector3d f = -c * ToEigen(dBodyGetLinearVel(bead));
      AddDrag(bead, f, Position_m(bead));
    }
  }
}

void Suspension::PlaceCapsule(dGeomID capsule, const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m,
                              double radius_m) {
  const Eigen::Vector3d axis = b_m - a_m;
  const double length = axis.norm();
  if (length < 1e-6) return;
  const Eigen::Vector3d mid = 0.5 * (a_m + b_m);
  dGeomCapsuleSetParams(capsule, radius_m, length);
  dGeomSetOffsetWorldPosition(capsule, mid.x(), mid.y(), mid.z());
  dMatrix3 m;
  ToOde(FrameFromZ(axis / length), m);
  dGeomSetOffsetWorldRotation(capsule, m);
}

void Suspension::PlaceCapsules() {
  if (!elastic_) return;
  for (size_t i = 0; i < rigs_.size(); ++i) {
    const CraneRig& rig = rigs_[i];
    const CraneSetup& setup = scenario_.cranes[i];
    for (size_t k = 0; k < rig.rope_links.size(); ++k) {
      const LinkGeometry& g = rig.rope_geometry[k];
      PlaceCapsule(rig.rope_geoms[k], g.lower_m, g.upper_m, setup.rope.radius_m);
    }
    for (size_t s = 0; s < rig.slings.size(); ++s) {
      if (!rig.slings[s].joint) continue;
      PlaceCapsule(rig.sling_geoms[s], LugWorld_m(rig.lug_index[s]), SlingTopWorld_m(static_cast<int>(i), static_cast<int>(s)),
                   setup.rigging.sling_radius_m);
    }
  }
}

void Suspension::UpdateTautLinks() {
  for (CraneRig& rig : rigs_) {
    // A bead's spin means nothing (its links meet at its centre) but would store the torque of
    // every contact on its capsule as kinetic energy: stop it each step (energy taken out, never
    // put in).
    for (dBodyID bead : rig.beads) dBodySetAngularVel(bead, 0.0, 0.0, 0.0);
    for (size_t k = 0; k < rig.rope_links.size(); ++k) {
      rig.rope_geometry[k] = Measure(rig.rope_links[k]);
      UpdateTensionOnly(rig.rope_geometry[k], &rig.rope_links[k]);
    }
    for (ElasticLink& link : rig.slings) {
      if (link.joint) UpdateTensionOnly(Measure(link), &link);
    }
  }
}

double Suspension::TipWork_j(double dt_s) const {
  // The tip is body 2 of the top link: f2 is the force on it; the tip does -f2 . v on the rope.
  double work = 0.0;
  for (const CraneRig& rig : rigs_) {
    const ElasticLink& top = rig.rope_links[0];
    if (!top.taut) continue;
    work -= ToEigen(top.feedback.f2).dot(ToEigen(dBodyGetLinearVel(rig.tip))) * dt_s;
  }
  return work;
}

double Suspension::MechanicalEnergy_j() const {
  const double g = scenario_.sim.gravity_m_s2;
  double e = 0.0;
  for (const BodyInfo& b : bodies_) {
    dMass m;
    dBodyGetMass(b.body, &m);
    const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(b.body));
    const Eigen::Vector3d w = Rotation(b.body).transpose() * ToEigen(dBodyGetAngularVel(b.body));
    Eigen::Matrix3d inertia;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) inertia(i, j) = m.I[i * 4 + j];
    }
    e += 0.5 * m.mass * v.squaredNorm() + 0.5 * w.dot(inertia * w) + m.mass * g * dBodyGetPosition(b.body)[2];
  }
  for (const CraneRig& rig : rigs_) {
    for (const ElasticLink& link : rig.rope_links) e += SpringEnergy_j(link);
    for (const ElasticLink& link : rig.slings) {
      if (link.joint) e += SpringEnergy_j(link);
    }
  }
  return e;
}

void Suspension::Step(double dt_s, double time_s, int64_t step) {
  UpdateTautLinks();
  PlaceCapsules();
  ApplyAero();
  ContactSettings settings{scenario_.sim.contact_mu, scenario_.sim.contact_erp, scenario_.sim.contact_cfm,
                           scenario_.sim.max_contacts_per_pair};
  // A wire rope on a steel edge: k = 5e6 N/m per contact point (the strands crush and the line
  // bends round the edge), c = 5e4 N s/m (about critical for a few hundred kg of rope piece):
  // as ODE's erp and cfm, erp = h k / (h k + c), cfm = 1 / (h k + c).
  constexpr double kLineContactK_n_m = 5e6, kLineContactC_n_s_m = 5e4;
  settings.line_erp = dt_s * kLineContactK_n_m / (dt_s * kLineContactK_n_m + kLineContactC_n_s_m);
  settings.line_cfm = 1.0 / (dt_s * kLineContactK_n_m + kLineContactC_n_s_m);
  contacts_.Begin(world_, contact_group_, settings, time_s, step);
  dSpaceCollide(moving_space_, &contacts_, &ContactTracker::NearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(site_space_), reinterpret_cast<dGeomID>(moving_space_), &contacts_,
                 &ContactTracker::NearCallback);
  steel_->CollideWith(moving_space_, &contacts_, &ContactTracker::NearCallback);
  contacts_.End();
  dWorldStep(world_, dt_s);
  dJointGroupEmpty(contact_group_);
  CanonicalizeRotations();
  step_input_work_j_ = aero_power_w_ * dt_s + TipWork_j(dt_s);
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

double Suspension::TopTension_n(int crane) const { return Tension_n(rigs_[crane].rope_links[0]); }

Eigen::Vector3d Suspension::SlingForceOnLoad_n(int crane, int sling) const {
  const ElasticLink& link = rigs_[crane].slings[sling];
  if (!link.joint || !link.taut) return Eigen::Vector3d::Zero();
  return ToEigen(link.feedback.f1);
}

double Suspension::SlingTension_n(int crane, int sling) const {
  const ElasticLink& link = rigs_[crane].slings[sling];
  return link.joint ? Tension_n(link) : 0.0;
}

double Suspension::MaxJointError_m() const {
  double worst = 0.0;
  for (const CraneRig& rig : rigs_) {
    for (const ElasticLink& link : rig.rope_links) worst = std::max(worst, LawError_m(link));
    for (const ElasticLink& link : rig.slings) {
      if (link.joint) worst = std::max(worst, LawError_m(link));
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

void Suspension::BodyPose(size_t i, Eigen::Vector3d* position_m, Eigen::Vector4d* quaternion_wxyz) const {
  const dBodyID body = bodies_[i].body;
  const dReal* p = dBodyGetPosition(body);
  const dReal* q = dBodyGetQuaternion(body);
  *position_m = Eigen::Vector3d(p[0], p[1], p[2]);
  *quaternion_wxyz = Eigen::Vector4d(q[0], q[1], q[2], q[3]);
}

}  // namespace rig::physics
