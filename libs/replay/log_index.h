// The table of contents of a recorded session, read once when rig-replay opens a log: every
// world state's place in the file (byte offset, log timestamp) with its sim time, boot and epoch
// (to seek by sim time), the events worth a marker on a timeline (alarms, collisions, LMI
// blocks, faults, backtracks, instructor actions), the channels with their counts, and where
// the readable part ends when the file is damaged.
//
// Envelopes are unwrapped, not verified: the player only forwards the recorded bytes, and the
// consumers it feeds verify them against the session roster as they would verify live input.
// Sim time is not monotonic over a whole log (a backtrack goes back, a restart starts again at 0):
// a seek by sim time goes to the first stretch of the recording that reaches it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rig::replay {

// An lcm-logger event's header: magic word, event number, timestamp, channel and data lengths.
inline constexpr int64_t kEventHeaderBytes = 4 + 8 + 8 + 4 + 4;

struct StateEntry {
  int64_t offset = 0;  // byte offset of the event in the file
  int64_t log_us = 0;  // lcm-logger's timestamp (the recording host's wall clock), microseconds
  int64_t sim_us = 0;  // the world state's utime
  int64_t boot_id = 0;
  int32_t epoch = 0;
};

struct Marker {
  int64_t log_us = 0;
  int64_t sim_us = 0;  // the sim time the event names (alarm raised, input applied)
  std::string kind;    // "clash", "LMI block", "LMI warning", "tandem", "e-stop", "fault", "backtrack", ...
  bool critical = false;  // clashes, LMI blocks, e-stops, lost links: drawn red
  std::string text;
};

// Bytes that hold no readable event: from the end of the last event read to the next plausible
// event header (the magic word, sane lengths, a printable channel name) or the file's end. (LCM
// 1.3.1's reader checks the magic word after an event's data too: the intact event just before
// damaged bytes is refused with them and counted in the span.)
struct DamagedSpan {
  int64_t begin = 0;
  int64_t resume = 0;
};

struct ChannelCount {
  std::string name;
  int64_t events = 0;
  int64_t bytes = 0;
};

struct LogIndex {
  std::string path;
  std::vector<StateEntry> states;
  std::vector<Marker> markers;
  std::vector<ChannelCount> channels;
  std::vector<DamagedSpan> damage;  // in file order
  int64_t events = 0;
  int64_t first_log_us = 0, last_log_us = 0;
  int64_t readable_bytes = 0, file_bytes = 0;  // readable < file: the rest is damaged or cut off

  bool damaged() const { return !damage.empty(); }
  // The damaged span that a read from `offset` runs into (the first one beginning at or after
  // it), or null.
  const DamagedSpan* DamageFrom(int64_t offset) const;
  double duration_s() const { return 1e-6 * static_cast<double>(last_log_us - first_log_us); }
  // The state to start from to show sim time sim_us: the last one at or before it in the first
  // stretch of the recording that reaches it (the first state of all if sim_us precedes it).
  // Null if no state reaches sim_us.
  const StateEntry* StateForSim(int64_t sim_us) const;
  // The newest state at or before log time log_us (null before the first).
  const StateEntry* StateAtLog(int64_t log_us) const;
};

// Reads the whole log once. False with *error only if the file cannot be opened or holds no event.
// Damage is stepped over: LCM 1.3.1's reader stops at a bad header, so the index looks for the
// next plausible event itself and goes on from there (see damage; the player does the same).
bool BuildIndex(const std::string& path, LogIndex* index, std::string* error);

// The offset of the next plausible event header at or after `from`, or -1 if there is none.
int64_t FindNextEvent(FILE* f, int64_t from, int64_t file_bytes);

// "12.5 s" style sim time and "mm:ss.s" session time, for the terminal and the window.
std::string SessionClock(double seconds);

}  // namespace rig::replay
