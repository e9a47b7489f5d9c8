// Helpers of the config tests: the shipped files as text, edited copies written to the build
// tree, and the ConfigError text of loading them.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "config/rig_config.h"

namespace rig::config::test {

inline const std::string kConfigs = std::string(RIG_SOURCE_DIR) + "/configs";

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The first occurrence of `from` replaced by `to`; a test failure if there is none.
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle` in `text` (0 if absent).
inline int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// configs/tailing_lift.yaml with its scene path made absolute (same lines), so that a copy
// anywhere loads the shipped scene.
inline std::string ShippedScenario() {
  return Replace(ReadFile(kConfigs + "/tailing_lift.yaml"), "scene: scenes/frame_2682.yaml",
                 "scene: " + kConfigs + "/scenes/frame_2682.yaml");
}

// Writes `text` into the build tree (RIG_TEST_WORK_DIR) and removes it again. The running
// test's name keeps parallel test processes apart.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(std::string(RIG_TEST_WORK_DIR) + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
              "_" + name) {
    std::filesystem::create_directories(RIG_TEST_WORK_DIR);
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The ConfigError text of loading `text` as a scenario (or a scene, or a plan for the shipped
// scenario); "no error" if it loads.
inline std::string ScenarioError(const std::string& text) {
  TempFile f("bad_scenario_test.yaml", text);
  try {
    LoadScenario(f.path());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

inline std::string SceneError(const std::string& text) {
  TempFile f("bad_scene_test.yaml", text);
  try {
    LoadSteelFrame(f.path());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

inline std::string PlanError(const std::string& text) {
  const physics::Scenario s = LoadScenario(kConfigs + "/tailing_lift.yaml");
  TempFile f("bad_plan_test.yaml", text);
  try {
    LoadPlan(f.path(), s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace rig::config::test
