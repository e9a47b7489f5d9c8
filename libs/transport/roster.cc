#include "transport/roster.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <sstream>

#include "config/yaml_reader.h"
#include "transport/channels.h"

namespace rig::transport {
namespace {

Role ParseRole(config::MapReader* member, const std::string& name) {
  if (name == "physics") return Role::kPhysics;
  if (name == "operator") return Role::kOperator;
  if (name == "instructor") return Role::kInstructor;
  if (name == "observer") return Role::kObserver;
  if (name == "supervisor") return Role::kSupervisor;
  member->Fail("role", "unknown role '" + name + "' (allowed: physics, operator, instructor, observer, supervisor)");
}

RosterMember ReadMember(config::MapReader* m, std::set<std::string>* ids) {
  RosterMember member;
  m->String("id", &member.id, true);
  if (!ValidMemberId(member.id)) {
    m->Fail("id", "expected 1 to 64 of the characters A-Z a-z 0-9 . _ - (ids name key files and appear in lists)");
  }
  if (!ids->insert(member.id).second) m->Fail("id", "'" + member.id + "' is already a member");
  std::string role;
  m->String("role", &role, true);
  member.role = ParseRole(m, role);
  m->String("crane", &member.crane, false);
  if (member.role == Role::kOperator && member.crane.empty()) m->Fail("crane", "an operator needs the crane it drives");
  if (member.role != Role::kOperator && !member.crane.empty()) m->Fail("crane", "only an operator drives a crane");
  if (!member.crane.empty() && !ValidMemberId(member.crane)) {
    m->Fail("crane", "expected 1 to 64 of the characters A-Z a-z 0-9 . _ -");
  }
  std::string hex;
  m->String("public_key", &hex, true);
  if (!FromHex(hex, member.public_key.data(), member.public_key.size())) {
    m->Fail("public_key", "expected 64 hex digits (an Ed25519 public key)");
  }
  m->Finish();
  return member;
}

}  // namespace

const char* RoleName(Role role) {
  switch (role) {
    case Role::kPhysics: return "physics";
    case Role::kOperator: return "operator";
    case Role::kInstructor: return "instructor";
    case Role::kObserver: return "observer";
    case Role::kSupervisor: return "supervisor";
  }
  return "?";
}

bool ValidMemberId(const std::string& id) {
  if (id.empty() || id.size() > 64 || id == "." || id == "..") return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

const RosterMember* Roster::Find(const std::string& id) const {
  for (const RosterMember& m : members) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

bool MayPublish(Role role, const std::string& channel) {
  if (channel == kHeartbeatChannel) return true;
  switch (role) {
    case Role::kPhysics:
      return channel == kWorldStateChannel || channel == kSceneDescriptionChannel || channel == kEventsChannel ||
             channel == kInstructorEventsChannel || channel == kInputJournalChannel;
    case Role::kOperator: return channel == kOperatorCommandChannel;
    case Role::kInstructor: return channel == kInstructorCommandChannel;
    case Role::kSupervisor: return channel == kSessionNoticeChannel;
    case Role::kObserver: return false;
  }
  return false;
}

Roster LoadRoster(const std::string& path) {
  config::MapReader root(config::LoadYamlFile(path), path, "");
  config::MapReader r = root.Map("roster");
  Roster roster;
  roster.source_file = path;
  r.String("session_id", &roster.session_id, true);
  if (roster.session_id.size() < 8 || !ValidMemberId(roster.session_id)) {
    r.Fail("session_id", "expected 8 to 64 of the characters A-Z a-z 0-9 . _ -");
  }
  r.String("lcm_url", &roster.lcm_url, true);
  std::string why;
  if (!CheckLcmUrl(roster.lcm_url, &why)) r.Fail("lcm_url", why);
  std::set<std::string> ids;
  for (config::MapReader& m : r.MapList("members", true)) roster.members.push_back(ReadMember(&m, &ids));
  if (roster.members.empty()) r.Fail("members", "a roster needs at least one member");
  r.Finish();
  root.Finish();
  return roster;
}

void WriteRoster(const Roster& roster, const std::string& path) {
  std::ostringstream out;
  out << "# Roster of one crane-rig session: members, roles and public keys (no secrets).\n"
      << "roster:\n  session_id: " << roster.session_id << "\n  lcm_url: " << roster.lcm_url << "\n  members:\n";
  for (const RosterMember& m : roster.members) {
    out << "    - {id: " << m.id << ", role: " << RoleName(m.role);
    if (!m.crane.empty()) out << ", crane: " << m.crane;
    out << ", public_key: " << ToHex(m.public_key.data(), m.public_key.size()) << "}\n";
  }
  const std::string text = out.str();
  // A new file only: an existing roster (or a link planted in its place) is never overwritten.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot create the roster: " + std::strerror(errno));
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  const std::string why = ok ? "" : std::strerror(errno);
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw std::runtime_error(path + ": cannot write the roster: " + why);
  }
}

}  // namespace rig::transport
