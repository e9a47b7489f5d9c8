// rig-spy-window: the channel spy's window. tools/rig_spy.py decodes (one decoder for the
// terminal and the window); this program starts it with --stream as a child process and shows
// its lines: see spy/options.h for the flags and spy/window.h for what is shown.
// Exit 0, 1 when the spy died (its last lines on stderr shown and printed) or a file could not be
// written, 2 on a bad command line or without a display.
#include <csignal>
#include <cstdio>
#include <string>

#include "spy/options.h"
#include "spy/window.h"

namespace {
volatile int g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  rig::spy::Options options;
  std::string error;
  if (!rig::spy::ParseOptions(argc, argv, &options, &error)) {
    std::fprintf(stderr, "rig-spy-window: %s\n%s", error.c_str(), rig::spy::kUsage);
    return 2;
  }
  if (options.help) {
    std::fputs(rig::spy::kUsage, stdout);
    return 0;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGPIPE, SIG_IGN);
  return rig::spy::RunSpyWindow(options, &g_stop);
}
