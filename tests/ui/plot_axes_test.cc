// Plot and timeline ticks: nice spacing inside the range, labels as precise as the spacing.
#include "ui/plot_axes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ui/timeline.h"

namespace untangle::ui {
namespace {

TEST(PlotAxesTest, TicksAreEvenlySpacedNiceValuesInsideTheRange) {
  for (auto [lo, hi] : std::vector<std::pair<double, double>>{{0, 1}, {0, 37}, {-3.2, 7.9}, {2.61, 2.99}, {0, 1250}}) {
    const std::vector<double> t = nice_ticks(lo, hi, 5);
    ASSERT_GE(t.size(), 2u) << lo << " " << hi;
    EXPECT_LE(t.size(), 5u) << lo << " " << hi;
    const double spacing = t[1] - t[0];
    const double mantissa = spacing / std::pow(10.0, std::floor(std::log10(spacing) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
        << spacing;
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_GE(t[i], lo - 1e-9);
      EXPECT_LE(t[i], hi + 1e-9);
      if (i) EXPECT_NEAR(t[i] - t[i - 1], spacing, 1e-9 * spacing);
    }
  }
  EXPECT_TRUE(nice_ticks(1, 1, 5).empty());
  EXPECT_TRUE(nice_ticks(0, INFINITY, 5).empty());
}

TEST(PlotAxesTest, LabelsCarryTheDecimalsTheSpacingNeeds) {
  EXPECT_EQ(tick_label(20, 10), "20");
  EXPECT_EQ(tick_label(0.5, 0.5), "0.5");
  EXPECT_EQ(tick_label(2.75, 0.05), "2.75");
}

TEST(TimelineTicksTest, TickStepKeepsTicksApartAndIsOneTwoOrFive) {
  EXPECT_EQ(tick_step(10, 1000, 20), 1);   // 100 px a frame: every frame
  EXPECT_EQ(tick_step(300, 600, 20), 10);  // 2 px a frame: every 10th
  EXPECT_EQ(tick_step(1000, 600, 20), 50);
  EXPECT_GE(tick_step(3, 10, 20), 3);      // too short for two ticks 20 px apart: only the first
}

}  // namespace
}  // namespace untangle::ui
