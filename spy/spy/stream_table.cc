#include "spy/stream_table.h"

namespace rig::spy {
namespace {

using Json = nlohmann::ordered_json;

// Each reader: false with *error naming the key when the value is missing or of another type.
bool Int(const Json& o, const char* key, int64_t* out, std::string* error) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number_integer())
    return *error = std::string("\"") + key + "\" is not an integer", false;
  *out = it->get<int64_t>();
  return true;
}

bool Real(const Json& o, const char* key, double* out, bool null_ok, std::string* error) {
  const auto it = o.find(key);
  if (it != o.end() && null_ok && it->is_null()) return *out = -1.0, true;
  if (it == o.end() || !it->is_number()) return *error = std::string("\"") + key + "\" is not a number", false;
  *out = it->get<double>();
  return true;
}

bool Text(const Json& o, const char* key, std::string* out, bool null_ok, std::string* error) {
  const auto it = o.find(key);
  if (it != o.end() && null_ok && it->is_null()) return out->clear(), true;
  if (it == o.end() || !it->is_string()) return *error = std::string("\"") + key + "\" is not a string", false;
  *out = it->get<std::string>();
  return true;
}

bool Counts(const Json& o, const char* key, std::vector<std::pair<std::string, int64_t>>* out, std::string* error) {
  const auto it = o.find(key);
  out->clear();
  if (it == o.end()) return true;  // a spy older than the key: none
  if (!it->is_object()) return *error = std::string("\"") + key + "\" is not an object", false;
  for (const auto& [name, n] : it->items()) {
    if (!n.is_number_integer()) return *error = std::string("\"") + key + "\"." + name + " is not an integer", false;
    out->emplace_back(name, n.get<int64_t>());
  }
  return true;
}

bool Row(const Json& c, ChannelRow* row, std::string* error) {
  if (!c.is_object()) return *error = "a channel is not an object", false;
  if (!Text(c, "channel", &row->channel, false, error) || !Text(c, "type", &row->type, false, error) ||
      !Int(c, "messages", &row->messages, error) || !Int(c, "refused", &row->refused, error) ||
      !Counts(c, "refused_reasons", &row->refused_reasons, error) || !Real(c, "rate_hz", &row->rate_hz, true, error) ||
      !Real(c, "mean_bytes", &row->mean_bytes, false, error) || !Int(c, "largest_bytes", &row->largest_bytes, error) ||
      !Counts(c, "senders", &row->senders, error)) {
    *error = "channel " + (row->channel.empty() ? std::string("?") : row->channel) + ": " + *error;
    return false;
  }
  const auto last = c.find("last");
  row->last = last == c.end() ? Json() : *last;
  if (!row->last.is_null() && !row->last.is_object())
    return *error = row->channel + ": \"last\" is not an object", false;
  return true;
}

}  // namespace

const ChannelRow* StreamTable::Find(const std::string& channel) const {
  for (const ChannelRow& c : channels) {
    if (c.channel == channel) return &c;
  }
  return nullptr;
}

bool ParseStreamLine(const std::string& line, StreamTable* table, std::string* error) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    *error = std::string("not JSON: ") + e.what();
    return false;
  }
  if (!j.is_object()) return *error = "not a JSON object", false;
  StreamTable t;
  const auto final = j.find("final");
  t.final = final != j.end() && final->is_boolean() && final->get<bool>();
  if (!Int(j, "stream_line", &t.stream_line, error) || !Real(j, "elapsed_s", &t.elapsed_s, false, error) ||
      !Text(j, "source", &t.source, false, error) || !Text(j, "error", &t.error, true, error) ||
      !Int(j, "fragments_not_reassembled", &t.fragments, error)) {
    return false;
  }
  const auto channels = j.find("channels");
  if (channels == j.end() || !channels->is_array()) return *error = "\"channels\" is not an array", false;
  t.channels.resize(channels->size());
  for (size_t i = 0; i < channels->size(); ++i) {
    if (!Row((*channels)[i], &t.channels[i], error)) return false;
  }
  *table = std::move(t);
  return true;
}

}  // namespace rig::spy
