// Every aiding path runs: each test counts the updates a path applied against
// the rate its measurements arrive at, so a path that silently never fuses
// (as a magnetometer outside the IMU's sample once did) fails here.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scenario_runner.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

sim::ScenarioConfig survey(double duration_s) { return test::survey(duration_s, 21); }

struct HeadingErrors {
  double rms_deg = 0, last_deg = 0, last_sigma_deg = 0;
  int n = 0;
};

// The heading part of the attitude error (about down), after `from_s`.
std::function<void(const test::StateError&)> heading_errors(HeadingErrors& out, double from_s) {
  return [&out, from_s](const test::StateError& e) {
    if (e.t_s < from_s) return;
    const double d = rad_to_deg(e.error(8));
    out.rms_deg = std::sqrt((out.rms_deg * out.rms_deg * out.n + d * d) / (out.n + 1));
    out.last_deg = d;
    out.last_sigma_deg = rad_to_deg(std::sqrt(e.cov(8, 8)));
    ++out.n;
  };
}

// Updates a path at `rate_hz` can apply from alignment to the end: the
// alignment window and one period of slack are all it may miss.
void expect_every_update(std::uint64_t fused, double rate_hz, double duration_s, const GpsInsConfig& c) {
  const double possible = rate_hz * duration_s;
  EXPECT_LE(static_cast<double>(fused), possible + 1);
  EXPECT_GE(static_cast<double>(fused), possible - rate_hz * (c.alignment_s + 1) - 1);
}

TEST(GpsInsAidingPaths, AMagnetometerOfItsOwnIsFusedAtItsRateAndHoldsTheHeading) {
  // Given a survey whose only heading source is a magnetometer that arrives as
  // measurements of a sensor of its own (as a dataset's mag.csv does),
  const auto c = survey(240);
  GpsInsConfig config = test::with_magnetometer(test::matched_config(c), c);
  config.heading_source = "magnetometer";
  test::RunOptions options;
  options.heading_sensor = "";
  options.separate_magnetometer = true;
  // when the filter runs,
  HeadingErrors heading;
  const GpsInsFilter f = test::run_filter(c, config, 10.0, heading_errors(heading, 60), options);
  std::printf("magnetometer only: %llu updates, heading RMS %.2f° after 60 s\n",
              static_cast<unsigned long long>(f.counters().fused_magnetometer), heading.rms_deg);
  // then it is fused at its configured rate, and it alone holds the heading to a
  // fraction of a degree (the GX2-class gyro would drift degrees without it).
  expect_every_update(f.counters().fused_magnetometer, config.magnetometer_rate_hz, 240, config);
  EXPECT_EQ(f.counters().fused_heading, 0u);
  EXPECT_LT(heading.rms_deg, 1.0);
}

TEST(GpsInsAidingPaths, AMagnetometerInsideTheImuSampleIsFusedAtItsRateToo) {
  // Given the same magnetometer inside the IMU's own samples (as the GX2 sends it),
  const auto c = survey(120);
  GpsInsConfig config = test::with_magnetometer(test::matched_config(c), c);
  config.heading_source = "magnetometer";
  test::RunOptions options;
  options.heading_sensor = "";
  HeadingErrors heading;
  // when the filter runs, then it is fused at its rate.
  const GpsInsFilter f = test::run_filter(c, config, 10.0, heading_errors(heading, 60), options);
  expect_every_update(f.counters().fused_magnetometer, config.magnetometer_rate_hz, 120, config);
}

TEST(GpsInsAidingPaths, ADualAntennaReceiversHeadingIsFusedWithEachHeading) {
  // Given the headings come from the GPS receiver itself (a dual-antenna HDT),
  const auto c = survey(120);
  const GpsInsConfig config = test::matched_config(c);
  test::RunOptions options;
  options.heading_sensor = "gps";
  HeadingErrors heading;
  // when the filter runs, then every heading after the alignment is fused.
  const GpsInsFilter f = test::run_filter(c, config, 10.0, heading_errors(heading, 30), options);
  expect_every_update(f.counters().fused_heading, c.compass.rate_hz, 120, config);
  EXPECT_EQ(f.counters().rejected_heading, 0u);
  EXPECT_LT(heading.rms_deg, 1.0);
}

TEST(GpsInsAidingPaths, AReceiverWithoutVelocityStillAlignsOnTheCourseOfItsFixes) {
  // Given a receiver that gives fixes only (GGA, no RMC or VTG) and no heading
  // sensor at all, on a boat under way at 2 m/s,
  const auto c = survey(200);
  GpsInsConfig config = test::matched_config(c);
  config.heading_source = "gps_course";
  test::RunOptions options;
  options.gps_velocity = false;
  options.heading_sensor = "";
  HeadingErrors heading;
  // when the filter runs,
  const GpsInsFilter f = test::run_filter(c, config, 10.0, heading_errors(heading, 150), options);
  std::printf("fixes only: aligned %d, heading error %.2f° (σ %.2f°) at the end\n", f.aligned(), heading.last_deg,
              heading.last_sigma_deg);
  // then it aligns on the course of successive fixes, fuses every fix after
  // that, and the turns of the survey bring its heading within a few degrees,
  // as its own covariance says (3σ).
  ASSERT_TRUE(f.aligned());
  EXPECT_EQ(f.counters().fused_velocity, 0u);
  EXPECT_GT(f.counters().fused_position, static_cast<std::uint64_t>(c.gps.rate_hz * 100));
  EXPECT_LT(std::abs(heading.last_deg), 5.0);
  EXPECT_LT(std::abs(heading.last_deg), 3 * heading.last_sigma_deg);
}

}  // namespace
}  // namespace sf::ins
