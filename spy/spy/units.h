// Units from field names, for the window: the rig's message fields carry their unit and frame
// in the name (STYLE.md: hook_load_n, slew_rate_rad_s, wind_world_m_s, utime in microseconds).
#pragma once

#include <string>

namespace rig::spy {

// The unit `field` carries, in words: "N", "rad/s", "m/s, world frame", "us"; "" when its name
// carries none. Array elements take their array's field name.
std::string UnitOf(const std::string& field);

// The same value as a person reads it at the UI edge, or "": radians also in degrees, utime
// (microseconds) also in seconds. `value` in the field's own unit.
std::string AlsoAs(const std::string& field, double value);

}  // namespace rig::spy
