#include "replay/log_index.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <vector>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_envelope.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/channels.h"
#include "transport/safe_decode.h"

namespace rig::replay {
namespace {

constexpr int8_t kJournalBacktrack = 7;                  // lcmt_input.kind

// The inner message of a recorded packet: an envelope's payload, or the packet itself (a plain
// message of a log recorded before signing).
struct Inner {
  crane_msgs::lcmt_envelope envelope;
  const void* data = nullptr;
  int64_t size = 0;
  void Open(const void* packet, int64_t packet_size) {
    if (transport::SafeDecode(packet, packet_size, &envelope, nullptr) == transport::DecodeError::kOk) {
      data = envelope.payload.data();
      size = envelope.payload_size;
    } else {
      data = packet;
      size = packet_size;
    }
  }
};

// The debrief's names for lcmt_alarm codes (tools/rig_debrief.py uses the same).
const char* AlarmKind(int code) {
  switch (code) {
    case 1: return "LMI warning";
    case 2: return "LMI block";
    case 3: return "tandem";
    case 4: return "clash";
    case 5: return "link lost";
    case 6: return "e-stop";
    case 8: return "rigging";
    case 9: return "control";
    case 10: return "session";
    case 11: return "clearance";
    case 12: return "instructor";
    default: return "alarm";
  }
}

bool Critical(const std::string& kind) {
  return kind == "clash" || kind == "LMI block" || kind == "e-stop" || kind == "link lost";
}

// Physics' own periodic reports on instructor_events are no moments of the session.
bool Routine(const std::string& text) {
  return text.find("automatic") != std::string::npos || text.rfind("assessment at sim", 0) == 0 ||
         text.rfind("faults:", 0) == 0;
}

struct Indexer {
  LogIndex* index = nullptr;
  Inner inner;
  crane_msgs::lcmt_world_state world;
  crane_msgs::lcmt_alarm alarm;
  crane_msgs::lcmt_input input;
  std::map<std::string, ChannelCount> channels;

