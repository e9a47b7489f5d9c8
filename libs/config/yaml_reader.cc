#include "config/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace rig::config {
namespace {

std::string Where(const std::string& file, const YAML::Node& node) {
  std::ostringstream s;
  s << file;
  if (node.IsDefined() && node.Mark().line >= 0) s << ":" << node.Mark().line + 1;
  return s.str();
}

}  // namespace

std::string FormatNumber(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string UnreadableFileReason(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) return "it does not exist";
  if (error) return error.message();
  if (status.type() == fs::file_type::directory) return "it is a directory";
  // Checked before opening: a FIFO or a device would block or never end.
  if (status.type() != fs::file_type::regular) return "it is not a regular file";
  if (!std::ifstream(path).is_open()) return "it cannot be opened for reading";
  return "";
}

YAML::Node LoadYamlFile(const std::string& path) {
  const std::string reason = UnreadableFileReason(path);
  if (!reason.empty()) throw ConfigError(path + ": cannot open the file: not a readable file (" + reason + ")");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const std::exception& e) {  // a read error of the stream (std::ios_base::failure)
    throw ConfigError(path + ": cannot read the file: " + e.what());
  }
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(Where(file_, node_) + ": key '" + path_ + "': expected a map of keys");
  }
  CheckUniqueKeys();
}

// Checked here rather than by one walk over the whole document after loading, so that every map
// read through a MapReader is covered whatever its source (a file or a string) and the error
// carries the key path.
void MapReader::CheckUniqueKeys() const {
  std::map<std::string, YAML::Mark> first;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;  // a complex key is refused by Finish() as unknown
    const YAML::Mark mark = kv.first.Mark();
    const auto [it, fresh] = first.emplace(kv.first.Scalar(), mark);
    if (fresh) continue;
    const auto at = [](const YAML::Mark& m) {
      return "line " + std::to_string(m.line + 1) + " column " + std::to_string(m.column + 1);
    };
    throw ConfigError(Where(file_, kv.first) + ": key '" + KeyPath(kv.first.Scalar()) + "': duplicate key: given at " +
                      at(it->second) + " and again at " + at(mark) + "; a key may appear only once in a map");
  }
}

int MapReader::KeyLine(const std::string& key) const {
  const YAML::Node child = node_[key];
  return (child.IsDefined() ? child : node_).Mark().line + 1;
}

std::string MapReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::Fail(const std::string& key, const std::string& message) const {
  const YAML::Node child = node_[key];
  throw ConfigError(Where(file_, child.IsDefined() ? child : node_) + ": key '" + KeyPath(key) + "': " + message);
}

bool MapReader::Has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node MapReader::Get(const std::string& key, bool required) {
  used_.insert(key);
  YAML::Node child = node_[key];
  if (!child.IsDefined() && required) Fail(key, "required key is missing");
  return child;
}

void MapReader::Number(const std::string& key, double* out, double min, double max, bool required) {
  YAML::Node n = Get(key, required);
  if (!n.IsDefined()) return;
  double v = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected a number in [" + FormatNumber(min) + ", " + FormatNumber(max) + "]");
  }
  if (!std::isfinite(v) || v < min || v > max) {
    Fail(key, "value " + n.Scalar() + " is outside the allowed range [" + FormatNumber(min) + ", " +
                  FormatNumber(max) + "]");
  }
  *out = v;
}

void MapReader::NumberOrAuto(const std::string& key, double* out, double min, double max) {
  YAML::Node n = node_[key];
  if (n.IsDefined() && n.IsScalar() && n.Scalar() == "auto") {
    used_.insert(key);
    *out = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  Number(key, out, min, max);
}

void MapReader::Integer(const std::string& key, int* out, int min, int max, bool required) {
  double v = *out;
  Number(key, &v, min, max, required);
  if (v != std::floor(v)) Fail(key, "expected a whole number");
  *out = static_cast<int>(v);
}

void MapReader::Bool(const std::string& key, bool* out, bool required) {
  YAML::Node n = Get(key, required);
  if (!n.IsDefined()) return;
  try {
    *out = n.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected true or false");
  }
}

void MapReader::String(const std::string& key, std::string* out, bool required) {
  YAML::Node n = Get(key, required);
  if (!n.IsDefined()) return;
  if (!n.IsScalar()) Fail(key, "expected a string");
  *out = n.Scalar();
}

void MapReader::Vector3(const std::string& key, Eigen::Vector3d* out, double min, double max, bool required) {
  YAML::Node n = Get(key, required);
  if (!n.IsDefined()) return;
  if (!n.IsSequence() || n.size() != 3) Fail(key, "expected a list of 3 numbers");
  for (int i = 0; i < 3; ++i) {
    double v = 0.0;
    try {
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(v) || v < min || v > max) {
      Fail(key, "element " + std::to_string(i) + " = " + n[i].Scalar() + " is outside the allowed range [" +
                    FormatNumber(min) + ", " + FormatNumber(max) + "]");
    }
    (*out)[i] = v;
  }
}

void MapReader::StringList(const std::string& key, std::vector<std::string>* out, bool required) {
  YAML::Node n = Get(key, required);
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) Fail(key, "expected a list of strings");
  out->clear();
  for (const YAML::Node& e : n) {
    if (!e.IsScalar()) Fail(key, "expected a list of strings");
    out->push_back(e.Scalar());
  }
}

MapReader MapReader::Map(const std::string& key) {
  YAML::Node n = Get(key, true);
  if (!n.IsMap()) Fail(key, "expected a map of keys");
  return MapReader(n, file_, KeyPath(key));
}

std::vector<MapReader> MapReader::MapList(const std::string& key, bool required) {
  YAML::Node n = Get(key, required);
  std::vector<MapReader> out;
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) Fail(key, "expected a list");
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw ConfigError(Where(file_, n[i]) + ": key '" + path + "': expected a map of keys");
    out.emplace_back(n[i], file_, path);
  }
  return out;
}

YAML::Node MapReader::Raw(const std::string& key) { return Get(key, false); }

void MapReader::Finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) {
      throw ConfigError(Where(file_, kv.first) + ": key '" + KeyPath(key) + "': unknown key");
    }
  }
}

}  // namespace rig::config
