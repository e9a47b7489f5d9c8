// One line of `tools/rig_spy.py --stream` (its --json table so far) as the window shows it. The
// spy did all the decoding; this only reads its JSON, checking every field's type (a line that
// is not what the spy writes is refused with the reason, never thrown at the frame loop).
//
// A line: {"stream_line": N, "elapsed_s": S, "source": "log PATH" | "live URL", "final": bool,
//   "error": null | TEXT, "fragments_not_reassembled": N, "channels": [{"channel", "type",
//   "messages", "refused", "refused_reasons": {REASON: N}, "rate_hz": HZ | null, "mean_bytes",
//   "largest_bytes", "senders": {ID: N}, "last": {FIELD: VALUE, ...} | null}, ...]}
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace rig::spy {

struct ChannelRow {
  std::string channel, type;
  int64_t messages = 0;  // valid ones
  int64_t refused = 0;
  std::vector<std::pair<std::string, int64_t>> refused_reasons;  // as the spy lists them
  double rate_hz = -1.0;                                         // < 0: unknown (fewer than two messages)
  double mean_bytes = 0.0;
  int64_t largest_bytes = 0;
  std::vector<std::pair<std::string, int64_t>> senders;  // roster id (or "unsigned") -> messages
  nlohmann::ordered_json last;                           // the last valid message, in field order; null: none
};

struct StreamTable {
  int64_t stream_line = 0;
  double elapsed_s = 0.0;  // since the spy started, wall time
  std::string source;      // "log PATH" or "live URL"
  bool final = false;      // the spy's last line
  std::string error;       // why the log cannot be read further ("": none)
  int64_t fragments = 0;   // live: fragmented datagrams seen, not reassembled
  std::vector<ChannelRow> channels;

  const ChannelRow* Find(const std::string& channel) const;
};

// Parses one line into *table (replaced only on success). False with *error.
bool ParseStreamLine(const std::string& line, StreamTable* table, std::string* error);

}  // namespace rig::spy
