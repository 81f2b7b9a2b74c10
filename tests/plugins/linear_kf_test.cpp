// The linear KF: its algebra, its model, and its accuracy on simulated truth.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "evaluation/truth_trajectory.hpp"
#include "heading_filter.hpp"
#include "linear_kf.hpp"
#include "nmea_gps_parser.hpp"
#include "recording_context.hpp"
#include "sf/geodesy.hpp"
#include "sim/survey_scenario.hpp"
#include "sim/survey_simulator.hpp"
#include "temp_dir.hpp"

namespace sf {
namespace {

TEST(KalmanFilter, JosephFormEqualsTheTextbookUpdate) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  Eigen::Matrix<double, 4, 4> A;
  for (int i = 0; i < 16; ++i) A(i / 4, i % 4) = g(rng);
  const Eigen::Matrix4d P = A * A.transpose() + Eigen::Matrix4d::Identity();
  Eigen::Matrix<double, 2, 4> H;
  for (int i = 0; i < 8; ++i) H(i / 4, i % 4) = g(rng);
  const Eigen::Matrix2d R = Eigen::Vector2d(0.5, 2.0).asDiagonal();
  const Eigen::Vector4d x(1, 2, 3, 4);
  const Eigen::Vector2d z(0.3, -0.7);

  KalmanFilter<4> kf(x, P);
  const auto in = kf.innovation<2>(z, H, R);
  kf.update<2>(in, H, R);

