// Which station drives which crane, the e-stop latch, the zero-position interlock, and what
// happens when a station's link goes quiet.
//
// Every command comes with its signer (Station, from the session roster: the transport has
// verified the signature). A command whose station_id is not its signer's id is refused
// (kRejectedIdentity); an operator drives only the crane the roster gives it
// (kRejectedWrongCrane), but its e-stop counts for any crane.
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
//   - E-stop: `e_stop` from any operator or the instructor latches at once, for the crane the
//     message names (motions stop, the crane disarms); with shared_load set (both cranes tied to
//     one load) and e_stop_holds_shared_load, one press latches every crane, and tying the load
//     extends a latch already on one crane to the other. Each crane keeps the set of stations
//     whose presses hold it: the latch survives a second press, a release of the claim, a link
//     loss and a new claim, and clears only when that set is empty. An operator's reset (the
//     rising edge of `e_stop_reset` with `e_stop` clear) withdraws that operator's own presses,
//     on every crane; a crane another station also pressed stays latched (an event says by
//     whom). The instructor's reset clears every press on the cranes it names. A reset by a
//     station that pressed nothing is refused with an event naming who may reset it. A cleared
//     crane stays not armed until its owner re-arms at neutral.
//   - Zero-position interlock, per axis: after a dead-man release, a hold, an e-stop or a new
//     claim no axis moves until its stick has been seen at neutral with the dead-man held. The
//     axes whose sticks are still deflected are reported in interlock_mask. From neutral an axis
//     starts only when its stick leaves the neutral band (no creep from a stick resting inside
//     it); once moving, small values pass for a fine approach, until the stick is at zero.
//   - Watchdog: no command from the owner for watchdog_s of wall time or watchdog_sim_s of
//     simulated time (at a time scale of 8 the second is the shorter) -> the crane is held (its
//     motions ramp to zero under the axis acceleration limits, brakes hold), the owner is
//     dropped (state kLinkLost until the next claim), and it resumes only after a station claims
//     it and re-arms at neutral.
// Pure logic on wall-clock microseconds and sim seconds; no LCM, no physics. Not thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "crane/axis_control.h"
#include "crane_msgs/lcmt_operator_command.hpp"

namespace rig::physics_proc {

struct LinkSettings {
  double watchdog_s = 0.5;      // owner silent this long (wall) -> held
  double watchdog_sim_s = 1.0;  // owner silent this long in simulated time -> held
  double neutral_band = 0.05;   // |stick| below this counts as neutral for arming and the interlock
  bool e_stop_holds_shared_load = true;  // one e-stop latches every crane while they share the load
};

// The signer of a message, as the roster describes it.
struct Station {
  std::string id;
  bool operates = false;    // an operator: may drive `crane`, may e-stop any crane
  int crane = -1;           // the crane index an operator drives
  bool instructor = false;  // may e-stop and reset any crane
};

enum class LinkVerdict {
  kAccepted,
  kRejectedNotOwner,  // another station owns the crane
  kIgnoredUnclaimed,  // crane is free and the command does not claim it (console not claimed yet)
  kIgnoredStale,      // sequence not newer than the last one from that station
  kRejectedBadCrane,  // crane index out of range
  kRejectedWrongCrane,  // the signer may not drive that crane (its e-stop still counts)
  kRejectedIdentity,  // station_id is not the signer's roster id, or the signer may not drive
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
  std::string e_stop_station;  // the stations whose presses hold the latch, ", "-joined (at most
                               // kMaxPressersShown, then "+N more"); empty when none is latched
};

inline constexpr int kMaxPressersShown = 3;

struct LinkEvent {
  int crane = -1;
  std::string text;    // "station-a claimed main", "link to station-a lost: main held"
  bool alarm = false;  // link loss and e-stop are alarms; claims, arming and resets are info
  int8_t code = 0;     // lcmt_alarm code: 5 link lost, 6 e-stop, 9 control event
};

class CraneLinks {
 public:
  CraneLinks(std::vector<std::string> crane_names, LinkSettings settings);

  LinkVerdict OnCommand(const crane_msgs::lcmt_operator_command& command, const Station& signer, int64_t now_us,
                        double sim_s);
  // The instructor's e-stop and reset; crane -1 = every crane. Returns false (and an event) if
  // the reset was not this station's to make.
  void EStop(int crane, const Station& by, int64_t now_us);
  bool Reset(int crane, const Station& by);
  // Whether both cranes hang on one load now (the caller knows the rigging). Becoming shared
  // extends every latched press to every crane (when e_stop_holds_shared_load).
  void set_shared_load(bool shared, int64_t now_us);
  // The stations whose presses hold `crane`'s latch (empty: not latched).
  const std::vector<std::string>& pressers(int crane) const { return cranes_[crane].pressers; }
  // After a backtrack to sim time sim_s: every crane keeps its owner and its e-stop latch but is
  // not armed and fully interlocked (the trainees re-arm at neutral), and the sim watchdog counts
  // from the restored time.
  void DisarmAll(double sim_s, const std::string& why);
  // One crane not armed and fully interlocked, with an event saying why.
  void Disarm(int crane, const std::string& why);
  // An engine stall: unpowered, the crane is disarmed and cannot be armed; powered again, it
  // restarts when its owner re-arms at neutral with the dead-man held.
  void SetPowered(int crane, bool powered, const std::string& why);
  // Applies the watchdog. Call every loop.
  void Tick(int64_t now_us, double sim_s);

  // Wall time the latest e-stop of `crane` was received (microseconds), or 0 once it has been
  // reported stopped by MarkStopped.
  int64_t e_stop_pending_since_us(int crane) const { return cranes_[crane].e_stop_received_us; }
  void MarkStopped(int crane) { cranes_[crane].e_stop_received_us = 0; }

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
    double last_command_sim_s = 0.0;
    int64_t e_stop_received_us = 0;  // an e-stop not yet seen stopped
    bool armed = false;
    bool link_lost = false;  // held by the watchdog since the last owner went silent
    bool powered = true;     // false during an engine stall: arming refused
    bool prev_dead_man = false;
    uint8_t engaged_mask = 0;  // axes whose stick has left the neutral band since it was free
    bool prev_tie = false, prev_release = false;
    std::vector<std::string> pressers;  // stations whose presses hold the latch (reserved: roster size)
    CraneDrive drive;
  };

  void Event(int crane, std::string text, bool alarm, int8_t code);
  void ClaimBy(int crane, const std::string& station);
  void ReleaseClaim(int crane, const std::string& station);
  // The e-stop and reset bits of a command; true if it reset an e-stop (that message does not
  // also arm the crane).
  bool ApplyEStopBits(int crane, const crane_msgs::lcmt_operator_command& command, const Station& signer,
                      int64_t now_us);
  void Latch(int crane, const std::string& by, int64_t now_us);
  // Withdraws `by`'s press (every press if `all`); true if one was withdrawn.
  bool Withdraw(int crane, const std::string& by, bool all);
  void PublishPressers(int crane);
  void ApplySticks(int crane, const crane_msgs::lcmt_operator_command& command, bool may_arm);
  void UpdateState(int crane);

  std::vector<std::string> names_;
  LinkSettings settings_;
  std::vector<Crane> cranes_;
  std::map<std::string, int64_t> last_sequence_;  // per station
  std::map<std::string, bool> prev_reset_;        // per station: the reset button's last state
  std::map<LinkVerdict, int64_t> rejected_;
  int64_t link_losses_ = 0;
  double last_loss_detect_s_ = 0.0;
  std::vector<LinkEvent> events_;
  bool shared_load_ = false;
};

}  // namespace rig::physics_proc
