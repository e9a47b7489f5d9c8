#include "console/operator_controls.h"

#include <algorithm>

namespace rig::console {

OperatorControls::OperatorControls(OperatorControlsSettings settings) : settings_(settings) {}

void OperatorControls::Update(const RawControls& raw, int64_t now_us, StickInput* out) {
  auto pressed = [](bool now, bool before) { return now && !before; };
  if (pressed(raw.e_stop, previous_.e_stop)) e_stop_latched_ = true;
  if (!raw.reset || raw.e_stop) {
    // Released, or pressed together with the e-stop: no reset from a hand on both.
    reset_down_since_us_ = -1;
    reset_done_ = false;
  } else if (reset_down_since_us_ < 0 && !previous_.reset) {
    // Only a fresh press starts the hold: a reset key already held (stuck, taped, leaned on)
    // when the e-stop was pressed or released does nothing until it is let go.
    reset_down_since_us_ = now_us;
  }
  if (reset_down_since_us_ >= 0 && !reset_done_ &&
      now_us - reset_down_since_us_ >= static_cast<int64_t>(settings_.reset_hold_s * 1e6)) {
    reset_done_ = true;
    e_stop_latched_ = false;
    out->e_stop_reset = true;
  }
  out->sticks = raw.sticks;
  out->dead_man = raw.dead_man;
  out->e_stop = e_stop_latched_;
  out->claim |= pressed(raw.claim, previous_.claim);
  out->release_claim |= pressed(raw.release_claim, previous_.release_claim);
  out->tie |= pressed(raw.tie, previous_.tie);
  out->release |= pressed(raw.release, previous_.release);
  previous_ = raw;
}

double OperatorControls::reset_progress(int64_t now_us) const {
  if (reset_down_since_us_ < 0) return 0.0;
  if (reset_done_) return 1.0;
  return std::clamp(static_cast<double>(now_us - reset_down_since_us_) / (settings_.reset_hold_s * 1e6), 0.0, 1.0);
}

}  // namespace rig::console
