// Propagation against the physics it models.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "error_state_kf.hpp"
#include "gps_ins_config.hpp"
#include "measurement_models.hpp"
#include "sf/geodesy.hpp"

namespace sf::ins {
namespace {

TEST(GpsInsPropagation, AStationaryLevelImuAt45DegreesStaysPutForTenMinutes) {
  // Given a level vehicle at rest at 45° N heading 30°, and the exact readings of
  // an ideal IMU there (the Earth's rate and minus gravity in the body frame),
  NavState x;
  x.p_llh = {deg_to_rad(45.0), deg_to_rad(6.6), 400.0};
  x.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(deg_to_rad(30.0), Vector3::UnitZ()));
  const Matrix3 C_bn = x.C_nb().transpose();
  const double lat = x.p_llh.x();
  const Vector3 omega_ie_n(wgs84::kEarthRate_rps * std::cos(lat), 0, -wgs84::kEarthRate_rps * std::sin(lat));
  const ImuInput u{C_bn * omega_ie_n, C_bn * Vector3(0, 0, -wgs84::normal_gravity_mps2(lat, 400.0))};
  ErrorStateKf kf;
  ErrorMatrix P = ErrorMatrix::Identity() * 1e-6;
  kf.initialise(x, P);
  // when 10 minutes are propagated at 100 Hz,
  for (int i = 0; i < 60000; ++i) kf.propagate(u, 0.01, ImuNoise{});
  // then position, velocity and attitude have not moved (Earth rate, transport
  // rate and gravity cancel exactly), and the covariance is still a covariance.
  const NavState& y = kf.x();
  const double M = wgs84::meridian_radius_m(lat) + 400, N = wgs84::prime_vertical_radius_m(lat) + 400;
  EXPECT_LT(std::abs(y.p_llh.x() - x.p_llh.x()) * M, 1e-3);
  EXPECT_LT(std::abs(y.p_llh.y() - x.p_llh.y()) * N * std::cos(lat), 1e-3);
  EXPECT_LT(std::abs(y.p_llh.z() - x.p_llh.z()), 1e-3);
  EXPECT_LT(y.v_ned_mps.norm(), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(y.q_nb.conjugate() * x.q_nb).angle(), 1e-9);
  EXPECT_TRUE(kf.check_covariance());
}

TEST(GpsInsPropagation, CovarianceGrowsAsTheNoiseDensitiesSay) {
  // Velocity error variance grows as σ_av² t from the accelerometer's white noise
  // plus σ_au² t³/3 from its bias random walk; heading error variance likewise
  // σ_gv² t + σ_gu² t³/3 (level, at rest, over times short against Schuler's 84 min).
  NavState x;
  x.p_llh = {deg_to_rad(46.5), deg_to_rad(6.6), 420.0};
  const ImuInput u{Vector3::Zero(), Vector3(0, 0, -9.806)};
  ErrorStateKf kf;
  kf.initialise(x, ErrorMatrix::Zero());
  ImuNoise noise;
  for (int i = 0; i < 1000; ++i) kf.propagate(u, 0.01, noise);  // 10 s
  const double t = 10.0;
  auto sq = [](double v) { return v * v; };
  const double velocity_var = sq(noise.accel_noise_mps2_rthz) * t + sq(noise.accel_bias_walk_mps3_rthz) * t * t * t / 3;
  EXPECT_NEAR(kf.P()(kVel + 2, kVel + 2), velocity_var, 1e-3 * velocity_var);
  const double heading_var = sq(noise.gyro_noise_rps_rthz) * t + sq(noise.gyro_bias_walk_rps2_rthz) * t * t * t / 3;
  EXPECT_NEAR(kf.P()(kAtt + 2, kAtt + 2), heading_var, 1e-3 * heading_var);
}

// The covariance gathered over the default interval T (40 ms,
// ErrorStateKf::set_covariance_interval) against the same filter propagating it
// at every sample. Over T the gathered step linearises once, at the interval's
// first state and mean input, where the per-sample steps linearise at each
// sample: their Φ differ to first order by Σ (F_i − F̄) dt, which is F's change
// across the interval, ω T / 2 of its attitude-dependent blocks (0.6 % at
// 0.3 rad/s and 40 ms), and Q_d not at all to first order (G Q Gᵀ turns with the
// attitude but the densities are the same on every axis). The GPS updates then
// contract what difference there is. So the two agree to within a few tenths of
// a percent of each σ; the stated tolerance for "accuracy unchanged" is 1 % of
// each σ, asserted here. A gathering that lost samples (an interval's dt not
// summed, its mean input wrong) moves the σ by tens of percent.
TEST(GpsInsPropagation, CovarianceGatheredOverTheDefaultIntervalAgreesWithEverySampleToAPercentOfEachSigma) {
  NavState x;
  x.p_llh = {deg_to_rad(46.5), deg_to_rad(6.6), 420.0};
  x.v_ned_mps = {2.0, 0.0, 0.0};
  // A boat turning at 0.3 rad/s at 2 m/s, rolling ±3° every 4 s.
  auto imu_at = [](double t) {
    const double roll_rate = deg_to_rad(3.0) * (2 * kPi / 4.0) * std::cos(2 * kPi * t / 4.0);
    return ImuInput{Vector3(roll_rate, 0.0, 0.3), Vector3(0.0, 0.6, -9.806)};
  };
  ErrorMatrix P = ErrorMatrix::Zero();
  const Matrix3 to_llh = metres_to_llh(x.p_llh);
  P.block<3, 3>(kPos, kPos) = to_llh * Matrix3::Identity() * 4.0 * to_llh;
  P.block<3, 3>(kVel, kVel).diagonal().setConstant(0.01);
  P.block<3, 3>(kAtt, kAtt).diagonal() << 1e-4, 1e-4, 1e-3;
  P.block<3, 3>(kBg, kBg).diagonal().setConstant(1e-6);
  P.block<3, 3>(kBa, kBa).diagonal().setConstant(1e-4);
  P.block<3, 3>(kKg, kKg).diagonal().setConstant(1e-5);
  P.block<3, 3>(kKa, kKa).diagonal().setConstant(1e-5);
  ErrorStateKf every, gathered;
  every.initialise(x, P);
  gathered.initialise(x, P);
  const double interval_s = GpsInsConfig{}.covariance_interval_s;
  gathered.set_covariance_interval(interval_s);
  const ImuNoise noise;
  const Matrix3 R = to_llh * Matrix3::Identity() * 2.25 * to_llh;  // 1.5 m fixes at 5 Hz
  int covariance_steps = 0;
  for (int i = 1; i <= 6000; ++i) {  // 60 s at 100 Hz
    const ImuInput u = imu_at(0.01 * i);
    every.propagate(u, 0.01, noise);
    covariance_steps += gathered.propagate(u, 0.01, noise) ? 1 : 0;
    if (i % 20 != 0) continue;
    for (ErrorStateKf* kf : {&every, &gathered}) {
      const Linearised<3> h = gps_position(kf->x(), Vector3::Zero());
      kf->update<3>(Vector3::Zero(), h.H, R, 0.0);
    }
  }
  // One step per interval (its samples fall on the fixes' 200 ms): the gathering is real.
  EXPECT_EQ(covariance_steps, static_cast<int>(std::lround(60.0 / interval_s)));
  const Eigen::Matrix<double, kErrorStates, 1> sigma_every = every.P().diagonal().cwiseSqrt();
  const Eigen::Matrix<double, kErrorStates, 1> sigma_gathered = gathered.P().diagonal().cwiseSqrt();
  const double worst = (sigma_gathered.cwiseQuotient(sigma_every).array() - 1.0).abs().maxCoeff();
  std::printf("largest relative difference of a σ after 60 s: %.2e (tolerance 1e-2)\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(GpsInsPropagation, ReadingTheCovarianceMidIntervalBringsItUpToTheMeansTime) {
  NavState x;
  x.p_llh = {deg_to_rad(46.5), deg_to_rad(6.6), 420.0};
  ErrorStateKf every, gathered;
  every.initialise(x, ErrorMatrix::Identity() * 1e-6);
  gathered.initialise(x, ErrorMatrix::Identity() * 1e-6);
  gathered.set_covariance_interval(0.05);
  const ImuInput u{Vector3(0.01, -0.02, 0.2), Vector3(0.1, 0.3, -9.79)};
  // One sample into a 50 ms interval: nothing propagated yet, but what is read
  // is the covariance at the sample's time, the same step as the per-sample filter's.
  EXPECT_TRUE(every.propagate(u, 0.01, ImuNoise{}));
  EXPECT_FALSE(gathered.propagate(u, 0.01, ImuNoise{}));
  const double scale = every.P().cwiseAbs().maxCoeff();
  EXPECT_LT((gathered.P() - every.P()).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_GT((gathered.P() - ErrorMatrix::Identity() * 1e-6).cwiseAbs().maxCoeff(), 1e-9);  // it did move
}

// The rotation exponential's series branch (below 0.05 rad) against the closed form
// in long double: the terms the series leaves out are under 4e-18, so what is left
// is double rounding, a few units of 2⁻⁵³ on each component.
TEST(GpsInsPropagation, TheSmallAngleExponentialMatchesTheClosedFormToRounding) {
  const Vector3 axis = Vector3(0.3, -0.8, 0.52).normalized();
  double worst = 0;
  for (double angle = 1e-15; angle < 0.2; angle *= 1.1) {
    const Vector3 theta = angle * axis;
    const Eigen::Quaterniond q = quaternion_from_rotation_vector(theta);
    const long double half = 0.5L * static_cast<long double>(angle);
    const long double s = std::sin(half) / static_cast<long double>(angle);
    const long double expected[4] = {std::cos(half), s * theta.x(), s * theta.y(), s * theta.z()};
    const double got[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int i = 0; i < 4; ++i) worst = std::max(worst, static_cast<double>(std::fabs(got[i] - expected[i])));
  }
  EXPECT_LT(worst, 4 * std::numeric_limits<double>::epsilon()) << "largest component error " << worst;
}

// EarthTerms takes sin 2φ and sin 4φ from sinφ, cosφ: gravity and its slope agree
// with the formula evaluated with the library's sin to rounding, at every latitude.
TEST(GpsInsPropagation, GravityFromDoubleAnglesMatchesTheNormalGravityFormula) {
  for (double lat_deg = -89.5; lat_deg <= 89.5; lat_deg += 0.5) {
    const double lat = deg_to_rad(lat_deg), h = 421.5;
    const EarthTerms e(Vector3(lat, 0.1, h), Vector3::Zero());
    const double s2 = std::sin(lat) * std::sin(lat), sin_2 = std::sin(2 * lat);
    const double g =
        9.780327 * (1 + 5.3024e-3 * s2 - 5.8e-6 * sin_2 * sin_2) - (3.0877e-6 - 4.4e-9 * s2) * h + 7.2e-14 * h * h;
    const double dg = 9.780327 * (5.3024e-3 * sin_2 - 2 * 5.8e-6 * std::sin(4 * lat)) + 4.4e-9 * sin_2 * h;
    EXPECT_NEAR(e.gravity_mps2, g, 1e-14) << lat_deg;
    EXPECT_NEAR(e.dg_dlat, dg, 1e-16) << lat_deg;
  }
}

}  // namespace
}  // namespace sf::ins
