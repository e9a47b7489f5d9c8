// The instructor window's view of the session, built from physics-proc's messages as they are
// written (physics-proc/realtime*.cc's texts), and the window's fault form: every kind it offers
// must be an action the command line's parser accepts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "instructor/actions.h"
#include "instructor/panels.h"
#include "instructor/session_view.h"

namespace rig::instructor {
namespace {

crane_msgs::lcmt_alarm Event(double sim_s, const std::string& text, int severity = 1) {
  crane_msgs::lcmt_alarm a{};
  a.utime = static_cast<int64_t>(std::llround(sim_s * 1e6));
  a.code = 12;
  a.severity = static_cast<int8_t>(severity);
  a.crane_index = -1;
  a.text = text;
  return a;
}

crane_msgs::lcmt_world_state World(double sim_s, double tilt_deg, int epoch) {
  crane_msgs::lcmt_world_state w{};
  w.utime = static_cast<int64_t>(std::llround(sim_s * 1e6));
  w.epoch = epoch;
  w.load_tilt_rad = tilt_deg * M_PI / 180.0;
  return w;
}

TEST(SessionViewTest, SnapshotsFromPhysicsReportsAndABacktrackDropsTheLaterOnes) {
  SessionView v;
  v.OnEvent(Event(3.0, "[seq 17] snapshot 1 kept at sim 3.000 s (step 3000), by instructor: before the gust"), true);
  v.OnEvent(Event(10.0, "snapshot 2 kept at sim 10.000 s (step 10000), automatic"), true);
  v.OnEvent(Event(20.0, "snapshot 3 kept at sim 20.000 s (step 20000), automatic"), true);
  ASSERT_EQ(v.snapshots().size(), 3u);
  EXPECT_EQ(v.snapshots()[0].label, "before the gust");
  EXPECT_FALSE(v.snapshots()[0].automatic);
  EXPECT_TRUE(v.snapshots()[1].automatic);
  EXPECT_DOUBLE_EQ(v.snapshots()[2].sim_s, 20.0);
  v.OnEvent(Event(25.0, "[seq 18] session backtracked to snapshot 2 (sim 10.000 s) by instructor: epoch 1"), true);
  ASSERT_EQ(v.snapshots().size(), 2u);
  EXPECT_EQ(v.snapshots().back().number, 2);
  // The clock's snapshots stay out of the timeline; the manual one and the backtrack are in it,
  // without physics' "[seq N]" tag.
  ASSERT_EQ(v.timeline().size(), 2u);
  EXPECT_EQ(v.timeline()[0].text.rfind("snapshot 1 kept", 0), 0u);
  EXPECT_TRUE(v.timeline()[1].instructor);
}

TEST(SessionViewTest, FaultStatusAndAssessmentAreKeptAsTheLatestLineNotAsEvents) {
  SessionView v;
  v.OnEvent(Event(5.0, "faults: #0 hoist_brake_slip main, 0.050 m/s ON", 0), true);
  v.OnEvent(Event(10.0, "assessment at sim 10 s: score so far 98/100: ...", 0), true);
  v.OnEvent(Event(12.0, "faults: none acting or waiting", 0), true);
  EXPECT_EQ(v.fault_status(), "faults: none acting or waiting");
  EXPECT_EQ(v.assessment().rfind("assessment at sim 10 s", 0), 0u);
  EXPECT_TRUE(v.timeline().empty());
  // The final assessment comes on events (for everybody): then it is an event too.
  v.OnEvent(Event(300.0, "assessment at sim 300 s: score 91/100: ...", 0), false);
  EXPECT_EQ(v.timeline().size(), 1u);
}

TEST(SessionViewTest, TimelineIsBoundedAndDropsAnExactRepeat) {
  SessionView v;
  for (size_t i = 0; i < SessionView::kTimelineMax + 50; ++i) v.OnEvent(Event(i * 0.1, "e" + std::to_string(i)), false);
  EXPECT_EQ(v.timeline().size(), SessionView::kTimelineMax);
  EXPECT_EQ(v.timeline().back().text, "e" + std::to_string(SessionView::kTimelineMax + 49));
  v.OnEvent(Event((SessionView::kTimelineMax + 49) * 0.1, v.timeline().back().text), false);
  EXPECT_EQ(v.timeline().size(), SessionView::kTimelineMax);
}

TEST(SessionViewTest, TiltHistoryTwoSamplesPerSimSecondAndCutBackOnABacktrack) {
  SessionView v;
  for (int i = 0; i <= 600; ++i) v.OnWorld(World(i / 60.0, i * 0.1, 0));  // 10 s at 60 Hz
  ASSERT_EQ(v.tilt_history().size(), 21u);                                // 0, 0.5, ..., 10 s
  EXPECT_NEAR(v.tilt_history().back()[1], 60.0, 1e-4);
  v.OnWorld(World(4.0, 24.0, 1));  // backtracked to sim 4 s
  EXPECT_EQ(v.tilt_history().size(), 9u + 0u);  // 0 .. 4 s: the samples after 4 s are gone
  EXPECT_FLOAT_EQ(v.tilt_history().back()[0], 4.0f);
}

TEST(SessionViewTest, SitePlanBoundsHoldTheCranesReachAndTheSteel) {
  crane_msgs::lcmt_scene_description d{};
  d.scene_hash = 42;
  d.chunk_count = 1;
  d.num_cranes = 1;
  d.cranes.resize(1);
  d.cranes[0].name = "main";
  d.cranes[0].base_world_m[0] = -20.0;
  d.cranes[0].boom_length_m = 50.0;
  d.load_length_m = 30.0;
  d.num_elements = 1;
  d.elements.resize(1);
  d.elements[0].start_m[0] = 40.0f;
  d.elements[0].start_m[1] = 30.0f;
  d.elements[0].end_m[0] = 60.0f;
  d.elements[0].end_m[1] = 30.0f;
  d.elements[0].kind = 1;
  SessionView v;
  v.OnScene(d);
  v.OnScene(d);  // the same chunk again (physics re-sends the scene every second): kept once
  ASSERT_TRUE(v.plan().known);
  EXPECT_EQ(v.plan().steel.size(), 1u);
  EXPECT_DOUBLE_EQ(v.plan().bounds_m[0], -20.0 - 30.0);  // 0.6 x boom around the base
  EXPECT_DOUBLE_EQ(v.plan().bounds_m[2], 62.0);          // the steel, 2 m margin
  d.scene_hash = 43;  // a new scene replaces the old one
  d.elements.clear();
  d.num_elements = 0;
  v.OnScene(d);
  EXPECT_TRUE(v.plan().steel.empty());
}

TEST(SessionViewTest, TheSitePlanKeepsEachPlanLineOnceAcrossChunks) {
  // Two chunks of a two-storey frame: the upper storey's beam and column stand over the lower's.
  auto chunk = [](int index, float z) {
    crane_msgs::lcmt_scene_description d{};
    d.scene_hash = 7;
    d.chunk_count = 2;
    d.chunk_index = index;
    d.num_elements = 2;
    d.elements.resize(2);
    d.elements[0].start_m[0] = 0.0f;  // a beam along x at height z
    d.elements[0].end_m[0] = 8.0f;
    d.elements[0].start_m[2] = d.elements[0].end_m[2] = z;
    d.elements[0].kind = 1;
    d.elements[1].start_m[0] = d.elements[1].end_m[0] = 8.0f;  // the column under its end
    d.elements[1].start_m[2] = z - 4.0f;
    d.elements[1].end_m[2] = z;
    d.elements[1].kind = 0;
    return d;
  };
  SessionView v;
  v.OnScene(chunk(0, 4.0f));
  v.OnScene(chunk(1, 8.0f));
  ASSERT_EQ(v.plan().steel.size(), 2u) << "one beam line and one column point, not one per storey";
  EXPECT_EQ(v.plan().steel[0].kind, 1);
  EXPECT_EQ(v.plan().steel[1].kind, 0);
}

TEST(FaultFormTest, EveryKindTheWindowOffersParsesAsTheCommandLineWould) {
  ControlsState form;
  for (int kind = 0; kind < 9; ++kind) {
    for (int crane = 0; crane < 2; ++crane) {
      form.fault_kind = kind;
      form.fault_crane = crane;
      const std::vector<std::string> words = FaultWords(form);
      Action a;
      const std::string why = ParseAction(words, &a);
      EXPECT_EQ(why, "") << "fault form kind " << kind << ": " << words[1];
      EXPECT_EQ(a.code, 7);
    }
  }
  form.fault_kind = 0;  // wind with a gust: the documented 1-cos gust of 8 s
  form.values[0][2] = 6.0f;
  Action wind;
  ASSERT_EQ(ParseAction(FaultWords(form), &wind), "");
  EXPECT_DOUBLE_EQ(wind.values[2], 6.0);
  EXPECT_DOUBLE_EQ(wind.values[3], 8.0);
  EXPECT_NEAR(wind.values[1], 270.0 * M_PI / 180.0, 1e-6);
  form.fault_kind = 6;  // stuck: the hoist stick at -0.5
  Action stuck;
  ASSERT_EQ(ParseAction(FaultWords(form), &stuck), "");
  EXPECT_DOUBLE_EQ(stuck.values[0], 3.0);
  EXPECT_DOUBLE_EQ(stuck.values[1], -0.5);
}

TEST(ActionTest, BacktrackStartIsSnapshotZero) {
  Action a;
  ASSERT_EQ(ParseAction({"backtrack", "start"}, &a), "");
  EXPECT_EQ(a.code, 6);
  EXPECT_EQ(a.argument, 0);
  ASSERT_EQ(ParseAction({"backtrack", "last"}, &a), "");
  EXPECT_EQ(a.argument, -1);
  EXPECT_NE(ParseAction({"backtrack", "0"}, &a), "");  // numbers count from 1; the start has its word
}

TEST(ActionTest, TimeScaleIsReportedAndBounded) {
  Action a;
  ASSERT_EQ(ParseAction({"time-scale", "2.5"}, &a), "");
  EXPECT_EQ(a.code, 9);
  EXPECT_DOUBLE_EQ(a.values[0], 2.5);
  EXPECT_TRUE(a.reported());
  EXPECT_NE(ParseAction({"time-scale", "0"}, &a), "");
  EXPECT_NE(ParseAction({"time-scale", "200"}, &a), "");
  EXPECT_NE(ParseAction({"time-scale"}, &a), "");
}

}  // namespace
}  // namespace rig::instructor
