// Colours of everything render-proc draws (linear 0..1, before lighting).
// The load is the one orange thing on site: tests find the vessel by its hue, so nothing
// else may be orange (ratio G/R between ~0.3 and ~0.6 with little blue).
#pragma once

#include "render/mesh.h"

namespace rig::render::palette {

inline constexpr Rgb kSkyZenith{0.32f, 0.50f, 0.78f};
inline constexpr Rgb kSkyHorizon{0.72f, 0.80f, 0.88f};
inline constexpr Rgb kGround{0.50f, 0.50f, 0.44f};  // compacted gravel
inline constexpr Rgb kGridLine{0.40f, 0.40f, 0.36f};
inline constexpr Rgb kColumn{0.50f, 0.56f, 0.64f};  // grey-blue primer
inline constexpr Rgb kBeam{0.58f, 0.62f, 0.68f};
inline constexpr Rgb kBrace{0.46f, 0.52f, 0.58f};
inline constexpr Rgb kFoundation{0.68f, 0.68f, 0.66f};  // concrete
inline constexpr Rgb kSaddle{0.30f, 0.32f, 0.38f};
inline constexpr Rgb kLoad{1.00f, 0.45f, 0.05f};       // orange vessel
inline constexpr Rgb kMainCrane{0.95f, 0.80f, 0.12f};  // yellow
inline constexpr Rgb kTailCrane{0.86f, 0.88f, 0.90f};  // white
inline constexpr Rgb kTrack{0.22f, 0.22f, 0.24f};
inline constexpr Rgb kCounterweight{0.30f, 0.30f, 0.32f};
inline constexpr Rgb kCabinGlass{0.20f, 0.28f, 0.36f};
inline constexpr Rgb kRope{0.10f, 0.10f, 0.10f};
inline constexpr Rgb kSling{0.15f, 0.30f, 0.75f};
inline constexpr Rgb kHookBlock{0.85f, 0.75f, 0.10f};
inline constexpr Rgb kSpreader{0.15f, 0.35f, 0.80f};
inline constexpr Rgb kCollision{1.00f, 0.05f, 0.05f};  // element or object in a collision alarm
inline constexpr Rgb kClearanceClear{0.10f, 0.80f, 0.25f};    // nearest pair, beyond the warning distance
inline constexpr Rgb kClearanceWarning{1.00f, 0.85f, 0.00f};  // within it (yellow: not the load's orange)
inline constexpr Rgb kLmiTint{0.95f, 0.15f, 0.60f};    // blended into a crane at LMI blocking
inline constexpr float kLmiTintAmount = 0.6f;

inline Rgb Mix(const Rgb& a, const Rgb& b, float t) {
  return Rgb{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

}  // namespace rig::render::palette
