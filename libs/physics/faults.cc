#include "physics/faults.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cmath>

namespace rig::physics {

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kWind: return "wind";
    case FaultKind::kHoistBrakeSlip: return "hoist_brake_slip";
    case FaultKind::kSlewBrake: return "slew_brake";
    case FaultKind::kEngineStall: return "engine_stall";
    case FaultKind::kGroundSettlement: return "ground_settlement";
    case FaultKind::kLmiSensor: return "lmi_sensor";
    case FaultKind::kLinkLoss: return "link_loss";
    case FaultKind::kCommandLatency: return "command_latency";
    case FaultKind::kStuckControl: return "stuck_control";
  }
  return "unknown";
}

std::string DescribeFaultValues(const Fault& f) {
  constexpr double kDeg = 180.0 / M_PI;
  static const char* const kSticks[] = {"travel", "slew", "luff", "hoist"};
  char text[120] = "";
  const auto& v = f.values;
  switch (f.kind) {
    case FaultKind::kWind:
      std::snprintf(text, sizeof text, "%.1f m/s toward %.0f deg", v[0], v[1] * kDeg);
      if (v[2] > 0.0 && v[3] > 0.0) {
        const size_t n = std::strlen(text);
        std::snprintf(text + n, sizeof text - n, ", gusts +%.1f m/s over %.1f s", v[2], v[3]);
      }
      break;
    case FaultKind::kHoistBrakeSlip: std::snprintf(text, sizeof text, "%.3f m/s", v[0]); break;
    case FaultKind::kSlewBrake: std::snprintf(text, sizeof text, "%.3g N m s/rad", v[0]); break;
    case FaultKind::kLmiSensor:
      if (v[0] == 0.0) std::snprintf(text, sizeof text, "reading frozen");
      else std::snprintf(text, sizeof text, "reading x %.2f", v[1]);
      break;
    case FaultKind::kCommandLatency: std::snprintf(text, sizeof text, "%.0f ms", v[0] * 1e3); break;
    case FaultKind::kStuckControl: {
      const int axis = std::clamp(static_cast<int>(v[0]), 0, 3);
      std::snprintf(text, sizeof text, "%s stick at %+.2f", kSticks[axis], v[1]);
      break;
    }
    case FaultKind::kGroundSettlement: std::snprintf(text, sizeof text, "%.2f deg over %.0f s", v[0] * kDeg, v[1]); break;
    case FaultKind::kLinkLoss:
    case FaultKind::kEngineStall: break;
  }
  return text;
}

bool IsFaultKind(int code) { return code >= 1 && code <= 9; }

bool IsStationFault(FaultKind kind) {
  return kind == FaultKind::kLmiSensor || kind == FaultKind::kLinkLoss || kind == FaultKind::kCommandLatency ||
         kind == FaultKind::kStuckControl;
}

namespace {

// When the fault stops acting: cleared, or at the end of its duration; infinity if neither.
double EndTime_s(const Fault& f) {
  double end = INFINITY;
  if (f.duration_s > 0.0) end = f.start_s + f.duration_s;
  if (f.cleared_at_s >= 0.0) end = std::min(end, f.cleared_at_s);
  return end;
}

}  // namespace

bool Fault::ActiveAt(double t_s) const { return t_s >= start_s && t_s < EndTime_s(*this); }

double WindFaultSpeed_m_s(const Fault& f, double t_s) {
  if (f.kind != FaultKind::kWind || !f.ActiveAt(t_s)) return 0.0;
  const double steady = f.values[0], gust = f.values[2], length = f.values[3];
  double tau = t_s - f.start_s;
  if (f.period_s > 0.0) tau = std::fmod(tau, f.period_s);
  if (gust == 0.0 || length <= 0.0 || tau >= length) return steady;
  return steady + gust * 0.5 * (1.0 - std::cos(2.0 * M_PI * tau / length));
}

