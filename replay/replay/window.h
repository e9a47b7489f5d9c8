// rig-replay's window (SDL2 + Dear ImGui): play/pause, step, speed, the timeline to scrub with the
// session's markers on it (alarms, collisions, LMI blocks, faults, backtracks; hover for the
// text, red for the critical ones) and the loop range shaded, seek by sim time, loop from / to
// the playhead, the channel filter, and the marker list (a click goes there). Every control sends
// the same command words as the terminal (commands.h), through the ReplayLoop.
#pragma once

#include <csignal>

#include "replay/options.h"
#include "replay/replay_loop.h"

namespace rig::replay {

// Runs until the window is closed, the loop ends or *stop is set (a signal); the exit code.
int RunWindow(ReplayLoop* loop, const Options& options, const volatile std::sig_atomic_t* stop);

}  // namespace rig::replay
