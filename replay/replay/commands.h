// rig-replay's commands, one line each, the same from the terminal and from the window's
// buttons (the window builds these words):
//   play | pause | p (toggles)        speed X (0.1 to 10)
//   seek SIM_S (sim time, s)           goto SESSION_S (seconds since the log's first event)
//   step (one message)                 next (up to the next world state)
//   loop A B (sim s) | loop off        channels all | NAME[,NAME...]
//   markers | status | help | quit
#pragma once

#include <cstdint>
#include <string>

#include "replay/player.h"

namespace rig::replay {

struct CommandResult {
  std::string reply;  // one or more lines for the user; empty: nothing to say
  bool ok = true;     // false: refused (the reply says why)
  bool quit = false;
};

CommandResult RunCommand(const std::string& line, Player* player, int64_t wall_us, const Sink& sink);

// One line: state, speed, sim time, session clock / length, loop, channel filter, end.
std::string StatusLine(const Player& player, int64_t wall_us);

// The markers, one per line: session clock, sim time, kind, text.
std::string MarkerList(const LogIndex& index);

extern const char* const kCommandHelp;

}  // namespace rig::replay
