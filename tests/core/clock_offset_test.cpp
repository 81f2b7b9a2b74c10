// The sonde-clock offset from a log matched against live samples
// (survey/clock_offset.hpp).

#include "survey/clock_offset.hpp"

#include <gtest/gtest.h>

namespace sf {
namespace {

TimedValues at(double t_s, double temperature, double depth) {
  return {seconds_to_ns(t_s), {{"temperature_degC", temperature}, {"depth_m", depth}}};
}

TEST(ClockOffset, TheMedianOfUniqueMatchesIgnoresRepeatsAndStrangers) {
  std::vector<TimedValues> live, logged;
  for (int i = 0; i < 20; ++i) {
    const double temperature = 18.0 + 0.01 * i;
    // Live: receive time, jittered by ±5 ms; logged: the sonde's clock, 37 s fast.
    live.push_back(at(100.0 + i + (i % 2 ? 0.005 : -0.005), temperature, 0.5));
    logged.push_back(at(137.0 + i, temperature, 0.5));
  }
  // A reading the probe repeated (the same values twice live): no telling which.
  live.push_back(at(130.0, 18.00, 0.5));
  // A logged reading the live stream never had, and one that matches nothing.
  logged.push_back(at(160.0, 25.0, 3.0));
  const auto e = estimate_clock_offset(logged, live);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->votes, 19u);  // 20 readings, the repeated one left out
  // Votes: 37.005 s for the 9 even i from 2, 36.995 s for the 10 odd i: the median is
  // 36.995 s, and 10 of the 19 deviations from it are 0.
  EXPECT_NEAR(e->offset_s, 36.995, 1e-9);
  EXPECT_NEAR(e->spread_s, 0.0, 1e-9);
}

TEST(ClockOffset, ValuesMustBeEqualNotClose) {
  const auto e = estimate_clock_offset({at(10.0, 18.0, 0.5)}, {at(0.0, 18.0 + 1e-12, 0.5)});
  EXPECT_FALSE(e);
  EXPECT_NE(values_key({{"a", 1.0}}), values_key({{"a", 1.0 + 1e-15}}));
  EXPECT_EQ(values_key({{"a", 1.0}, {"b", 2.0}}), values_key({{"b", 2.0}, {"a", 1.0}}));
}

}  // namespace
}  // namespace sf
