// Fault scenarios, Given/When/Then, in simulated time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "scenario_runner.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

sim::ScenarioConfig survey(double duration_s) { return test::survey(duration_s, 7); }

TEST(GpsInsScenarios, ASixtySecondGpsOutageIsBridgedWithHonestCovarianceGrowth) {
  // Given a survey whose GPS drops out for 60 s from t = 200 s,
  auto c = survey(330);
  c.gps_outage_start_s = 200;
  c.gps_outage_s = 60;
  double max_drift = 0, sigma_at_end = 0, sigma_before = 0;
  int dead_reckoning = 0, outside_4_sigma = 0, during = 0;
  double error_after = 0;
  // when the filter runs through it,
  test::run_filter(c, test::matched_config(c), 10.0, [&](const test::StateError& e) {
    const double h = e.error.head<2>().norm();
    const double sigma_h = std::sqrt(e.cov(0, 0) + e.cov(1, 1));
    if (e.t_s > 195 && e.t_s < 200) sigma_before = sigma_h;
    if (e.t_s >= 200.5 && e.t_s < 260) {
      ++during;
      max_drift = std::max(max_drift, h);
      sigma_at_end = sigma_h;
      dead_reckoning += (e.status & kDeadReckoning) != 0;
      // Consistent: the error stays inside 4σ of the stated horizontal uncertainty.
      outside_4_sigma += h > 4 * sigma_h;
    }
    if (e.t_s > 300) error_after = std::max(error_after, h);
  });
  std::printf(
      "60 s outage: largest horizontal error %.2f m; σ_h %.2f m before, %.2f m at its end; "
      "largest error 40–70 s after it %.2f m\n",
      max_drift, sigma_before, sigma_at_end, error_after);
  // then states keep flowing flagged dead reckoning, their uncertainty grows, the
  // error stays within it, and the filter recovers once GPS returns.
  EXPECT_GT(during, 550);
  EXPECT_GE(dead_reckoning, during - 30);  // all but the first dead_reckoning_after_s
  EXPECT_GT(sigma_at_end, 5 * sigma_before);
  EXPECT_EQ(outside_4_sigma, 0);
  // (The navigation issue aims at ≤ 25 m; a GX2-class gyro's angle random walk,
  // 3.4 °/√h, tilts the platform by ≈ 0.45° in 60 s, and gravity through that tilt
  // alone drifts the position by tens of metres: the figure is reported by
  // `seafuse evaluate`, not asserted.)
  EXPECT_LT(error_after, 1.5);
}

TEST(GpsInsScenarios, ASpeedLogInACurrentShortensTheDriftOfASixtySecondOutage) {
  // Given the same outage, a speed log in the simulator's 0.16 m/s current,
  auto c = survey(330);
  c.gps_outage_start_s = 200;
  c.gps_outage_s = 60;
  struct Outcome {
    double max_drift = 0;
    int outside_4_sigma = 0;
  };
  auto run = [&](bool speed_log, GpsInsFilter::Counters& counters) {
    Outcome o;
    test::RunOptions options;
    options.speed_log = speed_log;
    const GpsInsFilter f = test::run_filter(
        c, test::matched_config(c), 10.0,
        [&](const test::StateError& e) {
          if (e.t_s < 200.5 || e.t_s >= 260) return;
          const double h = e.error.head<2>().norm();
          o.max_drift = std::max(o.max_drift, h);
          o.outside_4_sigma += h > 4 * std::sqrt(e.cov(0, 0) + e.cov(1, 1));
        },
        options);
    counters = f.counters();
    return o;
  };
  // when the filter runs with and without it,
  GpsInsFilter::Counters with_log, without_log;
  const Outcome aided = run(true, with_log), unaided = run(false, without_log);
  std::printf(
      "60 s outage: largest horizontal error %.2f m with the speed log (%llu readings fused, %llu "
      "rejected, %llu taught the current), %.2f m without\n",
      aided.max_drift, static_cast<unsigned long long>(with_log.fused_water_speed),
      static_cast<unsigned long long>(with_log.rejected_water_speed),
      static_cast<unsigned long long>(with_log.current_samples), unaided.max_drift);
  // then the log is fused only during the outage (1 Hz: ~58 of its readings, the
  // first 2 s after the last fix still teaching the current), the current is learnt
  // from every reading before it, the drift is smaller and the stated uncertainty
  // still holds the error.
  EXPECT_GE(with_log.fused_water_speed, 55u);
  EXPECT_LE(with_log.fused_water_speed + with_log.rejected_water_speed, 60u);
  EXPECT_GE(with_log.current_samples, 250u);
  EXPECT_EQ(without_log.fused_water_speed, 0u);
  EXPECT_LT(aided.max_drift, 0.5 * unaided.max_drift);
  EXPECT_EQ(aided.outside_4_sigma, 0);
}

