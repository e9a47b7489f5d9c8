// operator-console: one trainee station for one crane. Flags in console/options.h; the loop in
// console/console_app.h; the window in console/window_ui.h.
//   operator-console --crane tail --station station-b
//   operator-console --crane main --headless --script configs/plans/tailing_lift.yaml
//                    --scenario configs/tailing_lift.yaml --summary out/console-main.json
//   operator-console --replay --crane main --roster out/session-X/roster.yaml   (rig-replay's)
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <memory>

#include "config/rig_config.h"
#include "console/console_app.h"
#include "console/input_mapping.h"
#include "console/options.h"
#include "console/window_ui.h"
#include "transport/channels.h"
#include "transport/publisher.h"
#include "transport/roster.h"

namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop.store(true); }

// A live station: its roster and key, the check that it may drive its crane (station_id is
// filled from the key), the session's URL. kExitOk, or the exit code after a message.
int LiveIdentity(rig::console::ConsoleOptions* options, rig::transport::SessionIdentity* identity, std::string* url) {
  using namespace rig::console;
  try {
    *identity = rig::transport::LoadSessionIdentity(options->roster_file, options->key_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "operator-console: %s\n", e.what());
    return kExitBadFile;
  }
  const rig::transport::RosterMember* me = identity->roster->Find(identity->key.id);
  if (!options->station_id.empty() && options->station_id != identity->key.id) {
    std::fprintf(stderr, "operator-console: --station %s is not the key's id '%s'\n", options->station_id.c_str(),
                 identity->key.id.c_str());
    return kExitBadArguments;
  }
  options->station_id = identity->key.id;
  if (me->role != rig::transport::Role::kOperator || me->crane != options->crane_name) {
    std::fprintf(stderr, "operator-console: the roster does not let '%s' drive the %s crane (%s%s%s)\n",
                 me->id.c_str(), options->crane_name.c_str(), rig::transport::RoleName(me->role),
                 me->crane.empty() ? "" : " of ", me->crane.c_str());
    return kExitBadArguments;
  }
  try {
    *url = rig::transport::ResolveLcmUrl(options->lcm_url.empty() ? identity->roster->lcm_url : options->lcm_url);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "operator-console: %s\n", e.what());
    return kExitBadArguments;
  }
  return kExitOk;
}

// A replay console: the roster if given (it checks the recorded signatures; no key, no station)
// and rig-replay's URL (--lcm-url, else transport::kReplayLcmUrl).
int ReplayIdentity(const rig::console::ConsoleOptions& options, rig::transport::SessionIdentity* identity,
                   std::string* url) {
  using namespace rig::console;
  if (!options.roster_file.empty()) {
    try {
      identity->roster =
          std::make_shared<const rig::transport::Roster>(rig::transport::LoadRoster(options.roster_file));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "operator-console: %s\n", e.what());
      return kExitBadFile;
    }
  } else {
    std::fprintf(stderr, "operator-console: --replay without --roster: the recorded packets are shown unverified\n");
  }
  *url = options.lcm_url.empty() ? rig::transport::kReplayLcmUrl : options.lcm_url;
  std::string why;
  if (!rig::transport::CheckLcmUrl(*url, &why)) {
    std::fprintf(stderr, "operator-console: %s\n", why.c_str());
    return kExitBadArguments;
  }
  return kExitOk;
}

