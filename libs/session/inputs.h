// The session's inputs: everything that changes the world from outside the physics, each stamped
// with the step it takes effect, in one bounded queue.
//
// One way in: physics-proc turns every accepted operator drive, rigging request, instructor
// action (fault, snapshot, backtrack, pause) into an Input, pushes it here, and applies what is
// due before each step (InputApplier). The same Inputs, published as the input journal, are what
// a re-simulation pushes back with their recorded steps. An input stamped for a later step waits
// (injected latency); inputs due at one step are applied in the order they were pushed.
// Nothing here allocates after construction. Not thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "crane/axis_control.h"
#include "physics/faults.h"

namespace rig::session {

// lcmt_input.kind.
enum class InputKind : int8_t {
  kDrive = 1,      // one crane's sticks (operator sense, -1..1), held, e-stop
  kTie = 2,        // tie that crane's slings to their lugs
  kRelease = 3,    // let that crane's rigging go (the simulation refuses it while loaded)
  kFaultOn = 4,    // add `fault` (absolute start time) to the simulation's fault list
  kFaultOff = 5,   // clear every running fault of kind `argument` on `crane` (-1: every crane)
  kSnapshot = 6,   // keep the state as snapshot number `argument` (0: the next number)
  kBacktrack = 7,  // return to snapshot number `argument` (-1: the latest, 0: the session's start)
  kPause = 8,      // the session stops stepping (no physical effect; journalled for the record)
  kResume = 9,
  kTimeScale = 10,  // the pacing changes to `value` sim seconds per wall second (no physical effect)
};

const char* InputKindName(InputKind kind);  // "drive", "tie", ..., "?" for an unknown code
bool IsInputKind(int code);

inline constexpr size_t kOriginChars = 32;  // roster ids are at most this long
inline constexpr size_t kLabelChars = 48;   // a snapshot's label

struct Input {
  int64_t step = 0;  // applied just before this step is taken (Simulation::step_count() == step)
  InputKind kind = InputKind::kDrive;
  int crane = -1;  // target crane; -1 = none or every crane
  crane::OperatorCommand sticks;  // kDrive
  bool held = true;               // kDrive
  bool e_stop = false;            // kDrive
  physics::Fault fault;           // kFaultOn
  double value = 0.0;             // kTimeScale: sim seconds per wall second, [0.01, 100]
  int32_t argument = 0;           // kFaultOff: fault kind; kSnapshot / kBacktrack: snapshot number
  bool automatic = false;         // kSnapshot: taken by the clock, not by the instructor
  std::array<char, kOriginChars + 1> origin{};  // roster id it came from; empty = physics-proc itself
  std::array<char, kLabelChars + 1> label{};    // kSnapshot: the instructor's text
  int64_t request = 0;  // the instructor action's sequence number (0: none), for its report

  void set_origin(std::string_view id);
  void set_label(std::string_view text);
  std::string_view origin_id() const { return origin.data(); }
  std::string_view label_text() const { return label.data(); }
};

// Fixed-capacity FIFO of inputs. Push order is kept; PopDue hands out, in push order, the
// inputs whose step has come (an input stamped later does not hold back those behind it).
class InputQueue {
 public:
  explicit InputQueue(size_t capacity = 4096);

  // False when the queue is full (the input is not kept: the caller reports it).
  bool Push(const Input& input);
  // The first input (in push order) with input.step <= step; false if none is due.
  bool PopDue(int64_t step, Input* out);
  // Drops the waiting inputs of `kind` for `crane` (a stop does not wait behind a delayed drive).
  int Cancel(InputKind kind, int crane);
  // Drops every input (a backtrack abandons what was waiting for the old timeline).
  void Clear();
  // Slots in use: inputs waiting, and popped ones still behind a waiting one.
  size_t size() const { return count_; }
  size_t capacity() const { return slots_.size(); }
  int64_t dropped() const { return dropped_; }

 private:
  std::vector<Input> slots_;  // ring: [head_, head_ + count_)
  std::vector<bool> taken_;   // slot popped out of order (a later-stamped input ahead of it)
  size_t head_ = 0, count_ = 0;
  int64_t dropped_ = 0;
};

}  // namespace rig::session