double SettlementTilt_rad(const Fault& f, double t_s) {
  if (f.kind != FaultKind::kGroundSettlement || t_s < f.start_s) return 0.0;
  const double t = std::min(t_s, EndTime_s(f));
  if (t <= f.start_s) return 0.0;  // cleared before it began
  const double ramp = f.values[1];
  const double fraction = ramp > 0.0 ? std::clamp((t - f.start_s) / ramp, 0.0, 1.0) : 1.0;
  return f.values[0] * fraction;
}

std::string FaultProblem(const Fault& f, int crane_count) {
  for (double v : f.values) {
    if (!std::isfinite(v)) return "values must be finite";
  }
  constexpr double kLongest_s = 1e7;  // about four months of simulation
  if (!std::isfinite(f.start_s) || f.start_s < 0.0 || f.start_s > kLongest_s) return "start_s must be in [0, 1e7] s";
  if (f.duration_s > kLongest_s) return "duration_s must be at most 1e7 s";
  if (!std::isfinite(f.period_s)) return "period_s must be finite";
  if (!std::isfinite(f.duration_s) || f.duration_s < 0.0) return "duration_s must be >= 0 (0 = until cleared)";
  const bool needs_crane = f.kind != FaultKind::kWind;
  if (needs_crane && (f.crane < 0 || f.crane >= crane_count)) return "needs a target crane";
  switch (f.kind) {
    case FaultKind::kWind:
      if (f.values[0] < 0.0 || f.values[0] > 60.0) return "speed_m_s must be in [0, 60]";
      if (f.values[2] < 0.0 || f.values[0] + f.values[2] > 60.0) return "gust_m_s must be >= 0, speed + gust <= 60";
      if (f.values[2] > 0.0 && f.values[3] <= 0.0) return "gust_length_s must be > 0";
      if (f.period_s < 0.0 || (f.period_s > 0.0 && f.period_s < f.values[3])) {
        return "gust period_s must be 0 (one gust) or at least gust_length_s";
      }
      return "";
    case FaultKind::kHoistBrakeSlip:
      if (f.values[0] <= 0.0 || f.values[0] > 2.0) return "slip_m_s must be in (0, 2]";
      return "";
    case FaultKind::kGroundSettlement:
      if (std::abs(f.values[0]) > 10.0 * M_PI / 180.0) return "tilt_rad must be within 10 degrees";
      // Ground settles, it does not jump: at most 0.5 deg/s (a 60 m boom's tip then moves 0.5 m/s).
      if (f.values[1] < std::abs(f.values[0]) / (0.5 * M_PI / 180.0)) return "ramp_s must be >= 2 s per degree of tilt";
      return "";
    case FaultKind::kSlewBrake:
      if (f.values[0] < 1e3 || f.values[0] > 1e12) return "residual_n_m_s_rad must be in [1e3, 1e12]";
      return "";
    case FaultKind::kEngineStall:
      return "";
    case FaultKind::kLmiSensor:
      if (f.values[0] != 0.0 && f.values[0] != 1.0) return "mode must be 0 (frozen) or 1 (scaled)";
      if (f.values[0] == 1.0 && (f.values[1] < 0.0 || f.values[1] > 10.0)) return "factor must be in [0, 10]";
      return "";
    case FaultKind::kLinkLoss:
      return "";
    case FaultKind::kCommandLatency:
      if (f.values[0] <= 0.0 || f.values[0] > 5.0) return "latency_s must be in (0, 5]";
      return "";
    case FaultKind::kStuckControl:
      if (f.values[0] != 0.0 && f.values[0] != 1.0 && f.values[0] != 2.0 && f.values[0] != 3.0) {
        return "axis must be 0 (travel), 1 (slew), 2 (luff) or 3 (hoist)";
      }
      if (std::abs(f.values[1]) > 1.0) return "stick value must be in [-1, 1]";
      return "";
  }
  return "unknown fault kind";
}

}  // namespace rig::physics
