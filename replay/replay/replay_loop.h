// The running player: the log, the LCM publisher it plays onto, the commands from standard
// input, and when to stop (--until, --exit-at-end, --duration-s, quit). The terminal main and
// the window both turn it with Tick(); the window's buttons come in through Command().
#pragma once

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

#include "replay/commands.h"
#include "replay/options.h"
#include "replay/player.h"

namespace rig::replay {

class ReplayLoop {
 public:
  // Opens the log and LCM and applies the start-up flags. False with *error.
  bool Start(const Options& options, std::string* error);
  // One turn: waiting commands, then what the playhead has reached. False once it should end.
  bool Tick();
  // A command line, with its reply printed (and returned).
  CommandResult Command(const std::string& line);

  const Player& player() const { return player_; }
  int64_t NowUs() const;
  int exit_code() const { return exit_code_; }

 private:
  void ReadStdin();
  void PrintStatus(bool force);

  Options options_;
  Player player_;
  std::unique_ptr<lcm::LCM> lcm_;
  Sink sink_;
  int64_t start_wall_us_ = 0;
  int64_t last_status_us_ = 0;
  bool stdin_open_ = true;
  bool status_on_tty_ = false;
  bool quit_ = false;
  int exit_code_ = 0;
  std::string stdin_buffer_;
  int64_t publish_failures_ = 0;
};

}  // namespace rig::replay
