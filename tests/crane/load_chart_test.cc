// Load chart validation (error text) and interpolation.
#include "crane/load_chart.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace rig::crane {
namespace {

using ::testing::HasSubstr;

std::vector<LoadChartPoint> GoodPoints() {
  return {{5.0, 100000.0}, {20.0, 50000.0}, {35.0, 20000.0}, {50.0, 8000.0}};
}

// The constructor's error text, or "" if it did not throw std::invalid_argument.
std::string ErrorText(std::vector<LoadChartPoint> points) {
  try {
    LoadChart chart(std::move(points));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LoadChartTest, RejectsTooFewPoints) {
  EXPECT_THAT(ErrorText({}), HasSubstr("at least 2 points, got 0"));
  EXPECT_THAT(ErrorText({{5.0, 1000.0}}), HasSubstr("at least 2 points, got 1"));
}

TEST(LoadChartTest, RejectsNegativeRadiusNamingPointAndValue) {
  std::vector<LoadChartPoint> points = GoodPoints();
  points[0].radius_m = -2.5;
  const std::string text = ErrorText(points);
  EXPECT_THAT(text, HasSubstr("point 0"));
  EXPECT_THAT(text, HasSubstr("radius_m = -2.5"));
  EXPECT_THAT(text, HasSubstr(">= 0"));
}

TEST(LoadChartTest, RejectsNonIncreasingRadiusNamingPointAndValue) {
  std::vector<LoadChartPoint> points = GoodPoints();
  points[2].radius_m = 17.0;
  std::string text = ErrorText(points);
  EXPECT_THAT(text, HasSubstr("point 2"));
  EXPECT_THAT(text, HasSubstr("radius_m = 17"));
  EXPECT_THAT(text, HasSubstr("point 1's radius_m = 20"));

  points = GoodPoints();
  points[3].radius_m = 35.0;  // equal is not strictly increasing
  text = ErrorText(points);
  EXPECT_THAT(text, HasSubstr("point 3"));
  EXPECT_THAT(text, HasSubstr("radius_m = 35"));
  EXPECT_THAT(text, HasSubstr("strictly increasing"));
}

TEST(LoadChartTest, RejectsNonPositiveOrNonFiniteCapacity) {
  std::vector<LoadChartPoint> points = GoodPoints();
  points[1].capacity_kg = 0.0;
  std::string text = ErrorText(points);
  EXPECT_THAT(text, HasSubstr("point 1"));
  EXPECT_THAT(text, HasSubstr("capacity_kg = 0"));
  EXPECT_THAT(text, HasSubstr("> 0"));

  points = GoodPoints();
  points[3].capacity_kg = -40.0;
  EXPECT_THAT(ErrorText(points), HasSubstr("point 3: capacity_kg = -40"));

  points = GoodPoints();
  points[2].capacity_kg = std::numeric_limits<double>::quiet_NaN();
  text = ErrorText(points);
  EXPECT_THAT(text, HasSubstr("point 2"));
  EXPECT_THAT(text, HasSubstr("capacity_kg = nan"));
}

TEST(LoadChartTest, RejectsNonFiniteRadius) {
  std::vector<LoadChartPoint> points = GoodPoints();
  points[1].radius_m = std::numeric_limits<double>::infinity();
  const std::string text = ErrorText(points);
  EXPECT_THAT(text, HasSubstr("point 1"));
  EXPECT_THAT(text, HasSubstr("radius_m = inf"));
}

TEST(LoadChartTest, AcceptsGoodChart) {
  EXPECT_EQ(ErrorText(GoodPoints()), "");
  const LoadChart chart(GoodPoints());
  EXPECT_EQ(chart.min_radius_m(), 5.0);
  EXPECT_EQ(chart.max_radius_m(), 50.0);
  EXPECT_EQ(chart.points().size(), 4u);
}

TEST(LoadChartTest, InterpolatesLinearly) {
  const LoadChart chart(GoodPoints());
  EXPECT_DOUBLE_EQ(chart.CapacityKg(5.0), 100000.0);
  EXPECT_DOUBLE_EQ(chart.CapacityKg(20.0), 50000.0);
  EXPECT_DOUBLE_EQ(chart.CapacityKg(12.5), 75000.0);
  EXPECT_DOUBLE_EQ(chart.CapacityKg(30.0), 30000.0);
  EXPECT_DOUBLE_EQ(chart.CapacityKg(42.5), 14000.0);
  EXPECT_DOUBLE_EQ(chart.CapacityKg(50.0), 8000.0);  // the last point itself is rated
}

TEST(LoadChartTest, BelowFirstPointUsesFirstCapacity) {
  const LoadChart chart(GoodPoints());
  EXPECT_DOUBLE_EQ(chart.CapacityKg(0.0), 100000.0);
  EXPECT_DOUBLE_EQ(chart.CapacityKg(4.99), 100000.0);
}

TEST(LoadChartTest, BeyondLastPointIsNotRated) {
  const LoadChart chart(GoodPoints());
  EXPECT_EQ(chart.CapacityKg(50.0 + 1e-9), 0.0);
  EXPECT_EQ(chart.CapacityKg(1000.0), 0.0);
  EXPECT_EQ(chart.CapacityKg(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(chart.CapacityKg(std::numeric_limits<double>::quiet_NaN()), 0.0);
}

}  // namespace
}  // namespace rig::crane
