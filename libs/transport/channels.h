// LCM channel names and URL rules shared by every process of the rig.
//
// Channel -> message type (one type per channel; see the header of each .lcm file for the
// publisher, subscribers and rate):
//   world_state         crane_msgs::lcmt_world_state        physics-proc, 60 Hz
//   scene_description   crane_msgs::lcmt_scene_description  physics-proc, all chunks at 1 Hz
//   operator_command    crane_msgs::lcmt_operator_command   operator-console, 50 Hz
//   events              crane_msgs::lcmt_alarm              physics-proc, on each new event
//   heartbeat           crane_msgs::lcmt_heartbeat          every process, 2 Hz
//   instructor_command  crane_msgs::lcmt_instructor_command instructor-console, on each action
//   session_notice      crane_msgs::lcmt_session_notice     the launcher (supervisor), on failures
//   instructor_events   crane_msgs::lcmt_alarm              physics-proc, each instructor action it
//                                                           took or refused (faults on / off): the
//                                                           instructor's and the log's, not the
//                                                           trainees' (they see only the symptoms)
//   input_journal       crane_msgs::lcmt_input              physics-proc, each input it applied,
//                                                           with its step (the session's record)
// Every message travels signed inside a crane_msgs::lcmt_envelope (envelope.h); the type above
// is the envelope's payload.
//
// URLs: the rig runs on one host (ttl=0) or one private LAN segment (ttl=1). A larger ttl would
// let 60 Hz world states and, worse, operator commands leak past the first router, so
// CheckLcmUrl refuses it. ttl=0 is a request, not a wall: on Linux 6.18 a ttl-0 multicast
// datagram was seen to leave through a veth and arrive in the peer namespace (with TTL 0).
// Isolation of tests and drills comes from network namespaces (tools/netns/), never from ttl.
#pragma once

#include <string>
#include <string_view>

namespace rig::transport {

inline constexpr const char* kWorldStateChannel = "world_state";
inline constexpr const char* kSceneDescriptionChannel = "scene_description";
inline constexpr const char* kOperatorCommandChannel = "operator_command";
inline constexpr const char* kEventsChannel = "events";
inline constexpr const char* kHeartbeatChannel = "heartbeat";
inline constexpr const char* kInstructorCommandChannel = "instructor_command";
inline constexpr const char* kSessionNoticeChannel = "session_notice";
inline constexpr const char* kInstructorEventsChannel = "instructor_events";
inline constexpr const char* kInputJournalChannel = "input_journal";

// Every channel above, in that order.
inline constexpr const char* kAllChannels[] = {
    kWorldStateChannel, kSceneDescriptionChannel, kOperatorCommandChannel, kEventsChannel,
    kHeartbeatChannel,  kInstructorCommandChannel, kSessionNoticeChannel, kInstructorEventsChannel,
    kInputJournalChannel};

// The crane_msgs type name carried by `channel` ("lcmt_world_state"; inside the envelope), or
// nullptr for an unknown channel.
const char* ChannelTypeName(std::string_view channel);

// Host-private multicast: ttl=0 asks that no router forwards the packets (see above).
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";
// The same group for a private LAN segment (tools/netns/lan.sh, the training room switch).
inline constexpr const char* kLanLcmUrl = "udpm://239.255.76.67:7667?ttl=1";

// rig-replay's default: another group and port than any live session's, so that a replayed
// session never lands among a running one's stations (whose verifiers would refuse its old
// signatures anyway).
inline constexpr const char* kReplayLcmUrl = "udpm://239.255.76.68:7668?ttl=0";

std::string DefaultLcmUrl();

// The multicast ttl a URL asks for: the `ttl=` option of a udpm:// or mpudpm:// URL, 0 when it
// has none (LCM's own default), 0 for providers that do not leave the process or host (memq://,
// file://). -1 if the ttl option is not a non-negative integer.
int LcmUrlTtl(const std::string& url);

// True if the URL may be used: ttl is 0 or 1 and parses. Otherwise false with *why (may be null)
// naming the URL and the allowed range.
bool CheckLcmUrl(const std::string& url, std::string* why);

// The URL a process should open: `flag_url` if not empty, else $LCM_DEFAULT_URL if set and not
// empty, else kDefaultLcmUrl. Throws std::invalid_argument (the CheckLcmUrl text) if that URL
// is refused, so that a bad flag or environment stops the process at start-up.
std::string ResolveLcmUrl(const std::string& flag_url);

}  // namespace rig::transport
