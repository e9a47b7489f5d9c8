#include "session/inputs.h"

#include <algorithm>
#include <stdexcept>

namespace rig::session {

const char* InputKindName(InputKind kind) {
  switch (kind) {
    case InputKind::kDrive: return "drive";
    case InputKind::kTie: return "tie";
    case InputKind::kRelease: return "release";
    case InputKind::kFaultOn: return "fault on";
    case InputKind::kFaultOff: return "fault off";
    case InputKind::kSnapshot: return "snapshot";
    case InputKind::kBacktrack: return "backtrack";
    case InputKind::kPause: return "pause";
    case InputKind::kResume: return "resume";
    case InputKind::kTimeScale: return "time scale";
  }
  return "?";
}

bool IsInputKind(int code) { return code >= 1 && code <= 10; }

void Input::set_origin(std::string_view id) {
  origin.fill('\0');
  std::copy_n(id.begin(), std::min(id.size(), kOriginChars), origin.begin());
}

void Input::set_label(std::string_view text) {
  label.fill('\0');
  std::copy_n(text.begin(), std::min(text.size(), kLabelChars), label.begin());
}

InputQueue::InputQueue(size_t capacity) : slots_(capacity), taken_(capacity, false) {
  if (capacity == 0) throw std::invalid_argument("InputQueue: capacity must be at least 1");
}

bool InputQueue::Push(const Input& input) {
  if (count_ == slots_.size()) {
    ++dropped_;
    return false;
  }
  const size_t slot = (head_ + count_) % slots_.size();
  slots_[slot] = input;
  taken_[slot] = false;
  ++count_;
  return true;
}

bool InputQueue::PopDue(int64_t step, Input* out) {
  for (size_t k = 0; k < count_; ++k) {
    const size_t slot = (head_ + k) % slots_.size();
    if (taken_[slot] || slots_[slot].step > step) continue;
    *out = slots_[slot];
    taken_[slot] = true;
    // Close the gap at the front: popped slots there are free again.
    while (count_ > 0 && taken_[head_]) {
      taken_[head_] = false;
      head_ = (head_ + 1) % slots_.size();
      --count_;
    }
    return true;
  }
  return false;
}

int InputQueue::Cancel(InputKind kind, int crane) {
  int n = 0;
  for (size_t k = 0; k < count_; ++k) {
    const size_t slot = (head_ + k) % slots_.size();
    if (taken_[slot] || slots_[slot].kind != kind || slots_[slot].crane != crane) continue;
    taken_[slot] = true;
    ++n;
  }
  while (count_ > 0 && taken_[head_]) {
    taken_[head_] = false;
    head_ = (head_ + 1) % slots_.size();
    --count_;
  }
  return n;
}

void InputQueue::Clear() {
  std::fill(taken_.begin(), taken_.end(), false);
  head_ = count_ = 0;
}

}  // namespace rig::session
