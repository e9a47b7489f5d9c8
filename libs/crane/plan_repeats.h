// Top views (plan) of the site: a storeyed steel frame projects every storey's beams onto the
// same plan segments and every column onto the same point, so a 10-storey frame draws each line
// ten times. DropPlanRepeats keeps one member per plan segment (ends to the centimetre, either
// direction, and its kind), in first-seen order. The operator console and the instructor's site
// overview draw only what it keeps: the same picture with a tenth of the lines.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace rig::crane {

// Member: any type with from_m[2], to_m[2] (plan metres) and kind.
template <class Member>
void DropPlanRepeats(std::vector<Member>* members) {
  using Key = std::array<int64_t, 5>;
  auto cm = [](double v) { return static_cast<int64_t>(std::llround(v * 100.0)); };
  std::vector<std::pair<Key, size_t>> keys;
  keys.reserve(members->size());
  for (size_t i = 0; i < members->size(); ++i) {
    const Member& m = (*members)[i];
    std::array<int64_t, 2> a{cm(m.from_m[0]), cm(m.from_m[1])}, b{cm(m.to_m[0]), cm(m.to_m[1])};
    if (b < a) std::swap(a, b);
    keys.push_back({Key{static_cast<int64_t>(m.kind), a[0], a[1], b[0], b[1]}, i});
  }
  std::sort(keys.begin(), keys.end());  // by key, then by index: the first seen of each leads
  std::vector<bool> keep(members->size(), false);
  for (size_t k = 0; k < keys.size(); ++k) {
    if (k == 0 || keys[k].first != keys[k - 1].first) keep[keys[k].second] = true;
  }
  size_t out = 0;
  for (size_t i = 0; i < members->size(); ++i) {
    if (keep[i]) (*members)[out++] = (*members)[i];
  }
  members->resize(out);
}

}  // namespace rig::crane
