// The gating-and-recovery rules on their own: what each sequence of tests makes
// the monitor do, and the covariance a restart leaves.

#include <gtest/gtest.h>

#include <random>

#include "gps_restart.hpp"
#include "measurement_models.hpp"
#include "noise_scale.hpp"
#include "sf/geodesy.hpp"
#include "track_monitor.hpp"

namespace sf::ins {
namespace {

constexpr TimeNs kFixPeriod = kNsPerSecond / 5;  // 5 Hz
constexpr double kGate = 21.1;                   // χ²(3) at 0.9999

TEST(GpsTrackMonitor, EveryFixRejectedForTheResetTimeRestartsAndSaysWhy) {
  // Given fixes rejected beyond the glitch radius (a jump) at 5 Hz,
  TrackMonitor m("gps_position", TrackPolicy{});
  // when they go on for 10 s,
  for (int k = 0; k < 50; ++k)
    EXPECT_EQ(m.record(k * kFixPeriod, 400, 3, kGate, false, false).action, TrackMonitor::Action::none) << k;
  const auto v = m.record(50 * kFixPeriod, 400, 3, kGate, false, false);
  // then the 51st, 10 s after the first, restarts the filter, naming the streak.
  EXPECT_EQ(v.action, TrackMonitor::Action::restart);
  EXPECT_NE(v.reason.find("every test rejected for 10.0 s (51 in a row"), std::string::npos) << v.reason;
}

TEST(GpsTrackMonitor, AnAcceptedFixEndsTheStreak) {
  TrackMonitor m("gps_position", TrackPolicy{});
  for (int k = 0; k < 40; ++k) m.record(k * kFixPeriod, 400, 3, kGate, false, false);
  m.record(40 * kFixPeriod, 2, 3, kGate, true, true);
  for (int k = 41; k < 90; ++k)
    EXPECT_EQ(m.record(k * kFixPeriod, 400, 3, kGate, false, false).action, TrackMonitor::Action::none) << k;
}

TEST(GpsTrackMonitor, RejectionsWithinTheGlitchRadiusInflateAfterASecond) {
  // Given fixes rejected with innovations within the glitch radius,
  TrackMonitor m("gps_position", TrackPolicy{});
  // when they go on, then the first second is waited out, and from then on each
  // one asks for the covariance to grow.
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(m.record(k * kFixPeriod, 30, 3, kGate, false, true).action, TrackMonitor::Action::none) << k;
  EXPECT_EQ(m.record(5 * kFixPeriod, 30, 3, kGate, false, true).action, TrackMonitor::Action::inflate);
  EXPECT_EQ(m.record(6 * kFixPeriod, 30, 3, kGate, false, true).action, TrackMonitor::Action::inflate);
  // Beyond the radius (a jump) nothing grows.
  EXPECT_EQ(m.record(7 * kFixPeriod, 3000, 3, kGate, false, false).action, TrackMonitor::Action::none);
}

TEST(GpsTrackMonitor, AcceptedInnovationsFarAboveTheCovarianceRestartAsLostTrack) {
  // Given 20 accepted fixes whose NIS averages 5 per degree of freedom (errors
  // more than twice what the filter states), with huge rejected ones between,
  TrackMonitor m("gps_position", TrackPolicy{});
  TrackMonitor::Verdict last;
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(m.record((2 * k) * kFixPeriod, 5000, 3, kGate, false, false).action, TrackMonitor::Action::none);
    last = m.record((2 * k + 1) * kFixPeriod, 15, 3, kGate, true, true);
    if (k < 19) {
      EXPECT_EQ(last.action, TrackMonitor::Action::none) << k;
    }
  }
  // then the 20th restarts the filter, saying how far off the innovations are.
  EXPECT_EQ(last.action, TrackMonitor::Action::restart);
  EXPECT_NE(last.reason.find("average 5.00 NIS per degree of freedom"), std::string::npos) << last.reason;
}

TEST(GpsTrackMonitor, AnOptimisticButTrackingFilterIsLeftAlone) {
  // Given accepted fixes at 3.9 NIS per dof (errors twice the stated σ, just),
  TrackMonitor m("gps_position", TrackPolicy{});
  for (int k = 0; k < 200; ++k)
    EXPECT_EQ(m.record(k * kFixPeriod, 3.9 * 3, 3, kGate, true, true).action, TrackMonitor::Action::none) << k;
}

TEST(GpsNoiseScale, AConsistentSensorKeepsItsStatedNoise) {
  // Given innovations exactly as noisy as the sensor states (NIS ~ χ²(3)),
  NoiseScale s(50, 100);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n;
  double sum = 0, largest = 0, largest_early = 0;
  for (int k = 0; k < 5000; ++k) {
    double x = 0;
    for (int i = 0; i < 3; ++i) {
      const double z = n(rng);
      x += z * z;
    }
    // With R scaled by the current value, the NIS shrinks by it.
    s.record(x / s.value(), 3);
    sum += s.value();
    (k < 100 ? largest_early : largest) = std::max(k < 100 ? largest_early : largest, s.value());
  }
  // then the scale stays near 1: the average of 50 tests of χ²(3)/3 has a σ of
  // 0.08, so 1.4 is 5σ away, and the mean excess is a fraction of that. Early
  // on the average is over fewer tests (5 of them the stated noise's): at worst
  // σ 0.26 (after 5), so 2.3 is 5σ away.
  EXPECT_LT(largest, 1.4);
  EXPECT_LT(largest_early, 2.3);
  EXPECT_LT(sum / 5000, 1.1);
}

TEST(GpsNoiseScale, ASensorThreeTimesNoisierThanItSaysIsWeightedNineTimesLess) {
  // Given innovations 3 times the stated σ while the filter's own uncertainty is
  // negligible (the NIS is the innovation over the scaled noise),
  NoiseScale s(50, 100);
  std::mt19937_64 rng(6);
  std::normal_distribution<double> n;
  double sum = 0;
  for (int k = 0; k < 2000; ++k) {
    double x = 0;
    for (int i = 0; i < 3; ++i) {
      const double z = 3 * n(rng);
      x += z * z;
    }
    s.record(x / s.value(), 3);
    if (k >= 1000) sum += s.value();
  }
  // then the variance scale settles at 9 (±0.7, 1σ of a 50-test average, from its mean).
  EXPECT_NEAR(sum / 1000, 9.0, 1.0);
}

TEST(GpsNoiseScale, NoAdaptationWhenTheMaximumIsOne) {
  NoiseScale s(50, 1);
  for (int k = 0; k < 100; ++k) s.record(1000, 3);
  EXPECT_EQ(s.value(), 1.0);
}

TEST(GpsRestart, PositionAndVelocityTakeTheGpsValuesAndCovarianceAndLoseTheirCorrelations) {
  // Given a filter with correlations everywhere,
  ErrorStateKf kf;
  NavState x;
  x.p_llh = {deg_to_rad(46.5), deg_to_rad(6.6), 400};
  x.v_ned_mps = {5, 5, 1};
  x.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3::UnitZ()));
  Eigen::Matrix<double, kErrorStates, kErrorStates> A = Eigen::Matrix<double, kErrorStates, kErrorStates>::Random();
  const ErrorMatrix P0 = 1e-4 * (A * A.transpose()) + 1e-6 * ErrorMatrix::Identity();
  kf.initialise(x, P0);
  // when it restarts from a fix and a velocity,
  GpsRestart gps;
  gps.antenna_llh = {deg_to_rad(46.5001), deg_to_rad(6.6001), 410};
  gps.fix_cov_ned_m2 = Vector3(0.04, 0.09, 0.16).asDiagonal();
  gps.lever_b_m = {0, 0, -1.2};
  gps.v_ned_mps = Vector3(1, 2, 0);
  gps.velocity_cov = Vector3(0.01, 0.01, 0.02).asDiagonal();
  RestartInflation add;
  add.attitude_ned_rad2 = Vector3(1e-3, 1e-3, 4e-3).asDiagonal();
  add.gyro_bias_var = 1e-6;
  add.accel_bias_var = 1e-2;
  restart_from_gps(kf, gps, add);
  // then the antenna sits on the fix, the velocity is the GPS's, their covariance
  // the measurement's with no correlation left, the attitude and bias variances
  // have grown, and P is still a covariance.
  const Vector3 antenna = kf.x().p_llh + metres_to_llh(kf.x().p_llh) * (kf.x().C_nb() * gps.lever_b_m);
  EXPECT_LT(((antenna - gps.antenna_llh).cwiseProduct(Vector3(6.4e6, 4.4e6, 1.0))).norm(), 1e-3);
  EXPECT_EQ(kf.x().v_ned_mps, *gps.v_ned_mps);
  const ErrorMatrix& P = kf.P();
  const Matrix3 T = metres_to_llh(gps.antenna_llh);
  EXPECT_LT((T.inverse() * P.block<3, 3>(kPos, kPos) * T.inverse().transpose() - gps.fix_cov_ned_m2).norm(), 1e-6);
  EXPECT_EQ(Matrix3(P.block<3, 3>(kVel, kVel)), gps.velocity_cov);
  for (int b : {kAtt, kBg, kBa, kKg, kKa}) {
    EXPECT_EQ(Matrix3(P.block<3, 3>(kPos, b)), Matrix3::Zero()) << b;
    EXPECT_EQ(Matrix3(P.block<3, 3>(kVel, b)), Matrix3::Zero()) << b;
  }
  const auto trace = [](const ErrorMatrix& m, int b) { return m.block<3, 3>(b, b).trace(); };
  EXPECT_NEAR(trace(P, kAtt), trace(P0, kAtt) + 6e-3, 1e-12);
  EXPECT_NEAR(trace(P, kBa), trace(P0, kBa) + 3e-2, 1e-12);
  EXPECT_TRUE(kf.check_covariance());
}

}  // namespace
}  // namespace sf::ins
