// Internal to rig_transport: the per-type rules that safe_decode.cc dispatches to, one overload
// per crane_msgs type. Walk* mirror the field order of lcmtypes/*.lcm (the round-trip tests fail
// if a .lcm file changes and these do not); Check* hold the value rules.
#pragma once

#include <cstdint>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_body_pose.hpp"
#include "crane_msgs/lcmt_clearance.hpp"
#include "crane_msgs/lcmt_crane_geometry.hpp"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_envelope.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "crane_msgs/lcmt_steel_element.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/wire_walk.h"

namespace rig::transport::internal {

// The null pointer argument only selects the overload.
#define RIG_TRANSPORT_DECLARE_RULES(Type)                   \
  int64_t MaxEncodedSize(const crane_msgs::Type* tag);       \
  bool Walk(const crane_msgs::Type* tag, WireWalk* walk);    \
  bool Check(const crane_msgs::Type& message, FieldCheck* check);

RIG_TRANSPORT_DECLARE_RULES(lcmt_alarm)
RIG_TRANSPORT_DECLARE_RULES(lcmt_body_pose)
RIG_TRANSPORT_DECLARE_RULES(lcmt_clearance)
RIG_TRANSPORT_DECLARE_RULES(lcmt_crane_geometry)
RIG_TRANSPORT_DECLARE_RULES(lcmt_crane_state)
RIG_TRANSPORT_DECLARE_RULES(lcmt_envelope)
RIG_TRANSPORT_DECLARE_RULES(lcmt_heartbeat)
RIG_TRANSPORT_DECLARE_RULES(lcmt_input)
RIG_TRANSPORT_DECLARE_RULES(lcmt_instructor_command)
RIG_TRANSPORT_DECLARE_RULES(lcmt_operator_command)
RIG_TRANSPORT_DECLARE_RULES(lcmt_scene_description)
RIG_TRANSPORT_DECLARE_RULES(lcmt_session_notice)
RIG_TRANSPORT_DECLARE_RULES(lcmt_steel_element)
RIG_TRANSPORT_DECLARE_RULES(lcmt_world_state)

#undef RIG_TRANSPORT_DECLARE_RULES

// Smallest encoding of one T without its fingerprint (empty strings, empty arrays), taken from
// the generated code so that it follows the .lcm files: a value-initialised T has zero counts.
template <typename T>
int64_t MinWireSize() {
  static const int64_t size = T{}._getEncodedSizeNoHash();
  return size;
}

}  // namespace rig::transport::internal
