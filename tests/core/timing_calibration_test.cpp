// `seafuse calibrate timing`: the shift estimator on a signal of known shift, and
// the three offsets recovered from simulated surveys with offsets injected
// (the simulator's TimingErrorConfig) and without.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibrate/time_shift.hpp"
#include "calibrate/timing_calibration.hpp"
#include "dataset/dataset_reader.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf::calibrate {
namespace {

// A heading that turns now and then: 0.2 rad/s for 15 s every 100 s.
double turning_heading(double t) {
  const double period = 100.0, turn = 15.0, rate = 0.2;
  const double whole = std::floor(t / period);
  const double in_period = std::min(t - whole * period, turn);
  return rate * (whole * turn + in_period);
}

TEST(TimeShift, RecoversAKnownShiftWithAnHonestSigma) {
  // Given a reference at 100 Hz and an observation at 10 Hz of the same motion
  // 137 ms earlier, with noise σ 0.01 rad and an offset and a drift of its own,
  Series reference, observed;
  for (int k = 0; k <= 100 * 1200; ++k) reference.add(k * 0.01, turning_heading(k * 0.01) + 1e-4 * k * 0.01);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  const double shift = 0.137;
  double sum_rate_sq = 0;
  for (int k = 20; k <= 10 * 1190; ++k) {
    const double t = k * 0.1;
    observed.add(t, turning_heading(t + shift) + 0.3 + noise(rng));
    const double rate = turning_heading(t + 0.05) - turning_heading(t - 0.05);
    sum_rate_sq += (rate / 0.1) * (rate / 0.1);
  }
  const ShiftChannel channel[] = {{&observed, &reference}};
  const ShiftEstimate e = estimate_shift(channel);
  ASSERT_TRUE(e.found);
  // then the shift is found within 4σ of least squares' own σ, σ_noise / √Σẏ²
  // (the per-segment offsets and drifts take a little of the signal: the
  // jackknife's σ is between half and twice it).
  const double sigma_ls = 0.01 / std::sqrt(sum_rate_sq);
  EXPECT_NEAR(e.shift_s, shift, 4 * sigma_ls);
  EXPECT_GT(e.sigma_s, 0.5 * sigma_ls);
  EXPECT_LT(e.sigma_s, 2.0 * sigma_ls);
  EXPECT_NEAR(e.residual_rms, 0.01, 0.002);
}

TEST(TimeShift, AShiftBeyondTheSearchIsNotFound) {
  Series reference, observed;
  for (int k = 0; k <= 100 * 600; ++k) reference.add(k * 0.01, turning_heading(k * 0.01));
  for (int k = 20; k <= 10 * 590; ++k) observed.add(k * 0.1, turning_heading(k * 0.1 + 0.8));
  const ShiftChannel channel[] = {{&observed, &reference}};
  ShiftOptions narrow;
  narrow.max_shift_s = 0.5;
  EXPECT_FALSE(estimate_shift(channel, narrow).found);
  EXPECT_NEAR(estimate_shift(channel).shift_s, 0.8, 1e-3);
}

class SimulatedTiming : public ::testing::Test {
 protected:
  TimingCalibration calibrate(const sim::TimingErrorConfig& timing) {
    sim::SurveyConfig survey;
    survey.scenario.seed = 11;
    // An hour's survey with an RTK receiver (2 cm fixes, 2 cm/s velocities): the
    // velocity's lag shows as τ·Δv in the positions, 0.5 m at a turn, which a
    // 3 m fix would bury, and each offset's σ falls as 1/√(turns)
    // (docs/timing-calibration.md).
    survey.scenario.path.duration_s = 3600;
    survey.scenario.gps.uere_m = 0.03;
    survey.scenario.gps.velocity_sigma_mps = 0.02;
    survey.scenario.timing = timing;
    const sim::SurveyFiles files = sim::write_survey(survey, dir_.path());
    const DatasetMapping mapping{"imu", "gps", "", "compass"};
    DatasetReader reader(files.dataset, mapping);
    TimingOptions options;
    options.gps_lever_arm_b_m = survey.scenario.gps.lever_arm_b_m;
    return calibrate_timing(reader, options);
  }
  test::TempDir dir_;
};

// The aim: each offset within ±10 ms; and within 4σ of its stated 1σ (with
// 1 ms for the estimator's own resolution), a σ that must itself be below the
// aim to mean anything.
void expect_recovered(const std::optional<ShiftEstimate>& e, double injected_s, const char* what) {
  ASSERT_TRUE(e && e->found) << what;
  EXPECT_NEAR(e->shift_s, injected_s, 0.010) << what;
  EXPECT_NEAR(e->shift_s, injected_s, 4 * e->sigma_s + 1e-3) << what << " σ " << e->sigma_s;
  EXPECT_LT(e->sigma_s, 0.010) << what;
}

TEST_F(SimulatedTiming, InjectedOffsetsAreRecoveredWithinTenMilliseconds) {
  sim::TimingErrorConfig timing;
  timing.imu_stamp_offset_s = -0.250;
  timing.gps_velocity_lag_s = 0.130;
  timing.compass_lag_s = 0.080;
  const TimingCalibration c = calibrate(timing);
  EXPECT_EQ(c.imu_samples, 360001u);
  expect_recovered(c.gps_velocity_lag, 0.130, "GPS velocity");
  expect_recovered(c.imu_offset, -0.250, "IMU");
  expect_recovered(c.compass_lag, 0.080, "compass");
}

TEST_F(SimulatedTiming, TrueStampsGiveZeroOffsets) {
  const TimingCalibration c = calibrate({});
  expect_recovered(c.gps_velocity_lag, 0.0, "GPS velocity");
  expect_recovered(c.imu_offset, 0.0, "IMU");
  expect_recovered(c.compass_lag, 0.0, "compass");
}

}  // namespace
}  // namespace sf::calibrate