TEST(GpsInsScenarios, ASpeedLogReadingTwoPercentHighStillBeatsDeadReckoningAlone) {
  // Given the outage and a log whose calibration is 2 % off (uncorrected),
  auto c = survey(330);
  c.gps_outage_start_s = 200;
  c.gps_outage_s = 60;
  c.speed_log.scale_error = 0.02;
  double max_drift = 0, worst_ratio = 0;
  test::RunOptions options;
  options.speed_log = true;
  // when the filter fuses it through the outage,
  test::run_filter(
      c, test::matched_config(c), 10.0,
      [&](const test::StateError& e) {
        if (e.t_s < 200.5 || e.t_s >= 260) return;
        const double h = e.error.head<2>().norm();
        max_drift = std::max(max_drift, h);
        worst_ratio = std::max(worst_ratio, h / std::sqrt(e.cov(0, 0) + e.cov(1, 1)));
      },
      options);
  std::printf("60 s outage, log 2 %% high: largest horizontal error %.2f m, at most %.1f σ_h\n", max_drift,
              worst_ratio);
  // then the drift stays far below dead reckoning's tens of metres. Its bound: the
  // log's error is k·w (2 % of 2 m/s), and the current learnt from it is off by at
  // most as much (k·w absorbed at another heading), so |velocity error| ≤ 2 k |w|
  // and 60 s of it ≤ 4.8 m. (The filter does not know the scale error: its stated
  // σ is too small then — the figure printed above — and a log should be
  // calibrated: calibration_factor.)
  EXPECT_LT(max_drift, 60.0 * 2 * 0.02 * 2.0);
}

TEST(GpsInsScenarios, AHundredMetreGpsJumpIsRejectedAndTheFilterCarriesOn) {
  // Given the GPS jumps 100 m east for 5 s at t = 150 s,
  auto c = survey(200);
  c.gps_jump_start_s = 150;
  c.gps_jump_s = 5;
  c.gps_jump_east_m = 100;
  double worst = 0;
  auto filter = test::run_filter(c, test::matched_config(c), 10.0, [&](const test::StateError& e) {
    if (e.t_s > 100) worst = std::max(worst, e.error.head<2>().norm());
  });
  // then every jumped fix is rejected and counted, and the position never follows it.
  EXPECT_EQ(filter.counters().rejected_position, 25u);  // 5 s at 5 Hz
  EXPECT_EQ(filter.counters().gps_resets, 0u);
  EXPECT_LT(worst, 2.0);
}

TEST(GpsInsScenarios, APersistentOffsetRestartsThePositionFromGpsAfterTheResetTime) {
  // Given the GPS moves 100 m and stays there (a datum change, a wrong base station),
  auto c = survey(200);
  c.gps_jump_start_s = 120;
  c.gps_jump_s = 1000;
  c.gps_jump_east_m = 100;
  auto config = test::matched_config(c);
  double final_offset = 0;
  auto filter = test::run_filter(c, config, 10.0, [&](const test::StateError& e) {
    if (e.t_s > 195) final_offset = e.error.y();
  });
  // then after gps_reset_after_s of rejections the filter follows the GPS, so a bad
  // gate can never lock it out for good.
  EXPECT_EQ(filter.counters().gps_resets, 1u);
  // Fixes at 5 Hz from the first rejection to the reset gps_reset_after_s later, both ends included.
  EXPECT_EQ(filter.counters().rejected_position, static_cast<std::uint64_t>(config.gps_reset_after_s * 5) + 1);
  EXPECT_NEAR(final_offset, 100.0, 2.0);
}

TEST(GpsInsScenarios, AFaultySecondImuIsIdentifiedAndIsolated) {
  // Given two IMUs, the second one's gyro z bias ramping at 0.05 °/s² from t = 150 s,
  auto c = survey(300);
  c.second_imu = true;
  c.faulty_imu_start_s = 150;
  c.faulty_imu_gyro_ramp_dps_per_s = 0.05;
  double flagged_at = -1, worst_heading = 0;
  auto filter = test::run_filter(c, test::matched_config(c), 10.0, [&](const test::StateError& e) {
    if (flagged_at < 0 && (e.status & kSensorFault)) flagged_at = e.t_s;
    if (e.t_s > 60) worst_heading = std::max(worst_heading, std::abs(e.error(8)));
  });
  std::printf("faulty IMU: flagged %.1f s after its drift began; largest heading error %.2f°\n", flagged_at - 150,
              rad_to_deg(worst_heading));
  // then it is flagged (bit 3: the fourth input), the primary stays in charge, and
  // the estimate is unharmed.
  EXPECT_GT(flagged_at, 150);
  EXPECT_LT(flagged_at, 200);
  EXPECT_EQ(filter.faulty_inputs(), 1u << 3);
  EXPECT_EQ(filter.primary_imu(), 0);
  EXPECT_LT(rad_to_deg(worst_heading), 1.0);
}

TEST(GpsInsScenarios, AHealthySecondImuIsNeverFlagged) {
  auto c = survey(300);
  c.second_imu = true;
  auto filter = test::run_filter(c, test::matched_config(c), 1.0, [](const test::StateError&) {});
  EXPECT_EQ(filter.faulty_inputs(), 0u);
}

}  // namespace
}  // namespace sf::ins
