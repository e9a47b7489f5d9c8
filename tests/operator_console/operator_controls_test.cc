// The console's e-stop latch, its deliberate reset and the one-shot requests.
#include "console/operator_controls.h"

#include <gtest/gtest.h>

namespace rig::console {
namespace {

constexpr int64_t kMs = 1000;

TEST(OperatorControlsTest, EStopLatchesAndASecondPressChangesNothing) {
  OperatorControls controls;
  StickInput out;
  RawControls raw;
  raw.e_stop = true;
  controls.Update(raw, 0, &out);
  EXPECT_TRUE(out.e_stop);
  raw.e_stop = false;
  controls.Update(raw, 100 * kMs, &out);
  EXPECT_TRUE(out.e_stop) << "released key cleared the latch";
  raw.e_stop = true;
  controls.Update(raw, 200 * kMs, &out);
  raw.e_stop = false;
  controls.Update(raw, 300 * kMs, &out);
  EXPECT_TRUE(out.e_stop) << "a second press toggled the e-stop off";
  EXPECT_FALSE(out.e_stop_reset);
}

TEST(OperatorControlsTest, ResetNeedsTheKeyHeldOneSecond) {
  OperatorControls controls;
  StickInput out;
  RawControls raw;
  raw.e_stop = true;
  controls.Update(raw, 0, &out);
  raw.e_stop = false;
  raw.reset = true;
  controls.Update(raw, 100 * kMs, &out);
  controls.Update(raw, 900 * kMs, &out);  // held 0.8 s
  EXPECT_TRUE(out.e_stop);
  EXPECT_FALSE(out.e_stop_reset);
  EXPECT_NEAR(controls.reset_progress(900 * kMs), 0.8, 1e-9);
  raw.reset = false;  // let go too early: starts again
  controls.Update(raw, 950 * kMs, &out);
  EXPECT_EQ(controls.reset_progress(950 * kMs), 0.0);
  raw.reset = true;
  controls.Update(raw, 1000 * kMs, &out);
  controls.Update(raw, 1999 * kMs, &out);
  EXPECT_TRUE(out.e_stop);
  controls.Update(raw, 2000 * kMs, &out);  // held 1.0 s
  EXPECT_FALSE(out.e_stop);
  EXPECT_TRUE(out.e_stop_reset);
  out.e_stop_reset = false;  // sent
  controls.Update(raw, 3000 * kMs, &out);
  EXPECT_FALSE(out.e_stop_reset) << "one reset per hold";
}

TEST(OperatorControlsTest, ResetHeldTogetherWithTheEStopDoesNothing) {
  OperatorControls controls;
  StickInput out;
  RawControls raw;
  raw.e_stop = true;
  raw.reset = true;
  for (int64_t t = 0; t <= 3000; t += 100) controls.Update(raw, t * kMs, &out);
  EXPECT_TRUE(out.e_stop);
  EXPECT_FALSE(out.e_stop_reset);
}

TEST(OperatorControlsTest, RequestsAreEdgesAndKeptUntilSent) {
  OperatorControls controls;
  StickInput out;
  RawControls raw;
  raw.claim = raw.tie = true;
  controls.Update(raw, 0, &out);
  EXPECT_TRUE(out.claim);
  EXPECT_TRUE(out.tie);
  controls.Update(raw, 20 * kMs, &out);  // still held, not yet sent: kept
  EXPECT_TRUE(out.claim);
  out.claim = out.tie = false;  // sent
  controls.Update(raw, 40 * kMs, &out);
  EXPECT_FALSE(out.claim) << "a held key is one request";
  raw.claim = false;
  raw.release_claim = true;
  controls.Update(raw, 60 * kMs, &out);
  EXPECT_TRUE(out.release_claim);
}

TEST(OperatorControlsTest, AResetKeyHeldFromBeforeTheEStopDoesNothing) {
  OperatorControls controls;
  StickInput out;
  RawControls raw;
  raw.reset = true;  // held (stuck) from the start
  controls.Update(raw, 0, &out);
  raw.e_stop = true;
  controls.Update(raw, 2000 * kMs, &out);
  raw.e_stop = false;
  for (int64_t t = 2100; t <= 6000; t += 100) controls.Update(raw, t * kMs, &out);
  EXPECT_TRUE(out.e_stop) << "a held reset key cleared the next e-stop by itself";
  EXPECT_FALSE(out.e_stop_reset);
  raw.reset = false;
  controls.Update(raw, 6100 * kMs, &out);
  raw.reset = true;  // a fresh press
  controls.Update(raw, 6200 * kMs, &out);
  controls.Update(raw, 7200 * kMs, &out);
  EXPECT_FALSE(out.e_stop);
  EXPECT_TRUE(out.e_stop_reset);
}

}  // namespace
}  // namespace rig::console
