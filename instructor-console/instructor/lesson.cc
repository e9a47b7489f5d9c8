#include "instructor/lesson.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "config/yaml_reader.h"

namespace rig::instructor {
namespace {

std::vector<std::string> Words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

double SimS(const crane_msgs::lcmt_world_state& w) { return w.utime * 1e-6; }

}  // namespace

Lesson LoadLesson(const std::string& path) {
  const YAML::Node root = config::LoadYamlFile(path);
  config::MapReader top(root, path, "");
  config::MapReader r = top.Map("lesson");
  Lesson lesson;
  lesson.file = path;
  r.String("name", &lesson.name, true);
  r.Number("step_timeout_s", &lesson.step_timeout_s, 1.0, 86400.0);
  for (config::MapReader& s : r.MapList("steps", true)) {
    LessonStep step;
    step.line = s.line();
    s.Number("at_s", &step.at_s, 0.0, 1e7);
    s.Number("when_tilt_deg", &step.when_tilt_deg, 0.0, 90.0);
    s.Number("after_s", &step.after_s, 0.0, 1e7);
    const int triggers = (step.at_s >= 0) + (step.when_tilt_deg >= 0) + (step.after_s >= 0);
    if (triggers > 1) {
      s.Fail(step.after_s >= 0 ? "after_s" : "when_tilt_deg", "a step has one moment: at_s, when_tilt_deg or after_s");
    }
    std::string words, label;
    s.String("do", &words, true);
    s.String("label", &label);
    std::vector<std::string> parsed = Words(words);
    if (!label.empty()) {
      parsed.push_back("--label");
      parsed.push_back(label);
    }
    const std::string why = ParseAction(parsed, &step.action);
    if (!why.empty()) s.Fail("do", why);
    if (!label.empty()) step.action.words = words + " --label '" + label + "'";
    s.Finish();
    lesson.steps.push_back(step);
  }
  if (lesson.steps.empty()) r.Fail("steps", "a lesson needs at least one step");
  r.Finish();
  top.Finish();
  return lesson;
}

int RunLesson(const Lesson& lesson, Link* link, double confirm_s) {
  double last_taken_s = 0.0;
  const int n = static_cast<int>(lesson.steps.size());
  for (int i = 0; i < n; ++i) {
    const LessonStep& step = lesson.steps[static_cast<size_t>(i)];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(lesson.step_timeout_s);
    auto due = [&](const crane_msgs::lcmt_world_state* w) {
      if (w == nullptr) return false;
      if (step.at_s >= 0) return SimS(*w) >= step.at_s;
      if (step.when_tilt_deg >= 0) return w->load_tilt_rad * 180.0 / M_PI >= step.when_tilt_deg;
      if (step.after_s >= 0) return SimS(*w) >= last_taken_s + step.after_s;
      return true;
    };
    while (!due(link->world()) && std::chrono::steady_clock::now() < deadline) link->Spin(20);
    if (!due(link->world())) {
      std::fprintf(stderr, "instructor-console: lesson '%s' step %d/%d (%s:%d) never came within %.0f s: %s\n",
                   lesson.name.c_str(), i + 1, n, lesson.file.c_str(), step.line, lesson.step_timeout_s,
                   link->world() ? "its moment was not reached" : "no world state from physics-proc");
      return 1;
    }
    const double at = SimS(*link->world());
    const int32_t epoch = link->world()->epoch;
    const Outcome o = link->Send(step.action, confirm_s);
    if (o.confirmed && !o.refused && step.action.code == 6) {
      // The backtrack's report comes before the first world state of the new epoch: the next
      // step's moment is judged on the restored timeline, not the abandoned one.
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(confirm_s);
      while (link->world()->epoch == epoch && std::chrono::steady_clock::now() < until) link->Spin(20);
    }
    if (!o.confirmed || o.refused) {
      std::fprintf(stderr, "instructor-console: lesson '%s' step %d/%d (%s:%d) at sim %.3f s: %s %s\n",
                   lesson.name.c_str(), i + 1, n, lesson.file.c_str(), step.line, at, step.action.words.c_str(),
                   o.refused ? ("refused: " + o.report).c_str()
                             : o.publish_failed ? "cannot publish on LCM" : "not confirmed by physics-proc");
      return 1;
    }
    last_taken_s = link->world() ? SimS(*link->world()) : at;
    std::printf("instructor-console: lesson step %d/%d at sim %.3f s: %s%s%s\n", i + 1, n, at,
                step.action.words.c_str(), o.report.empty() ? " (done)" : " -> ", o.report.c_str());
    std::fflush(stdout);
  }
  std::printf("instructor-console: lesson '%s' done: %d steps\n", lesson.name.c_str(), n);
  return 0;
}

}  // namespace rig::instructor
