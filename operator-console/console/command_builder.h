// From the operator's input to the lcmt_operator_command the console publishes at 50 Hz.
//
// Contract of every message (see lcmtypes/lcmt_operator_command.lcm):
//   utime     wall time at sending (the caller's clock), microseconds
//   sequence  strictly increasing; starts at the wall time in microseconds at start-up so that
//             a restarted console with the same station name is not taken for a stale one
//             (physics ignores sequences not newer than the last one seen from the station)
//   claim     true from the operator's claim action (or from the start, claim_at_start, for
//             the scripted trainee) until their release action: physics gives a free crane to
//             the first claimer
//   release_claim, e_stop_reset, rigging_tie, rigging_release: true for pulse_s after each
//             request (physics acts on the rising edge; holding it 0.5 s survives lost
//             datagrams). Rigging requests made while the link is down are dropped: nobody
//             should release rigging blind. e_stop_reset is never sent with e_stop set.
//   e_stop    the console's latch (OperatorControls): set by the e-stop key or button, cleared
//             only by the deliberate reset action, which also sends e_stop_reset
//
// Without a claim the sticks go out neutral with the dead-man released (the e-stop still counts).
// Link safety: while the physics link is down every stick is sent neutral. Optionally
// (require_neutral_after_loss, for a human at the sticks) the sticks stay neutral after the link
// returns until the operator has brought every stick back to neutral once, so that a stick held
// over during the loss does not move the crane the instant the link is back.
// Not thread-safe; one per console.
#pragma once

#include <cstdint>
#include <string>

#include "crane/axis_control.h"
#include "crane_msgs/lcmt_operator_command.hpp"

namespace rig::console {

// What the operator (or the scripted trainee) does in one control period.
struct StickInput {
  crane::OperatorCommand sticks;  // operator sense, -1..1 of each axis's maximum speed
  bool dead_man = false;          // enable held
  bool e_stop = false;            // e-stop latched at this console (OperatorControls)
  bool e_stop_reset = false;      // the reset action was completed this period (edge)
  bool claim = false;             // the operator asked to claim the crane this period (edge)
  bool release_claim = false;     // the operator gave the crane up this period (edge)
  bool tie = false;               // a tie request was made this period (edge)
  bool release = false;           // a release request was made this period (edge)
};

struct CommandBuilderSettings {
  std::string station_id = "station-main";
  int crane_index = 0;                     // 0 main, 1 tail
  int64_t first_sequence = 0;              // see above: the wall time at start-up, microseconds
  bool require_neutral_after_loss = true;  // false for the scripted trainee
  bool claim_at_start = false;             // true for the scripted trainee
  double pulse_s = 0.5;                    // tie / release request duration
  double neutral_band = 0.05;              // |stick| below this counts as neutral
};

class CommandBuilder {
 public:
  explicit CommandBuilder(CommandBuilderSettings settings);

  // The next message. `link_ok`: the physics link is up. utime_us: wall clock (goes into the
  // message); now_us: the monotonic clock that times the pulses. Sticks are sanitised
  // (NaN -> 0, clamped to -1..1) so that physics never rejects the console's own message.
  crane_msgs::lcmt_operator_command Next(const StickInput& input, bool link_ok, int64_t utime_us, int64_t now_us);

  // A message with every stick neutral, the dead-man released, no requests and the claim
  // released: what the console sends while it shuts down (an e-stop latched at the console is
  // still sent, so that closing a console never clears one).
  crane_msgs::lcmt_operator_command Closing(int64_t utime_us, bool e_stop);

  // True while sticks are held neutral after a link loss until they return to neutral.
  bool awaiting_neutral() const { return awaiting_neutral_; }
  bool claimed() const { return want_claim_; }  // the console asks for its crane
  // Physics restarted: the old claim means nothing in the new world; the operator claims again.
  void DropClaim() { want_claim_ = false; }
  bool tie_active(int64_t now_us) const { return now_us < tie_until_us_; }
  bool release_active(int64_t now_us) const { return now_us < release_until_us_; }
  int64_t sent() const { return sent_; }
  const CommandBuilderSettings& settings() const { return settings_; }

 private:
  crane_msgs::lcmt_operator_command Base(int64_t utime_us);

  CommandBuilderSettings settings_;
  int64_t next_sequence_;
  int64_t tie_until_us_ = INT64_MIN;
  int64_t release_until_us_ = INT64_MIN;
  int64_t release_claim_until_us_ = INT64_MIN;
  int64_t reset_until_us_ = INT64_MIN;
  bool want_claim_ = false;
  bool awaiting_neutral_ = false;
  bool link_was_ok_ = false;
  int64_t sent_ = 0;
};

// True if every stick is within `band` of neutral.
bool SticksNeutral(const crane::OperatorCommand& sticks, double band);

}  // namespace rig::console