  const Eigen::Matrix2d S = H * P * H.transpose() + R;
  const Eigen::Matrix<double, 4, 2> K = P * H.transpose() * S.inverse();
  EXPECT_NEAR((kf.x() - (x + K * (z - H * x))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((kf.P() - (Eigen::Matrix4d::Identity() - K * H) * P).norm(), 0.0, 1e-12);
  EXPECT_NEAR(in.nis, (z - H * x).dot(S.inverse() * (z - H * x)), 1e-12);
}

TEST(ConstantVelocity, ProcessNoiseIsTheIntegralOfThePropagatedWhiteAcceleration) {
  // Q(dt) = ∫₀^dt Φ(τ) G q Gᵀ Φ(τ)ᵀ dτ with G = [0; I]: midpoint rule, 20000 steps.
  const double dt = 1.7, qh = 0.04, qv = 0.0009;
  Eigen::Matrix<double, 6, 3> G = Eigen::Matrix<double, 6, 3>::Zero();
  G.bottomRows<3>().setIdentity();
  const Eigen::Matrix3d q = Eigen::Vector3d(qh, qh, qv).asDiagonal();
  cv::Matrix6 numeric = cv::Matrix6::Zero();
  const int steps = 20000;
  for (int i = 0; i < steps; ++i) {
    const cv::Matrix6 Phi = cv::transition((i + 0.5) * dt / steps);
    numeric += Phi * G * q * G.transpose() * Phi.transpose() * (dt / steps);
  }
  EXPECT_NEAR((numeric - cv::process_noise(dt, qh, qv)).norm(), 0.0, 1e-8);
}

LinearKf::Outcome fix_at(LinearKf& kf, TimeNs t, const LocalTangentPlane& plane, const Eigen::Vector3d& ned,
                         double sigma) {
  const Eigen::Vector3d lla = plane.lla_deg_from_ned(ned);
  return kf.update_position(t, lla, Eigen::Matrix3d::Identity() * sigma * sigma, Eigen::Vector3d::Zero());
}

TEST(LinearKf, PredictionCarriesVelocityAndGrowsCovariance) {
  const LocalTangentPlane plane(46.49, 6.62, 420.0);
  LinearKfConfig config;
  config.origin_lla_deg = Eigen::Vector3d(46.49, 6.62, 420.0);
  LinearKf kf(config);
  // A boat going north at 2 m/s, fixes every 0.2 s, no noise.
  for (int i = 0; i <= 200; ++i) fix_at(kf, i * 200'000'000LL, plane, {0.4 * i, 0, 0}, 1.0);
  const auto now = kf.state();
  const auto later = kf.state_at(200 * 200'000'000LL + 10 * kNsPerSecond);
  ASSERT_TRUE(now && later);
  EXPECT_NEAR(now->v_ned_mps.x(), 2.0, 0.05);
  const Eigen::Vector3d moved = plane.ned_from_lla_deg(later->lat_deg, later->lon_deg, later->height_m) -
                                plane.ned_from_lla_deg(now->lat_deg, now->lon_deg, now->height_m);
  EXPECT_NEAR(moved.x(), 20.0, 0.5);
  EXPECT_GT(later->cov(0, 0), now->cov(0, 0));
  EXPECT_TRUE(later->has(kDeadReckoning));  // 10 s without a fix > dead_reckoning_after_s
  EXPECT_FALSE(now->has(kDeadReckoning));
}

TEST(LinearKf, AHundredMetreJumpIsRejectedThenAccepted) {
  const LocalTangentPlane plane(46.49, 6.62, 420.0);
  LinearKfConfig config;
  config.origin_lla_deg = Eigen::Vector3d(46.49, 6.62, 420.0);
  config.gps_reset_after_s = 0.8;  // four fix intervals
  LinearKf kf(config);
  TimeNs t = 0;
  for (int i = 0; i < 50; ++i, t += 200'000'000) fix_at(kf, t, plane, {0, 0, 0}, 2.5);
  // Given a settled filter, when the GPS jumps 100 m east, then the jumped fixes
  // are rejected for gps_reset_after_s (four of them) and the fifth, 0.8 s after the
  // first, restarts the position from the fix.
  for (int i = 0; i < 4; ++i, t += 200'000'000)
    EXPECT_EQ(fix_at(kf, t, plane, {0, 100, 0}, 2.5), LinearKf::Outcome::rejected);
  EXPECT_EQ(fix_at(kf, t, plane, {0, 100, 0}, 2.5), LinearKf::Outcome::reset);
  const auto s = kf.state();
  EXPECT_NEAR(plane.ned_from_lla_deg(s->lat_deg, s->lon_deg, s->height_m).y(), 100.0, 1e-6);
  EXPECT_EQ(kf.rejected(), 5u);
  EXPECT_EQ(kf.resets(), 1u);
}

TEST(LinearKf, FusedErrorIsBelowRawGpsErrorOnASimulatedSurvey) {
  test::TempDir dir;
  sim::SurveyConfig survey;
  survey.scenario.seed = 21;
  survey.scenario.start_ns = *utc_to_ns(2026, 6, 15, 9, 0, 0);
  survey.write_dataset = false;
  const auto files = sim::write_survey(survey, dir.path());
  const TimeNs start_ns = survey.scenario.start_ns;
  TruthTrajectory truth = TruthTrajectory::open(files.truth);

  std::ifstream in(files.gps, std::ios::binary);
  const std::string nmea((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  NmeaGpsParser parser{NmeaGpsConfig{}};
  test::RecordingContext ctx;
  parser.feed(test::bytes_of(nmea), 0, ctx);
  ASSERT_EQ(ctx.error_count(), 0);

  LinearKf kf(LinearKfConfig{});
  double raw_sq = 0, fused_sq = 0, reported_sq = 0;
  int n = 0, inside_95 = 0;
  for (const Measurement& m : ctx.measurements) {
    if (const auto* v = m.get_if<GnssVelocity>()) {
      kf.update_velocity(m.header.t_valid_ns, v->v_ned_mps, v->cov_ned_m2ps2, false);
      continue;
    }
    const auto& fix = std::get<GnssFix>(m.data);
    kf.update_position(m.header.t_valid_ns, {fix.lat_deg, fix.lon_deg, fix.height_m}, fix.cov_ned_m2,
                       survey.scenario.gps.lever_arm_b_m);
    const auto pose = truth.at(m.header.t_valid_ns);
    const auto s = kf.state();
    if (!pose || !s || m.header.t_valid_ns < start_ns + 30 * kNsPerSecond) continue;  // settled
    const Eigen::Vector3d raw = truth.plane().ned_from_lla_deg(fix.lat_deg, fix.lon_deg, fix.height_m);
    const Eigen::Vector3d fused = truth.plane().ned_from_lla_deg(s->lat_deg, s->lon_deg, s->height_m);
    // The antenna sits 1.2 m above the reference point: on a rolling boat that is a
    // horizontal offset of up to 1.2 sin 3° ≈ 6 cm, negligible here.
    const double raw_err = (raw - pose->p_ned_m).head<2>().norm();
    const double fused_err = (fused - pose->p_ned_m).head<2>().norm();
    raw_sq += raw_err * raw_err;
    fused_sq += fused_err * fused_err;
    reported_sq += s->cov(0, 0) + s->cov(1, 1);
    inside_95 += fused_err <= horizontal_95_m(s->cov.topLeftCorner<2, 2>());
    ++n;
  }
  ASSERT_GT(n, 2500);
  const double raw_rms = std::sqrt(raw_sq / n), fused_rms = std::sqrt(fused_sq / n);
  const double reported_rms = std::sqrt(reported_sq / n);
  std::printf(
      "linear KF on %d fixes: raw GPS horizontal RMS %.2f m, fused %.2f m (filter's own "
      "estimate %.2f m), %.1f %% inside the 95 %% circle\n",
      n, raw_rms, fused_rms, reported_rms, 100.0 * inside_95 / n);
  EXPECT_LT(fused_rms, raw_rms);
  // A consistent filter's error RMS matches its own covariance; the CV model is
  // only approximate in the turns, so allow a factor of 2 either way.
  EXPECT_GT(fused_rms, 0.5 * reported_rms);
  EXPECT_LT(fused_rms, 2.0 * reported_rms);
  // Never overconfident: at least 90 % of errors inside the stated 95 % circle.
  EXPECT_GE(static_cast<double>(inside_95) / n, 0.90);
}

// Feeds the heading part from an in-process simulated survey and scores it.
class HeadingScorer : public sim::ScenarioSink {
 public:
  HeadingScorer(const sim::ScenarioConfig& c, HeadingFilter& f, bool use_gyro) : c_(c), f_(f), use_gyro_(use_gyro) {}
  void truth(const sim::TrueState& s) override { truth_yaw_ = s.rpy_rad.z(); }
  void imu(const sim::ImuReading& r) override {
    if (!use_gyro_) return;
    f_.gyro(seconds_to_ns(r.t_s), r.omega_b_rps.z());
    if (r.t_s < 60 || !f_.initialised()) return;
    const auto [psi, var] = f_.at(seconds_to_ns(r.t_s));
    score(psi, var);
  }
  void compass(const sim::CompassReading& r) override {
    const double magnetic = r.sensor_heading_deg + sim::compass_deviation_deg(c_.compass, r.sensor_heading_deg);
    f_.compass(seconds_to_ns(r.t_s), deg_to_rad(magnetic + c_.compass.declination_deg),
               deg_to_rad(std::hypot(c_.compass.sigma_deg, 0.1)));
    if (use_gyro_ || r.t_s < 60) return;
    const auto [psi, var] = f_.at(seconds_to_ns(r.t_s));
    score(psi, var);
  }
  double rms_deg() const { return rad_to_deg(std::sqrt(sum_sq_ / n_)); }
  double inside_3_sigma() const { return static_cast<double>(inside_) / n_; }

 private:
  void score(double psi, double var) {
    const double e = std::remainder(psi - truth_yaw_, 2 * kPi);
    sum_sq_ += e * e;
    inside_ += std::abs(e) <= 3 * std::sqrt(var);
    ++n_;
  }
  const sim::ScenarioConfig& c_;
  HeadingFilter& f_;
  bool use_gyro_;
  double truth_yaw_ = 0, sum_sq_ = 0;
  long n_ = 0, inside_ = 0;
};

TEST(HeadingFilter, GyroAndCompassGiveABetterHeadingThanTheCompassAlone) {
  // Given a simulated survey with a 0.5° compass and a gyro with a turn-on bias,
  sim::ScenarioConfig c;
  c.seed = 5;
  c.path.duration_s = 300;
  HeadingFilter fused(HeadingFilterConfig{}), compass_only(HeadingFilterConfig{});
  HeadingScorer with_gyro(c, fused, true), without(c, compass_only, false);
  sim::run_scenario(c, with_gyro);
  sim::run_scenario(c, without);
  const double true_bias = sim::ImuErrors(c.imu, c.seed * 7919 + 1).gyro_bias().z();
  std::printf(
      "heading part: with gyro %.2f° RMS (bias %.5f rad/s, true %.5f + Earth rate), compass "
      "alone %.2f° RMS\n",
      with_gyro.rms_deg(), fused.gyro_bias_rps(), true_bias, without.rms_deg());
  // then the gyro-aided heading beats the compass's own noise, its bias estimate
  // is the gyro's turn-on bias plus the vertical Earth rate (−ω_e sin φ in FRD),
  // and its stated variance covers its error.
  EXPECT_LT(with_gyro.rms_deg(), c.compass.sigma_deg);
  // The true bias walks away from its turn-on value by σ_gu √T (≈ 1.7e-4 rad/s in
  // 300 s): allow 3σ of that and of the filter's own uncertainty.
  const double earth_z = -wgs84::kEarthRate_rps * std::sin(deg_to_rad(c.origin_lat_deg));
  const double walk = c.imu.gyro_bias_walk_rps2_rthz * std::sqrt(c.path.duration_s);
  EXPECT_NEAR(fused.gyro_bias_rps(), true_bias + earth_z, 3 * std::hypot(walk, fused.gyro_bias_sigma_rps()));
  EXPECT_GT(with_gyro.inside_3_sigma(), 0.97);
  // Alone, the compass is smoothed but lags in the turns: still within 2°.
  EXPECT_LT(without.rms_deg(), 2.0);
}

}  // namespace
}  // namespace sf
