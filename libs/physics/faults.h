// Faults an instructor injects that act in the physics (not in a display): wind with gusts,
// hoist brake slip and ground settlement under one crane. Each has its target crane where it
// applies, magnitudes, a start in simulation time and a duration; they are part of the
// simulation's state, so a snapshot restores them and a re-run from the same inputs repeats them.
//
// Models:
// - Wind: a steady speed toward a direction plus a train of discrete "1 - cos" gusts (the shape of
//   the certification gust of EASA CS-25.341 and of IEC 61400-1's operating gust): every
//   gust_period_s the speed rises smoothly by gust_m_s and falls back over gust_length_s,
//   u(t) = U + G (1 - cos(2 pi tau / T_g)) / 2 for tau = (t - start) mod period in [0, T_g), else U.
//   It adds to the scenario's steady wind and acts on the load, ropes, hooks and spreader.
// - Hoist brake slip: while the crane's hoist stick is idle (|stick| < 0.02), held or e-stopped
//   (the brake is what fails), the rope pays out at slip_m_s (the load creeps down); hoisting
//   overrides it; when it ends the brake grips at once.
// - Ground settlement: the crane's base tilts about a horizontal axis through its slew axis at
//   ground level, growing linearly to tilt_rad over ramp_s (at most 0.5 deg/s) and staying when the
//   fault ends; the boom foot and tip move with it (clearances and cable angle see it). The LMI
//   works in the crane's own frame (the joints, the hook relative to the tilted crane): without an
//   inclinometer it does not see the tilt's extra moment.
// - Slew brake failure: while the slew stick is idle (|stick| < 0.02), held or e-stopped, the
//   slew brake only resists with a residual viscous torque c (N m s/rad): the crane turns at
//   omega = Q / c, Q the generalised force of the hoist line's pull on the boom tip about the slew
//   axis (Q = F . d tip / d slew: the moment of the side load about the slew axis), at most the
//   axis speed; when it ends the brake holds at once.
// - Engine stall: the crane loses power; every motion stops at once (the brakes hold) while it
//   acts. physics-proc disarms the crane at the stall: it restarts only once the trainee has
//   brought the controls to neutral with the dead-man held (a neutral-start interlock).
// Station faults live in the same list (so that they are journalled, snapshotted, backtracked and
// shown like the others) but the simulation itself ignores them; physics-proc reads them:
// - LMI sensor failure: the station's load / % capacity reading freezes (mode 0) or reads
//   `factor` times the truth (mode 1); the LMI cut-out and the partner's figures stay true.
// - Link loss: the station's commands are dropped at physics-proc (its watchdog holds the crane).
// - Command latency: the station's drives take effect latency_s later (a stop never waits).
// - Stuck control: one stick of the station reads a fixed value while the crane is armed.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

namespace rig::physics {

enum class FaultKind : int8_t {
  kWind = 1,              // values: speed_m_s, direction_rad (toward, from +x CCW), gust_m_s,
                          //         gust_length_s; gust_period_s in period_s
  kHoistBrakeSlip = 2,    // values[0]: slip_m_s (rope paid out per second while idle)
  kSlewBrake = 3,         // values[0]: residual_n_m_s_rad (resistance of the failed slew brake)
  kLmiSensor = 4,         // station fault: values[0] mode (0 frozen, 1 scaled), values[1] factor
  kLinkLoss = 5,          // station fault: no values
  kCommandLatency = 6,    // station fault: values[0] latency_s (0, 5]
  kStuckControl = 7,      // station fault: values[0] axis (0 travel, 1 slew, 2 luff, 3 hoist),
                          //                values[1] stick value (-1..1)
  kEngineStall = 8,       // no values: every motion of the crane stops while it acts
  kGroundSettlement = 9,  // values: tilt_rad, ramp_s, axis_heading_rad (tilt axis direction)
};

const char* FaultKindName(FaultKind kind);
// Whether `code` is one of FaultKind's values (check before casting a number from a message).
bool IsFaultKind(int code);
// Whether the kind is a station fault (acts at physics-proc, not in the simulation).
bool IsStationFault(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kWind;
  int crane = -1;              // target crane; -1 for the site (wind)
  double start_s = 0.0;        // simulation time it begins
  double duration_s = 0.0;     // how long it lasts; 0 = until cleared
  std::array<double, 4> values{};
  double period_s = 0.0;       // kWind: time between gust starts (0: one gust)
  double cleared_at_s = -1.0;  // set by Simulation::ClearFault; -1 while not cleared

  // Whether the fault acts at simulation time t_s.
  bool ActiveAt(double t_s) const;
};

// Wind speed (m/s) of a kWind fault at t_s, 0 while inactive.
double WindFaultSpeed_m_s(const Fault& fault, double t_s);

// Tilt (rad) of a kGroundSettlement fault at t_s; it stays at its value after the fault is
// cleared or ends (the ground does not come back).
double SettlementTilt_rad(const Fault& fault, double t_s);

// The fault's magnitudes in display units, one short phrase: "12.0 m/s toward 270 deg, gusts
// +18.0 m/s over 8.0 s", "0.050 m/s", "reading frozen", "reading x 1.50", "300 ms", "hoist stick at -0.60",
// "1.50 deg over 20 s"; "" where there is nothing to say (link loss, engine stall).
std::string DescribeFaultValues(const Fault& fault);

// Checks a fault's values; returns "" or what is wrong ("gust_length_s must be > 0").
std::string FaultProblem(const Fault& fault, int crane_count);

}  // namespace rig::physics
