// Decoding the two message types render-proc reads, without trusting the wire.
#pragma once

#include <cstdint>
#include <string>

#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::render {

// Largest packets accepted, bytes. world_state stays near 4 KB; a scene chunk carries at most
// 1500 elements (~56 KB). Both stay under one datagram.
constexpr int64_t kMaxWorldStateBytes = 65536;
constexpr int64_t kMaxSceneChunkBytes = 131072;

// Decode `size` bytes into *out. False with a one-line reason in *why for anything that is
// not a well-formed message of that type. Never throws.
bool DecodeOrReject(const void* data, int64_t size, crane_msgs::lcmt_world_state* out, std::string* why);
bool DecodeOrReject(const void* data, int64_t size, crane_msgs::lcmt_scene_description* out, std::string* why);

}  // namespace rig::render
