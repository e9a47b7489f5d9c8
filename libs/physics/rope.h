// Elastic, tension-only links of the suspension (the hoist line's segments and the slings) on
// ODE distance joints, and the air drag on ropes, hook blocks, spreaders and the load.
//
// Spring-damper from a joint (ODE manual, "Soft constraint and constraint force mixing"): ODE
// solves each constraint row as  J v' = -(ERP / h) e - CFM lambda  (lambda: the row's force, N;
// e: the row's error, m; v': velocities after the step of h s). With
//   ERP = h k / (h k + c),   CFM = 1 / (h k + c)
// that is lambda = k (e + h de/dt) + c de/dt: an implicit-Euler spring of stiffness k (N/m) and
// damper c (N s/m) acting along the joint. Statics are exact (e = F / k at rest), and the spring
// is stable for any h; modes much faster than 1 / h are damped, not resolved.
//
// Tension-only: before each step a link whose spring-damper would push (k e + c de/dt <= 0 with
// e = length - rest length) is disabled for that step: a slack rope folds, a slack sling hangs
// and neither pushes. The decision reads only the bodies' state, so a restored state decides the
// same way.
//
// Rigid links (k = 0): the joint keeps the world's ERP and CFM (the model before elastic ropes,
// kept for comparison) and is never disabled.
#pragma once

#include <ode/ode.h>

#include <Eigen/Dense>

namespace rig::physics {

struct ElasticLink {
  dJointID joint = nullptr;  // dJointTypeDBall; body 1 is the lower end (the one pulled up)
  double rest_m = 0.0;       // rest length
  double k_n_m = 0.0;        // axial stiffness; 0 = rigid
  double c_n_s_m = 0.0;      // axial damping
  bool taut = true;          // enabled for the coming step
  dJointFeedback feedback{};  // set by ODE while taut: f1 is the pull on the lower end
};

struct LinkGeometry {
  Eigen::Vector3d lower_m = Eigen::Vector3d::Zero();  // anchor on body 1, world
  Eigen::Vector3d upper_m = Eigen::Vector3d::Zero();  // anchor on body 2, world
  double length_m = 0.0;
  double rate_m_s = 0.0;  // d(length)/dt from the anchors' velocities
};

// Creates the joint (attached lower, upper; anchors in world coordinates) with rest length and
// registers the feedback. `link` must not move in memory afterwards (ODE keeps the address).
void MakeLink(dWorldID world, dBodyID lower, dBodyID upper, const Eigen::Vector3d& lower_anchor_m,
              const Eigen::Vector3d& upper_anchor_m, double rest_m, ElasticLink* link);
// Sets the rest length and, for k > 0, the spring-damper for steps of dt_s.
void SetSpringDamper(ElasticLink* link, double rest_m, double k_n_m, double c_n_s_m, double dt_s);
LinkGeometry Measure(const ElasticLink& link);
// Enables a link that would pull and disables one that would push (elastic links only); `now`
// is Measure(*link) of the present state.
void UpdateTensionOnly(const LinkGeometry& now, ElasticLink* link);
// Tension along the link after the last step, N (0 while slack).
double Tension_n(const ElasticLink& link);
// How far the joint is from its law after the last step, m: for a rigid link |length - rest|;
// for a taut elastic link |e + (c / k) de/dt - T / k| (0 for an exact spring); for a slack one
// the stretch it has (0 while truly slack).
double LawError_m(const ElasticLink& link);
// Energy stored in the spring now, J (0 when rigid or slack).
double SpringEnergy_j(const ElasticLink& link);

// Drag of a cylinder of `length_m` x `diameter_m` along unit `axis` moving at `relative_m_s`
// through the air (body velocity minus wind): the cross-flow component only,
// F = -1/2 rho Cd D L |v_n| v_n (N).
Eigen::Vector3d CylinderCrossflowDrag_n(const Eigen::Vector3d& relative_m_s, const Eigen::Vector3d& axis,
                                        double length_m, double diameter_m, double drag_coefficient,
                                        double air_density_kg_m3);
// Drag of a box (size in its body frame, rotation body -> world) moving at `relative_m_s`: the
// projected area along the motion, |d.x| Sy Sz + |d.y| Sx Sz + |d.z| Sx Sy for the unit
// direction d in the body frame, times 1/2 rho Cd |v| v, against it (N).
Eigen::Vector3d BoxDrag_n(const Eigen::Vector3d& relative_m_s, const Eigen::Matrix3d& rotation,
                          const Eigen::Vector3d& size_m, double drag_coefficient, double air_density_kg_m3);

}  // namespace rig::physics