  void Add(const lcm::LogEvent& e, int64_t offset) {
    ChannelCount& c = channels[e.channel];
    c.name = e.channel;
    ++c.events;
    c.bytes += e.datalen;
    if (index->events++ == 0) index->first_log_us = e.timestamp;
    index->last_log_us = std::max(index->last_log_us, e.timestamp);
    const bool world_channel = e.channel == transport::kWorldStateChannel;
    const bool alarm_channel = e.channel == transport::kEventsChannel || e.channel == transport::kInstructorEventsChannel;
    const bool journal_channel = e.channel == transport::kInputJournalChannel;
    if (!world_channel && !alarm_channel && !journal_channel) return;
    inner.Open(e.data, e.datalen);
    if (world_channel && transport::SafeDecode(inner.data, inner.size, &world, nullptr) == transport::DecodeError::kOk) {
      index->states.push_back({offset, e.timestamp, world.utime, world.boot_id, world.epoch});
    } else if (alarm_channel && transport::SafeDecode(inner.data, inner.size, &alarm, nullptr) == transport::DecodeError::kOk) {
      const bool instructor = e.channel == transport::kInstructorEventsChannel;
      if (instructor && Routine(alarm.text)) return;
      std::string kind = AlarmKind(alarm.code);
      if (instructor && alarm.text.find("fault") != std::string::npos) kind = "fault";
      index->markers.push_back({e.timestamp, alarm.utime, kind, Critical(kind), alarm.text});
    } else if (journal_channel && transport::SafeDecode(inner.data, inner.size, &input, nullptr) == transport::DecodeError::kOk) {
      if (input.kind == kJournalBacktrack && input.applied) {
        index->markers.push_back(
            {e.timestamp, input.utime, "backtrack", false, "backtrack to snapshot " + std::to_string(input.result)});
      }
    }
  }
};

}  // namespace

const DamagedSpan* LogIndex::DamageFrom(int64_t offset) const {
  for (const DamagedSpan& d : damage) {
    if (d.begin >= offset) return &d;
  }
  return nullptr;
}

namespace {

// True if a plausible event header starts at `at`.
bool PlausibleEventAt(FILE* f, int64_t at, int64_t file_bytes) {
  constexpr int64_t kMaxChannelBytes = 255;
  uint8_t header[kEventHeaderBytes + kMaxChannelBytes];
  if (fseeko(f, static_cast<off_t>(at), SEEK_SET) != 0) return false;
  const size_t got = fread(header, 1, sizeof(header), f);
  if (got < static_cast<size_t>(kEventHeaderBytes)) return false;
  const auto be32 = [&](int i) {
    return static_cast<int64_t>(header[i]) << 24 | static_cast<int64_t>(header[i + 1]) << 16 |
           static_cast<int64_t>(header[i + 2]) << 8 | static_cast<int64_t>(header[i + 3]);
  };
  const int64_t channel_bytes = be32(20), data_bytes = be32(24);
  if (channel_bytes < 1 || channel_bytes > kMaxChannelBytes || data_bytes < 0 ||
      at + kEventHeaderBytes + channel_bytes + data_bytes > file_bytes ||
      got < static_cast<size_t>(kEventHeaderBytes + channel_bytes)) {
    return false;
  }
  return std::all_of(header + kEventHeaderBytes, header + kEventHeaderBytes + channel_bytes,
                     [](uint8_t ch) { return ch > 32 && ch < 127; });
}

}  // namespace

int64_t FindNextEvent(FILE* f, int64_t from, int64_t file_bytes) {
  constexpr uint8_t kMagic[4] = {0xED, 0xA1, 0xDA, 0x01};
  constexpr int64_t kBlock = 1 << 16;
  std::vector<uint8_t> block(kBlock + 3);
  for (int64_t at = from; at + kEventHeaderBytes <= file_bytes; at += kBlock) {
    if (fseeko(f, static_cast<off_t>(at), SEEK_SET) != 0) return -1;
    const size_t got = fread(block.data(), 1, block.size(), f);  // 3 bytes more: a magic across blocks
    for (size_t i = 0; i + 4 <= got; ++i) {
      if (block[i] == kMagic[0] && std::equal(kMagic, kMagic + 4, block.data() + i)) {
        const int64_t candidate = at + static_cast<int64_t>(i);
        if (PlausibleEventAt(f, candidate, file_bytes)) return candidate;
      }
    }
  }
  return -1;
}

const StateEntry* LogIndex::StateForSim(int64_t sim_us) const {
  for (size_t i = 0; i < states.size(); ++i) {
    if (states[i].sim_us < sim_us) continue;
    if (states[i].sim_us == sim_us || i == 0) return &states[i];
    const StateEntry& before = states[i - 1];
    const bool same_stretch = before.boot_id == states[i].boot_id && before.epoch == states[i].epoch &&
                              before.sim_us < states[i].sim_us;
    return same_stretch ? &before : &states[i];
  }
  return nullptr;
}

const StateEntry* LogIndex::StateAtLog(int64_t log_us) const {
  auto it = std::upper_bound(states.begin(), states.end(), log_us,
                             [](int64_t t, const StateEntry& s) { return t < s.log_us; });
  return it == states.begin() ? nullptr : &*(it - 1);
}

bool BuildIndex(const std::string& path, LogIndex* index, std::string* error) {
  *index = LogIndex();
  index->path = path;
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return *error = "cannot read '" + path + "'", false;
  index->file_bytes = static_cast<int64_t>(st.st_size);
  lcm::LogFile log(path, "r");
  if (!log.good()) return *error = "cannot open '" + path + "' as an LCM log", false;
  FILE* f = log.getFilePtr();
  Indexer indexer;
  indexer.index = index;
  int64_t pos = 0;  // the end of the last good event: where the next one should begin
  while (pos < index->file_bytes) {
    if (const lcm::LogEvent* e = log.readNextEvent()) {
      const int64_t end = static_cast<int64_t>(ftello(f));
      const int64_t start = end - kEventHeaderBytes - static_cast<int64_t>(e->channel.size()) - e->datalen;
      if (start > pos) index->damage.push_back({pos, start});  // a reader that resynchronised itself
      indexer.Add(*e, start);
      pos = end;
      continue;
    }
    const int64_t resume = FindNextEvent(f, pos + 1, index->file_bytes);
    index->damage.push_back({pos, resume < 0 ? index->file_bytes : resume});
    if (resume < 0 || fseeko(f, static_cast<off_t>(resume), SEEK_SET) != 0) break;
    pos = resume;
  }
  index->readable_bytes = index->file_bytes;
  for (const DamagedSpan& d : index->damage) index->readable_bytes -= d.resume - d.begin;
  for (auto& [name, count] : indexer.channels) index->channels.push_back(count);
  std::stable_sort(index->markers.begin(), index->markers.end(),
                   [](const Marker& a, const Marker& b) { return a.log_us < b.log_us; });
  if (index->events == 0) return *error = "'" + path + "' holds no readable LCM event", false;
  return true;
}

std::string SessionClock(double seconds) {
  const double s = std::max(0.0, seconds);
  char text[32];
  std::snprintf(text, sizeof(text), "%02d:%04.1f", static_cast<int>(s / 60.0), std::fmod(s, 60.0));
  return text;
}

}  // namespace rig::replay
