// Which station drives which crane, the e-stop latch, the zero-position interlock, and what
// happens when a station's link goes quiet.
//
// Rules (per crane):
//   - Claim: a station owns a free crane from its first command with `claim` set, until it
//     sends `release_claim` or its link is lost. Commands from any other station are rejected
//     and counted; commands without `claim` for a free crane are ignored (a console that has
//     not been claimed yet), and counted apart.
//   - Sequence numbers must increase per station; a stale or repeated one is ignored.
//   - Arming: a new owner starts not armed. It arms by sending neutral sticks with the dead-man
//     held while no e-stop is latched; from then on its sticks drive the crane while the
//     dead-man is held.
//   - E-stop: `e_stop` from the owner latches at once (motions stop, the crane disarms). The
//     latch survives a second press, a release of the claim, a link loss and a new claim; only
//     the rising edge of `e_stop_reset` (with `e_stop` clear) from the owner clears it, and the
//     crane then stays not armed until it re-arms at neutral.
//   - Zero-position interlock, per axis: after a dead-man release, a hold, an e-stop or a new
//     claim no axis moves until its stick has been seen at neutral with the dead-man held. The
//     axes whose sticks are still deflected are reported in interlock_mask.
//   - Watchdog: no command from the owner for watchdog_s (wall time) -> the crane is held (its
//     motions ramp to zero under the axis acceleration limits, brakes hold), the owner is
//     dropped (state kLinkLost until the next claim), and it resumes only after a station claims
//     it and re-arms at neutral.
// Pure logic on wall-clock microseconds; no LCM, no physics. Not thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "crane/axis_control.h"
#include "crane_msgs/lcmt_operator_command.hpp"

namespace rig::physics_proc {

struct LinkSettings {
  double watchdog_s = 0.5;     // owner silent this long -> held
  double neutral_band = 0.05;  // |stick| below this counts as neutral for arming and the interlock
};

enum class LinkVerdict {
  kAccepted,
  kRejectedNotOwner,  // another station owns the crane
  kIgnoredUnclaimed,  // crane is free and the command does not claim it (console not claimed yet)
  kIgnoredStale,      // sequence not newer than the last one from that station
  kRejectedBadCrane,  // crane index out of range
};

const char* LinkVerdictName(LinkVerdict verdict);

// lcmt_crane_state.control_state.
enum class ControlState : int8_t {
  kRunning = 0,          // armed, dead-man held
  kNotArmed = 1,         // claimed; waiting for neutral sticks with the dead-man held
  kEStop = 2,            // e-stop latched
  kLinkLost = 3,         // the owner's link was lost: held until a new claim and re-arm
  kFree = 4,             // nobody has claimed it
  kDeadManReleased = 5,  // armed, but the dead-man is released: sticks ignored
};

// "running", "not armed", "e-stop", "link lost", "free", "dead-man released".
const char* ControlStateName(ControlState state);

// Interlock bits, one per crane::Axis (travel, slew, luff, hoist).
inline constexpr uint8_t kAllAxesInterlocked = 0x0F;

// What the simulation must do for one crane after the link layer's decisions.
struct CraneDrive {
  crane::OperatorCommand sticks;  // neutral unless armed with the dead-man held and not interlocked
  bool held = true;
  bool e_stop = false;
  bool tie_requested = false;  // rising edge since the last TakeRequests()
  bool release_requested = false;
  ControlState state = ControlState::kFree;
  uint8_t interlock_mask = 0;  // bit crane::Axis: that stick must return to neutral first
  std::string e_stop_station;  // who latched the e-stop; empty when none is latched
};

struct LinkEvent {
  int crane = -1;
  std::string text;    // "station-a claimed main", "link to station-a lost: main held"
  bool alarm = false;  // link loss and e-stop are alarms; claims, arming and resets are info
  int8_t code = 0;     // lcmt_alarm code: 5 link lost, 6 e-stop, 9 control event
};

class CraneLinks {
 public:
  CraneLinks(std::vector<std::string> crane_names, LinkSettings settings);

  LinkVerdict OnCommand(const crane_msgs::lcmt_operator_command& command, int64_t now_us);
  // Applies the watchdog. Call every loop.
  void Tick(int64_t now_us);

  const CraneDrive& drive(int crane) const { return cranes_[crane].drive; }
  // Clears the tie/release edges after the caller has acted on them.
  void TakeRequests(int crane);
  const std::string& owner(int crane) const { return cranes_[crane].owner; }
  int crane_count() const { return static_cast<int>(cranes_.size()); }
  bool armed(int crane) const { return cranes_[crane].armed; }
  int64_t rejected(LinkVerdict verdict) const;
  int64_t link_losses() const { return link_losses_; }
  // Wall time from the owner's last command to the hold, for the most recent loss (s).
  double last_loss_detect_s() const { return last_loss_detect_s_; }
  std::vector<LinkEvent> TakeEvents();

 private:
  struct Crane {
    std::string owner;
    int64_t last_command_us = 0;
    bool armed = false;
    bool link_lost = false;  // held by the watchdog since the last owner went silent
    bool prev_dead_man = false;
    bool prev_tie = false, prev_release = false, prev_reset = false;
    CraneDrive drive;
  };

  void Event(int crane, std::string text, bool alarm, int8_t code);
  void ClaimBy(int crane, const std::string& station);
  void ReleaseClaim(int crane, const std::string& station);
  // Returns true if this command reset the e-stop (that message does not also arm the crane).
  bool ApplyEStop(int crane, const crane_msgs::lcmt_operator_command& command);
  void ApplySticks(int crane, const crane_msgs::lcmt_operator_command& command, bool may_arm);
  void UpdateState(int crane);

  std::vector<std::string> names_;
  LinkSettings settings_;
  std::vector<Crane> cranes_;
  std::map<std::string, int64_t> last_sequence_;  // per station
  std::map<LinkVerdict, int64_t> rejected_;
  int64_t link_losses_ = 0;
  double last_loss_detect_s_ = 0.0;
  std::vector<LinkEvent> events_;
};

}  // namespace rig::physics_proc
