// Which station drives which crane, and what happens when a station's link goes quiet.
//
// Rules (per crane):
//   - The first station that claims a free crane owns it until it releases the claim or its
//     link is lost. Commands from any other station are rejected and counted.
//   - Sequence numbers must increase per station; a stale or repeated one is ignored.
//   - A new owner starts held. It arms by sending neutral sticks with the dead-man held and no
//     e-stop; from then on its sticks drive the crane while the dead-man is held.
//   - E-stop stops the crane's motions at once and latches; re-arming at neutral clears it.
//   - Watchdog: no command from the owner for watchdog_s (wall time) -> the crane is held (its
//     motions ramp to zero under the axis acceleration limits, brakes hold), the owner is
//     dropped, and it resumes only after a station claims it and re-arms at neutral.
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
  double watchdog_s = 0.5;       // owner silent this long -> held
  double neutral_band = 0.05;    // |stick| below this counts as neutral for arming
};

enum class LinkVerdict {
  kAccepted,
  kRejectedNotOwner,     // another station owns the crane
  kRejectedNoClaim,      // crane is free and the command does not claim it
  kIgnoredStale,         // sequence not newer than the last one from that station
  kRejectedBadCrane,     // crane index out of range
};

const char* LinkVerdictName(LinkVerdict verdict);

// What the simulation must do for one crane after the link layer's decisions.
struct CraneDrive {
  crane::OperatorCommand sticks;   // neutral unless armed with the dead-man held
  bool held = true;
  bool e_stop = false;
  bool tie_requested = false;      // rising edge since the last TakeRequests()
  bool release_requested = false;
};

struct LinkEvent {
  int crane = -1;
  std::string text;     // "station-a claimed main", "link to station-a lost: main held"
  bool alarm = false;   // link loss and e-stop are alarms; claims are info
  int8_t code = 0;      // lcmt_alarm code (5 link lost, 6 e-stop) when alarm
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
    bool prev_tie = false, prev_release = false;
    CraneDrive drive;
  };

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
