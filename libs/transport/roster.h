// The roster of one training session: who may say what on the rig's channels.
//
// A session is one run of the rig: its id (random, from rig-keys), the LCM URL its traffic uses
// (each session of a training centre gets its own multicast group or port), and its members,
// each with a role, the crane an operator may drive, and an Ed25519 public key:
//
//   roster:
//     session_id: 3f9a1c0de2b45f6101a2b3c4d5e6f708
//     lcm_url: udpm://239.255.76.67:7667?ttl=0
//     members:
//       - {id: physics, role: physics, public_key: <64 hex digits>}
//       - {id: station-a, role: operator, crane: main, public_key: ...}
//       - {id: station-b, role: operator, crane: tail, public_key: ...}
//       - {id: instructor, role: instructor, public_key: ...}
//       - {id: render-station-a, role: observer, public_key: ...}
//       - {id: launcher, role: supervisor, public_key: ...}
//
// Roles and the channels each may publish on (MayPublish):
//   physics     world_state, scene_description, events, heartbeat
//   operator    operator_command, heartbeat   (commands only for its own crane; e-stops for any)
//   instructor  instructor_command, heartbeat
//   observer    heartbeat (renderers, spies)
//   supervisor  session_notice, heartbeat     (the launcher: recording failures)
// The roster is data (a file each station is given, or the launcher's fresh one); nothing here
// is a constant of the code. Read strictly: ConfigError with file:line, key and the rule.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "transport/keys.h"

namespace rig::transport {

enum class Role { kPhysics, kOperator, kInstructor, kObserver, kSupervisor };

// "physics", "operator", "instructor", "observer", "supervisor".
const char* RoleName(Role role);

struct RosterMember {
  std::string id;
  Role role = Role::kObserver;
  std::string crane;  // operators: the crane (scenario name) they may drive; empty otherwise
  PublicKey public_key{};
};

struct Roster {
  std::string source_file;  // for messages; empty if made in memory
  std::string session_id;   // 8..64 printable characters
  std::string lcm_url;      // the session's LCM URL (ttl 0 or 1)
  std::vector<RosterMember> members;

  // The member with that id, or null.
  const RosterMember* Find(const std::string& id) const;
};

// Whether a member of `role` may publish on `channel`.
bool MayPublish(Role role, const std::string& channel);

// Ids and session ids: 1..64 (session ids 8..64) of A-Z a-z 0-9 . _ - (they name key files).
bool ValidMemberId(const std::string& id);

// Reads a roster file (format above). Ids must be unique and valid (above);
// an operator needs a crane, others must not have one; keys are 64 hex digits; the URL passes
// CheckLcmUrl. Throws config::ConfigError naming file:line, key and the rule.
Roster LoadRoster(const std::string& path);

// Writes it in the same format to a new file (an existing one is not overwritten). Throws
// std::runtime_error naming the file if it cannot.
void WriteRoster(const Roster& roster, const std::string& path);

}  // namespace rig::transport
