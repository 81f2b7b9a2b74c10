#include <gtest/gtest.h>

#include <limits>

#include "sf/time.hpp"

namespace sf {
namespace {

TEST(Time, DaysFromCivilMatchesKnownEpochs) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(2000, 1, 1), 10957);  // 946684800 s / 86400
  EXPECT_EQ(days_from_civil(2000, 3, 1), 11017);  // 2000 is a leap year: Feb has 29 days
  EXPECT_EQ(days_from_civil(1969, 12, 31), -1);
}

TEST(Time, SecondsToNsRoundsAndIsDefinedForEveryDouble) {
  EXPECT_EQ(seconds_to_ns(1.5), 1'500'000'000);
  EXPECT_EQ(seconds_to_ns(-0.0000000014), -1);  // to the nearest nanosecond
  EXPECT_EQ(seconds_to_ns(1e300), static_cast<TimeNs>(9.2e18));
  EXPECT_EQ(seconds_to_ns(-1e300), -static_cast<TimeNs>(9.2e18));
  EXPECT_EQ(seconds_to_ns(std::numeric_limits<double>::infinity()), static_cast<TimeNs>(9.2e18));
  EXPECT_EQ(seconds_to_ns(std::numeric_limits<double>::quiet_NaN()), 0);
  static_assert(seconds_to_ns(2.0) == 2 * kNsPerSecond);
}

TEST(Time, RejectsImpossibleDates) {
  EXPECT_FALSE(days_from_civil(2026, 2, 29));
  EXPECT_FALSE(days_from_civil(1900, 2, 29));  // not a leap year
  EXPECT_TRUE(days_from_civil(2024, 2, 29));
  EXPECT_FALSE(days_from_civil(2026, 13, 1));
  EXPECT_FALSE(days_from_civil(2026, 4, 31));
  EXPECT_FALSE(utc_to_ns(2026, 1, 1, 24, 0, 0));
}

TEST(Time, Iso8601RoundTripsWithNanoseconds) {
  const auto t = utc_to_ns(2026, 6, 15, 9, 0, 0.2);
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 1781514000200000000);
  EXPECT_EQ(format_iso8601(*t), "2026-06-15T09:00:00.200000000Z");
  EXPECT_EQ(parse_iso8601(format_iso8601(*t)), t);
  EXPECT_EQ(format_iso8601(-1), "1969-12-31T23:59:59.999999999Z");
  EXPECT_FALSE(parse_iso8601("2026-06-15 09:00:00Z"));
  EXPECT_FALSE(parse_iso8601("2026-06-15T09:00:00"));
}

}  // namespace
}  // namespace sf
