// rig-keys: makes a session of the rig: a fresh session id, an Ed25519 key pair per member, the
// roster with the public keys, and one private key file per member (mode 0600).
//
//   rig-keys new-session --out DIR [--session-id ID] [--lcm-url URL] [--member ID:ROLE[:CRANE]]...
//                        [--extra-member ID:ROLE[:CRANE]]...
//       DIR (created with mode 0700 if missing) receives roster.yaml and ID.key for every
//       member. DIR must lie outside any git working tree: private keys never belong in a
//       repository. Default members: physics:physics, station-a:operator:main,
//       station-b:operator:tail, instructor:instructor, render-station-a:observer,
//       render-station-b:observer, render-instructor:observer, spy:observer,
//       launcher:supervisor (--member replaces them, --extra-member adds to them). Default URL:
//       udpm://239.255.76.67:7667?ttl=0.
//   rig-keys show ROSTER            prints the members, their roles and key fingerprints
//   rig-keys check ROSTER KEYFILE   exit 0 if the key file belongs to the roster (mode too)
//
// For a training room: run new-session once on a trusted machine, give every station the
// roster and its own key file (only its own), and give each rig of the room its own --lcm-url
// (group or port) so that sessions do not share traffic at all.
// Exit: 0 done, 1 failure (the message names the file and the reason), 2 bad arguments.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "config/yaml_reader.h"
#include "transport/channels.h"
#include "transport/keys.h"
#include "transport/roster.h"

namespace {

namespace fs = std::filesystem;
using namespace rig::transport;

constexpr const char* kUsage =
    "usage: rig-keys new-session --out DIR [--session-id ID] [--lcm-url URL] [--member ID:ROLE[:CRANE]]...\n"
    "                            [--extra-member ID:ROLE[:CRANE]]...\n"
    "       rig-keys show ROSTER\n"
    "       rig-keys check ROSTER KEYFILE\n";

const char* const kDefaultMembers[] = {"physics:physics",          "station-a:operator:main",
                                       "station-b:operator:tail",  "instructor:instructor",
                                       "render-station-a:observer", "render-station-b:observer",
                                       "render-instructor:observer", "spy:observer",
                                       "launcher:supervisor"};

bool ParseRole(const std::string& name, Role* role) {
  for (Role r : {Role::kPhysics, Role::kOperator, Role::kInstructor, Role::kObserver, Role::kSupervisor}) {
    if (name == RoleName(r)) {
      *role = r;
      return true;
    }
  }
  return false;
}

// "id:role[:crane]" -> member without its key. False with *error.
bool ParseMember(const std::string& spec, RosterMember* m, std::string* error) {
  const size_t a = spec.find(':');
  const size_t b = a == std::string::npos ? a : spec.find(':', a + 1);
  m->id = spec.substr(0, a);
  const std::string role = a == std::string::npos ? "" : spec.substr(a + 1, b == std::string::npos ? b : b - a - 1);
  m->crane = b == std::string::npos ? "" : spec.substr(b + 1);
  if (!ValidMemberId(m->id) || !ParseRole(role, &m->role)) {
    *error = "--member '" + spec + "': expected ID:ROLE[:CRANE], ID of A-Z a-z 0-9 . _ - (at most 64), ROLE one of "
             "physics, operator, instructor, observer, supervisor";
    return false;
  }
  if (!m->crane.empty() && !ValidMemberId(m->crane)) {
    *error = "--member '" + spec + "': the crane name must be A-Z a-z 0-9 . _ - (at most 64)";
    return false;
  }
  if ((m->role == Role::kOperator) != !m->crane.empty()) {
    *error = "--member '" + spec + "': an operator needs a crane, other roles have none";
    return false;
  }
  return true;
}

// The git working tree `dir` lies in, or empty.
std::string GitWorkTreeOf(const fs::path& dir) {
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / ".git", ec)) return p.string();
    if (p == p.parent_path()) break;
  }
  return {};
}

