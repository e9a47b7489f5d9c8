#include "physics/rope.h"

#include <cmath>

namespace rig::physics {
namespace {

Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Vector3d PointVelocity(dBodyID body, const Eigen::Vector3d& p) {
  if (body == nullptr) return Eigen::Vector3d::Zero();
  dVector3 v;
  dBodyGetPointVel(body, p.x(), p.y(), p.z(), v);
  return ToEigen(v);
}

}  // namespace

void MakeLink(dWorldID world, dBodyID lower, dBodyID upper, const Eigen::Vector3d& lower_anchor_m,
              const Eigen::Vector3d& upper_anchor_m, double rest_m, ElasticLink* link) {
  link->joint = dJointCreateDBall(world, nullptr);
  dJointAttach(link->joint, lower, upper);
  dJointSetDBallAnchor1(link->joint, lower_anchor_m.x(), lower_anchor_m.y(), lower_anchor_m.z());
  dJointSetDBallAnchor2(link->joint, upper_anchor_m.x(), upper_anchor_m.y(), upper_anchor_m.z());
  dJointSetDBallDistance(link->joint, rest_m);
  dJointSetFeedback(link->joint, &link->feedback);
  link->rest_m = rest_m;
  link->taut = true;
}

void SetSpringDamper(ElasticLink* link, double rest_m, double k_n_m, double c_n_s_m, double dt_s) {
  link->rest_m = rest_m;
  dJointSetDBallDistance(link->joint, rest_m);
  if (k_n_m <= 0.0) return;  // rigid: the world's ERP and CFM
  const double hk_plus_c = dt_s * k_n_m + c_n_s_m;
  if (link->k_n_m != k_n_m || link->c_n_s_m != c_n_s_m) {
    dJointSetDBallParam(link->joint, dParamERP, dt_s * k_n_m / hk_plus_c);
    dJointSetDBallParam(link->joint, dParamCFM, 1.0 / hk_plus_c);
  }
  link->k_n_m = k_n_m;
  link->c_n_s_m = c_n_s_m;
}

LinkGeometry Measure(const ElasticLink& link) {
  LinkGeometry g;
  dVector3 a, b;
  dJointGetDBallAnchor1(link.joint, a);
  dJointGetDBallAnchor2(link.joint, b);
  g.lower_m = ToEigen(a);
  g.upper_m = ToEigen(b);
  const Eigen::Vector3d span = g.lower_m - g.upper_m;
  g.length_m = span.norm();
  if (g.length_m > 0.0) {
    const Eigen::Vector3d relative = PointVelocity(dJointGetBody(link.joint, 0), g.lower_m) -
                                     PointVelocity(dJointGetBody(link.joint, 1), g.upper_m);
    g.rate_m_s = relative.dot(span) / g.length_m;
  }
  return g;
}

void UpdateTensionOnly(const LinkGeometry& g, ElasticLink* link) {
  if (link->k_n_m <= 0.0) return;
  const bool pulls = link->k_n_m * (g.length_m - link->rest_m) + link->c_n_s_m * g.rate_m_s > 0.0;
  if (pulls == link->taut) return;
  link->taut = pulls;
  if (pulls) {
    dJointEnable(link->joint);
  } else {
    dJointDisable(link->joint);
    link->feedback = dJointFeedback{};
  }
}

double Tension_n(const ElasticLink& link) {
  if (!link.taut) return 0.0;
  return ToEigen(link.feedback.f1).norm();
}

double LawError_m(const ElasticLink& link) {
  const LinkGeometry g = Measure(link);
  const double e = g.length_m - link.rest_m;
  if (link.k_n_m <= 0.0) return std::abs(e);
  if (!link.taut) return std::max(0.0, e);
  const double tension = g.length_m > 0.0 ? ToEigen(link.feedback.f1).dot(g.upper_m - g.lower_m) / g.length_m : 0.0;
  return std::abs(e + link.c_n_s_m / link.k_n_m * g.rate_m_s - tension / link.k_n_m);
}

double SpringEnergy_j(const ElasticLink& link) {
  if (link.k_n_m <= 0.0 || !link.taut) return 0.0;
  const double e = Measure(link).length_m - link.rest_m;
  return e > 0.0 ? 0.5 * link.k_n_m * e * e : 0.0;
}

Eigen::Vector3d CylinderCrossflowDrag_n(const Eigen::Vector3d& relative_m_s, const Eigen::Vector3d& axis,
                                        double length_m, double diameter_m, double drag_coefficient,
                                        double air_density_kg_m3) {
  const Eigen::Vector3d normal = relative_m_s - relative_m_s.dot(axis) * axis;
  return -0.5 * air_density_kg_m3 * drag_coefficient * diameter_m * length_m * normal.norm() * normal;
}

Eigen::Vector3d BoxDrag_n(const Eigen::Vector3d& relative_m_s, const Eigen::Matrix3d& rotation,
                          const Eigen::Vector3d& size_m, double drag_coefficient, double air_density_kg_m3) {
  const double speed = relative_m_s.norm();
  if (speed == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = rotation.transpose() * relative_m_s / speed;
  const double area = std::abs(d.x()) * size_m.y() * size_m.z() + std::abs(d.y()) * size_m.x() * size_m.z() +
                      std::abs(d.z()) * size_m.x() * size_m.y();
  return -0.5 * air_density_kg_m3 * drag_coefficient * area * speed * relative_m_s;
}

}  // namespace rig::physics
