// The precision a summary JSON shows each figure to: a number is for people, so it carries the
// digits its unit and meaning justify and no more (15.999999999999995 s is written 16.0).
//
// The precision comes from the key, whose suffix names the unit (house style: units in names):
//
//   key                                       precision                 why
//   _m (lengths, positions)                   0.001 (1 mm)
//   depth_m, deepest_clash_m                  0.0001 (0.1 mm)           penetrations are mm-sized
//   max_joint_error_m, by_m                   3 significant digits      numerical residues: how small
//   _deg                                      0.01 deg
//   _m_s, _m_s2                               0.001 (1 mm/s, mm/s^2)
//   _deg_s, _deg_s2                           0.001 deg/s, deg/s^2      slew rates are under 1 deg/s
//   _s                                        0.001 s (one 1 ms step)
//   dt_s                                      0.000001 s                the step itself, a setting
//   _ms                                       0.1 ms
//   _kN                                       0.1 kN
//   _t                                        0.01 t (10 kg)
//   _pct                                      0.01 %
//   share, peak_main_share (fractions 0..1)   0.001 (0.1 %)
//   real_time_factor                          0.01
//   time_scale                                0.001                     a setting (0.125x)
//   score, score_before_set_down, penalty     0.1 point
//   value beside unit (assessment breakdown)  by the unit: "%..." 0.01, "s" 0.001, "m" 0.001,
//                                             "deg" 0.01, "m/s" and "deg/s" 0.001, "kN" 0.1,
//                                             "t" 0.01, "count" 1
//   anything else                             4 significant digits      (rule "default": a new
//                                             figure should get a unit in its name instead)
// An array takes its key's precision for every element (point_part_m: [x, y, z]).
//
// Rounding is half away from zero (0.125 to 0.01 is 0.13, -0.125 is -0.13), of the value as
// scaled by the power of ten in double arithmetic; a result of zero is written 0.0, never -0.0.
// Integers, strings, booleans and null are left as they are (null keeps meaning "never").
//
// Thread rules: pure functions.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

namespace rig::assessment {

struct Precision {
  int digits = 4;  // decimals after the point, or significant digits if `significant`
  bool significant = true;
  const char* rule = "default";  // the table row that chose it ("_m", "dt_s", "unit m", ...)
};

// The precision of a number under `key` (its own, or its array's); `unit` is the text of the
// sibling "unit" field where the object has one (the assessment's breakdown items), else empty.
Precision PrecisionOf(std::string_view key, std::string_view unit = {});

// x rounded half away from zero to `decimals` after the point (0..15). Non-finite x, and x too
// large for the scaled value to hold a fraction, come back unchanged.
double RoundHalfAwayFromZero(double x, int decimals);

// x rounded half away from zero to `digits` significant digits (1..15); 0 and non-finite x
// unchanged.
double RoundSignificant(double x, int digits);

// x rounded to `precision`, -0.0 made 0.0.
double RoundTo(double x, const Precision& precision);

// Rounds every floating-point number in *j in place, each to PrecisionOf its key. Call it on a
// summary just before writing it; the summary in memory stays exact for the program's own use.
void RoundForPeople(nlohmann::json* j);

}  // namespace rig::assessment