int NewSession(int argc, char** argv) {
  std::string out, lcm_url = kDefaultLcmUrl, session_id;
  std::vector<std::string> specs, extra;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "rig-keys: %s needs a value\n%s", a.c_str(), kUsage);
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--out") out = v;
    else if (a == "--lcm-url") lcm_url = v;
    else if (a == "--session-id") session_id = v;
    else if (a == "--member") specs.push_back(v);
    else if (a == "--extra-member") extra.push_back(v);
    else {
      std::fprintf(stderr, "rig-keys: unknown argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (out.empty()) {
    std::fprintf(stderr, "rig-keys: new-session needs --out DIR\n%s", kUsage);
    return 2;
  }
  std::string why;
  if (!session_id.empty() && (session_id.size() < 8 || !ValidMemberId(session_id))) {
    std::fprintf(stderr, "rig-keys: --session-id '%s': expected 8 to 64 of A-Z a-z 0-9 . _ -\n", session_id.c_str());
    return 2;
  }
  if (!CheckLcmUrl(lcm_url, &why)) {
    std::fprintf(stderr, "rig-keys: %s\n", why.c_str());
    return 2;
  }
  if (specs.empty()) specs.assign(std::begin(kDefaultMembers), std::end(kDefaultMembers));
  specs.insert(specs.end(), extra.begin(), extra.end());
  // Checked where the directory really is (a link to a folder in a repository is caught), before
  // anything is made, and again once it exists; only an empty one is used: a session is never
  // written over another's files.
  std::error_code ec;
  for (int pass = 0; pass < 2; ++pass) {
    const fs::path where = fs::weakly_canonical(out, ec);
    const std::string tree = ec ? "" : GitWorkTreeOf(where);
    if (!tree.empty()) {
      std::fprintf(stderr,
                   "rig-keys: %s is inside the git working tree %s: private keys must live outside the repository\n",
                   where.c_str(), tree.c_str());
      return 1;
    }
    if (pass == 0) fs::create_directories(out, ec);
  }
  const fs::path real = ec ? fs::path() : fs::canonical(out, ec);
  if (ec) {
    std::fprintf(stderr, "rig-keys: cannot make %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  if (!fs::is_empty(real, ec) || ec) {
    std::fprintf(stderr, "rig-keys: %s is not empty: a new session needs a new or empty directory\n", real.c_str());
    return 1;
  }
  struct stat st{};
  if (::stat(real.c_str(), &st) != 0 || st.st_uid != ::geteuid() || ::chmod(real.c_str(), 0700) != 0) {
    std::fprintf(stderr, "rig-keys: %s: not a directory of this user that can be made private (mode 0700)\n",
                 real.c_str());
    return 1;
  }
  out = real.string();
  Roster roster;
  roster.session_id = session_id.empty() ? RandomSessionId() : session_id;
  roster.lcm_url = lcm_url;
  try {
    for (const std::string& spec : specs) {
      RosterMember m;
      if (!ParseMember(spec, &m, &why)) {
        std::fprintf(stderr, "rig-keys: %s\n", why.c_str());
        return 2;
      }
      if (roster.Find(m.id) != nullptr) {
        std::fprintf(stderr, "rig-keys: member '%s' given twice\n", m.id.c_str());
        return 2;
      }
      const MemberKey key = GenerateKey(m.id);
      m.public_key = key.public_key();
      WriteSecretKey((fs::path(out) / (m.id + ".key")).string(), key);
      roster.members.push_back(m);
    }
    WriteRoster(roster, (fs::path(out) / "roster.yaml").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig-keys: %s\n", e.what());
    return 1;
  }
  std::printf("session %s: %zu members, roster %s/roster.yaml, keys %s/<id>.key (mode 0600)\n",
              roster.session_id.c_str(), roster.members.size(), out.c_str(), out.c_str());
  return 0;
}

int Show(const std::string& path) {
  try {
    const Roster roster = LoadRoster(path);
    std::printf("session %s on %s\n", roster.session_id.c_str(), roster.lcm_url.c_str());
    for (const RosterMember& m : roster.members) {
      std::printf("  %-20s %-10s %-6s key %s...\n", m.id.c_str(), RoleName(m.role), m.crane.c_str(),
                  ToHex(m.public_key.data(), 8).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig-keys: %s\n", e.what());
    return 1;
  }
  return 0;
}

int Check(const std::string& roster_file, const std::string& key_file) {
  try {
    const Roster roster = LoadRoster(roster_file);
    const MemberKey key = LoadSecretKey(key_file);
    const RosterMember* m = roster.Find(key.id);
    if (m == nullptr || m->public_key != key.public_key()) {
      std::fprintf(stderr, "rig-keys: %s: the key of '%s' is not in %s\n", key_file.c_str(), key.id.c_str(),
                   roster_file.c_str());
      return 1;
    }
    std::printf("%s: '%s' (%s) of session %s\n", key_file.c_str(), key.id.c_str(), RoleName(m->role),
                roster.session_id.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rig-keys: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "new-session") return NewSession(argc, argv);
  if (command == "show" && argc == 3) return Show(argv[2]);
  if (command == "check" && argc == 4) return Check(argv[2], argv[3]);
  if (command == "--help" || command == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::fputs(kUsage, stderr);
  return 2;
}
