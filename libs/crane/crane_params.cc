// Names of the crane axes (crane_params.h).
#include "crane/crane_params.h"

namespace rig::crane {

const char* AxisName(int axis) {
  switch (axis) {
    case kTravel:
      return "travel";
    case kSlew:
      return "slew";
    case kLuff:
      return "luff";
    case kHoist:
      return "hoist";
    default:
      return "?";
  }
}

}  // namespace rig::crane
