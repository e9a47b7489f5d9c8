// The operator's controls as a crane's: what the keyboard and the gamepad give each frame (raw
// levels) turned into the console's latches and one-shot requests (StickInput).
//
//   e-stop   latches on the press of its key or button; a second press changes nothing
//   reset    a different, deliberate action: the reset key or button pressed (a fresh press,
//            with the e-stop key up) and held for reset_hold_s (1 s) clears the console's latch
//            and sends one e_stop_reset request; physics then wants the sticks at neutral with
//            the dead-man held before the crane moves again
//   claim / release claim, tie, release rigging: one request on each press
//   focus    without keyboard focus the keyboard contributes nothing (its sticks neutral, its
//            dead-man released), so keys typed into another station's window never reach
//            this one; the gamepad (a station's own device) still counts
// Pure logic on a monotonic clock in microseconds; no SDL. Not thread-safe.
#pragma once

#include <cstdint>

#include "console/command_builder.h"

namespace rig::console {

// One frame's raw state of the keyboard and the gamepad together (levels, not edges).
struct RawControls {
  crane::OperatorCommand sticks;  // shaped stick positions, operator sense, -1..1
  bool dead_man = false;
  bool e_stop = false;  // e-stop key or button down
  bool reset = false;   // e-stop reset key or button down
  bool claim = false;
  bool release_claim = false;
  bool tie = false;
  bool release = false;
};

struct OperatorControlsSettings {
  double reset_hold_s = 1.0;  // the reset key must be held this long
};

class OperatorControls {
 public:
  explicit OperatorControls(OperatorControlsSettings settings = OperatorControlsSettings());

  // Turns this frame's raw controls into *out: sticks and dead-man as they are, the e-stop
  // latch, and the edges of the one-shot requests. Edges already set in *out (not yet sent)
  // are kept.
  void Update(const RawControls& raw, int64_t now_us, StickInput* out);

  bool e_stop_latched() const { return e_stop_latched_; }
  // 0 while the reset key is up, rising to 1 as it is held (for the progress bar).
  double reset_progress(int64_t now_us) const;

 private:
  OperatorControlsSettings settings_;
  RawControls previous_;
  bool e_stop_latched_ = false;
  int64_t reset_down_since_us_ = -1;  // -1: key up
  bool reset_done_ = false;           // this hold already reset: release the key to reset again
};

}  // namespace rig::console
