// The console's "nearest obstacle" rows from physics' clearances.
#include <gtest/gtest.h>

#include "console/crane_figures.h"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::console {
namespace {

crane_msgs::lcmt_clearance Clearance(const std::string& part, int crane, const std::string& nearest, double d,
                                     int level) {
  crane_msgs::lcmt_clearance c{};
  c.part = part;
  c.crane_index = static_cast<int8_t>(crane);
  c.nearest = nearest;
  c.nearest_kind = nearest.empty() ? 0 : 1;
  c.distance_m = d;
  c.level = static_cast<int8_t>(level);
  return c;
}

TEST(NearestObstacleTest, PicksTheLeastOfTheCranesPartsAndDropsTheCraneName) {
  crane_msgs::lcmt_world_state w{};
  w.clearances = {Clearance("load", -1, "", 20.0, 0), Clearance("main/hook", 0, "steel/9 (beam)", 4.0, 0),
                  Clearance("main/rope", 0, "steel/12 (column)", 2.5, 1), Clearance("main/boom", 0, "tail/boom", 7.0, 0),
                  Clearance("tail/rope", 1, "main/boom", 0.8, 2)};
  w.num_clearances = static_cast<int8_t>(w.clearances.size());
  const NearestObstacle main = NearestOf(w, 0);
  EXPECT_TRUE(main.known);
  EXPECT_TRUE(main.within_watch);
  EXPECT_EQ(main.part, "rope");
  EXPECT_EQ(main.obstacle, "steel/12 (column)");
  EXPECT_DOUBLE_EQ(main.distance_m, 2.5);
  EXPECT_EQ(main.level, 1);
  EXPECT_EQ(NearestOf(w, 1).level, 2);
  const NearestObstacle load = NearestOf(w, -1);
  EXPECT_TRUE(load.known);
  EXPECT_FALSE(load.within_watch) << "nothing within the 20 m watch distance";
  EXPECT_FALSE(NearestOf(crane_msgs::lcmt_world_state{}, 0).known);
}

}  // namespace
}  // namespace rig::console
