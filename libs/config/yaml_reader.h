// Strict YAML reading for the rig's config files.
//
// Every value is read through a MapReader that knows its file and key path, checks the
// allowed range, and rejects keys nobody asked for and keys given twice. Errors are ConfigError
// with text like
//   configs/scenario.yaml:42: key 'scenario.cranes[0].axes.hoist.max_speed_m_s': value -1 is
//   outside the allowed range [0.001, 10]
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rig::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Why `path` cannot be read as a config file ("it does not exist", "it is a directory", ...), or
// an empty string if it is a regular file that can be opened for reading.
std::string UnreadableFileReason(const std::string& path);

// A number as the error messages print it (shortest of %g at 6 digits: 85, 2.25, 1e+06).
std::string FormatNumber(double value);

// Loads a YAML file; ConfigError naming the file on a missing or unreadable file (a directory,
// say) or a syntax error.
YAML::Node LoadYamlFile(const std::string& path);

class MapReader {
 public:
  // node must be a map whose keys are all different (ConfigError otherwise: yaml-cpp itself keeps
  // duplicate keys and answers lookups with the first). path is the key path for messages
  // ("scenario").
  MapReader(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  // Reads key into *out if present (keeps *out otherwise, unless required), checking the range.
  void Number(const std::string& key, double* out, double min, double max, bool required = false);
  void Integer(const std::string& key, int* out, int min, int max, bool required = false);
  void Bool(const std::string& key, bool* out, bool required = false);
  void String(const std::string& key, std::string* out, bool required = false);
  // "auto" -> NaN; otherwise a number in range.
  void NumberOrAuto(const std::string& key, double* out, double min, double max);
  void Vector3(const std::string& key, Eigen::Vector3d* out, double min, double max, bool required = false);
  void StringList(const std::string& key, std::vector<std::string>* out, bool required = false);

  MapReader Map(const std::string& key);                      // required child map
  std::vector<MapReader> MapList(const std::string& key, bool required = false);
  YAML::Node Raw(const std::string& key);                     // marks the key as used
  std::string KeyPath(const std::string& key) const;

  // Throws ConfigError for the first key that was never read.
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  int line() const { return node_.Mark().line + 1; }  // 1-based line of the map
  // 1-based line of key's value; the map's line if the key is absent.
  int KeyLine(const std::string& key) const;

 private:
  YAML::Node Get(const std::string& key, bool required);
  void CheckUniqueKeys() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace rig::config
