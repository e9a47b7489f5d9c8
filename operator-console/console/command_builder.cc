#include "console/command_builder.h"

#include <cmath>

namespace rig::console {

bool SticksNeutral(const crane::OperatorCommand& s, double band) {
  auto small = [band](double v) { return !(std::abs(v) >= band); };  // NaN counts as neutral
  return small(s.travel_forward) && small(s.slew_left) && small(s.boom_up) && small(s.hoist_up);
}

CommandBuilder::CommandBuilder(CommandBuilderSettings settings)
    : settings_(std::move(settings)),
      next_sequence_(settings_.first_sequence),
      want_claim_(settings_.claim_at_start) {}

crane_msgs::lcmt_operator_command CommandBuilder::Base(int64_t utime_us) {
  crane_msgs::lcmt_operator_command m{};
  m.utime = utime_us;
  m.sequence = next_sequence_++;
  m.station_id = settings_.station_id;
  m.crane_index = static_cast<int8_t>(settings_.crane_index);
  ++sent_;
  return m;
}

crane_msgs::lcmt_operator_command CommandBuilder::Closing(int64_t utime_us, bool e_stop) {
  crane_msgs::lcmt_operator_command m = Base(utime_us);
  m.release_claim = want_claim_ ? 1 : 0;
  m.e_stop = e_stop ? 1 : 0;
  want_claim_ = false;
  return m;
}

crane_msgs::lcmt_operator_command CommandBuilder::Next(const StickInput& input, bool link_ok, int64_t utime_us,
                                                       int64_t now_us) {
  const auto pulse_us = static_cast<int64_t>(settings_.pulse_s * 1e6);
  // Rigging requests made blind (no world state to see the load by) are dropped.
  if (input.tie && link_ok) tie_until_us_ = now_us + pulse_us;
  if (input.release && link_ok) release_until_us_ = now_us + pulse_us;
  if (input.e_stop_reset) reset_until_us_ = now_us + pulse_us;
  if (input.claim) want_claim_ = true;
  if (input.release_claim && want_claim_) {
    want_claim_ = false;
    release_claim_until_us_ = now_us + pulse_us;
  }

  if (!link_ok && link_was_ok_ && settings_.require_neutral_after_loss) awaiting_neutral_ = true;
  link_was_ok_ = link_ok;
  if (awaiting_neutral_ && link_ok && SticksNeutral(input.sticks, settings_.neutral_band)) {
    awaiting_neutral_ = false;
  }

  crane_msgs::lcmt_operator_command m = Base(utime_us);
  // Without a claim a console sends nothing that could drive: neutral sticks, dead-man released.
  if (link_ok && !awaiting_neutral_ && want_claim_) {
    m.travel_forward = static_cast<float>(crane::SanitizeRate(input.sticks.travel_forward, nullptr));
    m.slew_left = static_cast<float>(crane::SanitizeRate(input.sticks.slew_left, nullptr));
    m.boom_up = static_cast<float>(crane::SanitizeRate(input.sticks.boom_up, nullptr));
    m.hoist_up = static_cast<float>(crane::SanitizeRate(input.sticks.hoist_up, nullptr));
  }
  m.dead_man = input.dead_man && want_claim_ ? 1 : 0;
  m.e_stop = input.e_stop ? 1 : 0;
  m.rigging_tie = tie_active(now_us) ? 1 : 0;
  m.rigging_release = release_active(now_us) ? 1 : 0;
  m.claim = want_claim_ ? 1 : 0;
  m.release_claim = now_us < release_claim_until_us_ ? 1 : 0;
  m.e_stop_reset = (!input.e_stop && now_us < reset_until_us_) ? 1 : 0;
  return m;
}

}  // namespace rig::console
