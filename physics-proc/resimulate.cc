#include "physics-proc/resimulate.h"

#include <lcm/lcm-cpp.hpp>

#include <sodium.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "physics-proc/journal.h"
#include "physics-proc/world_messages.h"
#include "session/input_applier.h"
#include "transport/channels.h"
#include "transport/envelope.h"
#include "transport/roster.h"
#include "transport/safe_decode.h"

namespace rig::physics_proc {
namespace {

using Key = std::pair<int32_t, int64_t>;  // epoch, step

struct Recording {
  std::vector<crane_msgs::lcmt_input> journal;
  std::map<Key, std::vector<crane_msgs::lcmt_body_pose>> bodies;  // running world states
  int64_t boot_id = 0;
  int64_t last_step = 0;  // of the last world state (the session's end)
  int32_t last_epoch = 0;
  nlohmann::json problems = nlohmann::json::array();
};

// Reads the signed journal and world states of physics' first boot in the log.
Recording ReadRecording(const ResimulateOptions& o) {
  lcm::LogFile log(o.log_path, "r");
  if (!log.good()) throw std::runtime_error("cannot open LCM log '" + o.log_path + "'");
  transport::Verifier verifier(transport::LoadRoster(o.roster_path), transport::RecordedLogSettings());
  Recording r;
  int64_t rejected = 0;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    const bool journal = e->channel == transport::kInputJournalChannel;
    if (!journal && e->channel != transport::kWorldStateChannel) continue;
    const uint8_t* payload = nullptr;
    int64_t size = 0;
    const transport::RosterMember* sender = nullptr;
    if (verifier.Open(e->channel, e->data, e->datalen, 0, &payload, &size, &sender, nullptr) !=
            transport::DecodeError::kOk ||
        sender->role != transport::Role::kPhysics) {
      ++rejected;
      continue;
    }
    if (journal) {
      crane_msgs::lcmt_input m;
      if (transport::SafeDecode(payload, size, &m, nullptr) != transport::DecodeError::kOk) continue;
      if (r.boot_id == 0) r.boot_id = m.boot_id;
      if (m.boot_id == r.boot_id) r.journal.push_back(std::move(m));
      continue;
    }
    crane_msgs::lcmt_world_state w;
    if (transport::SafeDecode(payload, size, &w, nullptr) != transport::DecodeError::kOk) continue;
    if (r.boot_id != 0 && w.boot_id != r.boot_id) continue;
    r.last_step = w.step;
    r.last_epoch = w.epoch;
    if (w.run_state == 0) r.bodies[{w.epoch, w.step}] = std::move(w.bodies);
  }
  if (rejected > 0) r.problems.push_back(std::to_string(rejected) + " journal or world-state packets did not verify");
  if (r.journal.empty()) throw std::runtime_error("'" + o.log_path + "' holds no input journal (recorded before it existed?)");
  for (size_t i = 0; i < r.journal.size(); ++i) {
    if (r.journal[i].journal_index != static_cast<int64_t>(i)) {
      throw std::runtime_error("journal entry " + std::to_string(i) + " is missing (sim " +
                               std::to_string(r.journal[i].utime * 1e-6) +
                               " s): the record is incomplete and cannot be re-run exactly");
    }
  }
  return r;
}

class Rerun {
 public:
  Rerun(physics::Simulation* sim, const Recording& rec)
      : sim_(sim), rec_(rec), queue_(4096), applier_(sim, &queue_, {256, 256, 0.0}) {}

  // Steps to `step`, comparing each recorded world state on the way; false at a divergence.
  bool StepTo(int64_t step) {
    while (sim_->step_count() < step) {
      if (!sim_->Step()) return Diverged("the numerical guard stopped the re-run: " + sim_->stop_reason(), 0.0, -1);
      if (!Compare()) return false;
    }
    return true;
  }
  // Applies one journal entry at its step; false if it is not applied the way it was live.
  bool Apply(const crane_msgs::lcmt_input& entry) {
    session::Input in;
    if (!FromJournal(entry, &in)) return Diverged("journal entry of unknown kind", 0.0, -1);
    if (sim_->step_count() != entry.step) return Diverged("journal entry out of step order", 0.0, -1);
    ++applied_;
    // A snapshot or backtrack refused live changed nothing: the re-run's rings are larger than
    // the live ones (it may still hold what the live run had dropped), so it is not re-tried.
    if (!entry.applied && (in.kind == session::InputKind::kSnapshot || in.kind == session::InputKind::kBacktrack)) {
      return true;
    }
    queue_.Push(in);
    bool same = true;
    applier_.ApplyDue([&](const session::Input& applied, const session::Outcome& o) {
      same = same && o.applied == static_cast<bool>(entry.applied) &&
             (applied.kind == session::InputKind::kDrive || o.value == entry.result);
      if (applied.kind == session::InputKind::kBacktrack && o.applied) ++epoch_;
    });
    if (!same) {
      return Diverged(std::string("input ") + std::to_string(entry.journal_index) + " (" +
                          session::InputKindName(in.kind) + ") did not have its recorded outcome",
                      0.0, -1);
    }
    return true;
  }
  int64_t compared() const { return compared_; }
  int64_t applied() const { return applied_; }
  const nlohmann::json& divergence() const { return divergence_; }

