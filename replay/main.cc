// rig-replay: a recorded session played back onto LCM (see replay/options.h for the flags and
// replay/commands.h for the commands). Exit 0 when it ends as asked, 1 on a setup error, 2 on a
// bad command line.
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include "replay/options.h"
#include "replay/replay_loop.h"
#include "replay/window.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  rig::replay::Options options;
  std::string error;
  if (!rig::replay::ParseOptions(argc, argv, &options, &error)) {
    std::fprintf(stderr, "rig-replay: %s\n%s", error.c_str(), rig::replay::kUsage);
    return 2;
  }
  if (options.help) {
    std::fprintf(stdout, "%s%s\n", rig::replay::kUsage, rig::replay::kCommandHelp);
    return 0;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  rig::replay::ReplayLoop loop;
  if (!loop.Start(options, &error)) {
    std::fprintf(stderr, "rig-replay: %s\n", error.c_str());
    return 1;
  }
  if (options.window) return rig::replay::RunWindow(&loop, options, &g_stop);
  while (g_stop == 0 && loop.Tick()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return loop.exit_code();
}