rig::console::ConsoleAppSettings SettingsOf(const rig::console::ConsoleOptions& options) {
  rig::console::ConsoleAppSettings settings;
  settings.frame_period_s = 1.0 / options.max_fps;
  return settings;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rig::console;
  ConsoleOptions options;  // station_id is filled from the key below
  std::string error;
  if (!ParseOptions(argc, argv, &options, &error)) {
    std::fprintf(stderr, "operator-console: %s\n%s", error.c_str(), UsageText());
    return kExitBadArguments;
  }
  if (options.help) {
    std::fputs(UsageText(), stdout);
    return kExitOk;
  }
  // Without a display SDL may fall back to a dummy video driver and run a window nobody sees:
  // say so at once instead.
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const char* driver = std::getenv("SDL_VIDEODRIVER");
  if (!options.headless && (display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0') &&
      (driver == nullptr || *driver == '\0')) {
    std::fprintf(stderr,
                 "operator-console: no display ($DISPLAY is not set): give --headless (with --script) to run without "
                 "a window, or start it on an X display (e.g. xvfb-run)\n");
    return kExitCannotStart;
  }

  rig::physics::Scenario scenario;
  rig::physics::Plan plan;
  GamepadMapping mapping = DefaultGamepadMapping();
  const bool scripted = !options.script_file.empty();
  try {
    if (!options.scenario_file.empty()) {
      scenario = rig::config::LoadScenario(options.scenario_file);
      if (options.crane_index >= static_cast<int>(scenario.cranes.size())) {
        std::fprintf(stderr, "operator-console: %s has no crane %d\n", options.scenario_file.c_str(),
                     options.crane_index);
        return kExitBadFile;
      }
    }
    if (scripted) plan = rig::config::LoadPlan(options.script_file, scenario);
    if (!options.headless) {
      if (options.mapping_explicit || std::filesystem::exists(options.mapping_file)) {
        mapping = LoadGamepadMapping(options.mapping_file);
      } else {
        std::fprintf(stderr, "operator-console: %s not found, using the built-in gamepad mapping\n",
                     options.mapping_file.c_str());
      }
    }
  } catch (const rig::config::ConfigError& e) {
    std::fprintf(stderr, "operator-console: %s\n", e.what());
    return kExitBadFile;
  }

  rig::transport::SessionIdentity identity;
  std::string url;
  const int opened =
      options.replay ? ReplayIdentity(options, &identity, &url) : LiveIdentity(&options, &identity, &url);
  if (opened != kExitOk) return opened;
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "operator-console: cannot open LCM at %s\n", url.c_str());
    return kExitCannotStart;
  }

  std::unique_ptr<WindowFrontEnd> window;
  if (!options.headless) {
    WindowSettings w;
    w.width = options.window_width;
    w.height = options.window_height;
    w.x = options.window_x;
    w.y = options.window_y;
    w.title = options.replay ? "REPLAY - " + options.crane_name + " crane - operator console"
                             : options.station_id + " - " + options.crane_name + " crane - operator console";
    w.replay = options.replay;
    w.station = options.station_id;
    w.crane = options.crane_name;
    w.gamepad_index = options.gamepad_index;
    w.virtual_gamepad_file = options.virtual_gamepad_file;
    w.screenshot_file = options.screenshot_file;
    w.figures_file = options.figures_file;
    window = WindowFrontEnd::Create(w, mapping, &error);
    if (window == nullptr) {
      std::fprintf(stderr, "operator-console: cannot open the window: %s (use --headless)\n", error.c_str());
      return kExitCannotStart;
    }
  }

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const bool have_scenario = !options.scenario_file.empty();
  ConsoleApp app(options, &lcm, window.get(), have_scenario ? &scenario : nullptr, scripted ? &plan : nullptr,
                 SettingsOf(options), &identity);
  const RunResult result = app.Run(&g_stop);

  std::fprintf(stderr, "operator-console: %s; received:\n%s\n", result.reason.c_str(),
               app.subscriber().Summary().c_str());
  int exit_code = result.exit_code;
  if (!options.summary_file.empty() && !WriteSummary(options.summary_file, result.summary, &error)) {
    std::fprintf(stderr, "operator-console: %s\n", error.c_str());
    if (exit_code == kExitOk) exit_code = kExitBadFile;  // a lost record is not "done"
  }
  if (window != nullptr && !options.screenshot_file.empty()) {
    if (!window->WriteScreenshot(&error)) {
      std::fprintf(stderr, "operator-console: screenshot: %s\n", error.c_str());
      if (exit_code == kExitOk) exit_code = kExitBadFile;
    }
  }
  if (window != nullptr && !options.figures_file.empty()) {
    if (!window->WriteFigures(&error)) {
      std::fprintf(stderr, "operator-console: --dump-figures: %s\n", error.c_str());
      if (exit_code == kExitOk) exit_code = kExitBadFile;
    }
  }
  return exit_code;
}