 private:
  bool Compare() {
    auto it = rec_.bodies.find({epoch_, sim_->step_count()});
    if (it == rec_.bodies.end()) return true;
    ++compared_;
    FillBodies(*sim_, &bodies_);
    const auto& recorded = it->second;
    if (recorded.size() != bodies_.size()) return Diverged("the number of bodies differs", 0.0, -1);
    for (size_t b = 0; b < recorded.size(); ++b) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double e = recorded[b].position_m[k] - bodies_[b].position_m[k];
        d2 += e * e;
      }
      if (d2 > 0.0) return Diverged("a body is elsewhere", std::sqrt(d2), recorded[b].id);
    }
    return true;
  }
  bool Diverged(const std::string& what, double by_m, int body) {
    divergence_ = {{"sim_time_s", sim_->time_s()}, {"step", sim_->step_count()}, {"epoch", epoch_},
                   {"what", what},         {"body_id", body},        {"by_m", by_m}};
    return false;
  }

  physics::Simulation* sim_;
  const Recording& rec_;
  session::InputQueue queue_;
  session::InputApplier applier_;
  std::vector<crane_msgs::lcmt_body_pose> bodies_;
  int32_t epoch_ = 0;
  int64_t compared_ = 0, applied_ = 0;
  nlohmann::json divergence_;
};

std::string Sha256Hex(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(digest, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  static const char* const kHex = "0123456789abcdef";
  std::string hex;
  for (unsigned char b : digest) {
    hex += kHex[b >> 4];
    hex += kHex[b & 15];
  }
  return hex;
}

bool IsDirectory(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

void ResolveSession(const std::string& log_or_folder, std::string* log, std::string* scenario, std::string* roster) {
  const bool folder = IsDirectory(log_or_folder);
  const std::string dir = folder ? log_or_folder
                                 : (log_or_folder.find('/') == std::string::npos
                                        ? std::string(".")
                                        : log_or_folder.substr(0, log_or_folder.rfind('/')));
  *log = folder ? dir + "/session.lcmlog" : log_or_folder;
  if (!scenario->empty() && !roster->empty()) return;
  const std::string meta_path = dir + "/session.json";
  std::ifstream in(meta_path);
  if (!in) {
    throw std::runtime_error("no " + meta_path + " beside the log: give --scenario and --roster (the session's)");
  }
  nlohmann::json meta;
  try {
    in >> meta;
  } catch (const std::exception& e) {
    throw std::runtime_error(meta_path + ": not readable as JSON (" + e.what() + ")");
  }
  // The folder's own roster first: a session folder is evidence that may be moved or copied.
  if (roster->empty()) {
    std::ifstream beside(dir + "/roster.yaml");
    *roster = beside ? dir + "/roster.yaml" : meta.value("roster", "");
  }
  if (scenario->empty()) {
    const nlohmann::json s = meta.value("scenario", nlohmann::json::object());
    *scenario = s.value("path", "");
    const std::string recorded = s.is_object() && s.contains("sha256") && s["sha256"].is_string() ? s["sha256"].get<std::string>() : "";
    if (scenario->empty() || recorded.empty()) throw std::runtime_error(meta_path + ": no scenario path and sha256");
    const std::string now = Sha256Hex(*scenario);
    if (now != recorded) {
      throw std::runtime_error("the scenario " + *scenario + " changed since the session (sha256 " + now.substr(0, 12) +
                               ", recorded " + recorded.substr(0, 12) + "): pass --scenario to re-run against a file");
    }
  }
  if (roster->empty()) throw std::runtime_error(meta_path + ": no roster");
}

nlohmann::json Resimulate(physics::Simulation* sim, const ResimulateOptions& options) {
  const Recording rec = ReadRecording(options);
  Rerun rerun(sim, rec);
  bool ok = true, stopped = false;
  const int64_t stop_step = options.from_s >= 0.0 ? std::llround(options.from_s / sim->dt_s()) : -1;
  for (size_t i = 0; ok && i < rec.journal.size(); ++i) {
    if (stop_step >= 0 && rec.journal[i].step > stop_step && sim->step_count() <= stop_step) {
      ok = rerun.StepTo(stop_step);  // the session reaches T before this input: stop there
      stopped = true;
      break;
    }
    ok = rerun.StepTo(rec.journal[i].step) && rerun.Apply(rec.journal[i]);
    if (options.progress && i % 200 == 0) {
      std::fprintf(stderr, "\rresimulate: sim %.1f s, %zu / %zu inputs", sim->time_s(), i, rec.journal.size());
    }
  }
  if (ok && !stopped) ok = rerun.StepTo(stop_step >= 0 ? std::min(stop_step, rec.last_step) : rec.last_step);
  if (options.progress) std::fprintf(stderr, "\n");
  nlohmann::json j;
  j["log"] = options.log_path;
  j["identical"] = ok;
  j["stopped_at_s"] = options.from_s >= 0.0 ? nlohmann::json(sim->time_s()) : nlohmann::json(nullptr);
  j["compared_world_states"] = rerun.compared();
  j["inputs_applied"] = rerun.applied();
  j["journal_entries"] = rec.journal.size();
  j["sim_time_s"] = sim->time_s();
  j["steps"] = sim->step_count();
  j["epoch"] = rec.last_epoch;
  j["state_hash"] = physics::Simulation::HashHex(sim->StateHash());
  j["first_divergence"] = ok ? nlohmann::json(nullptr) : rerun.divergence();
  j["log_problems"] = rec.problems;
  return j;
}

}  // namespace rig::physics_proc
