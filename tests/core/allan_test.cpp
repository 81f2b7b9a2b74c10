// The Allan deviation and the noise-term fit behind `seafuse calibrate imu`,
// against a static recording of the simulator's IMU error model, whose terms are
// known: white noise (angle / velocity random walk) and bias random walk.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "calibrate/allan_deviation.hpp"
#include "calibrate/imu_calibration.hpp"
#include "calibrate/noise_fit.hpp"
#include "sim/imu_error_model.hpp"

namespace sf::calibrate {
namespace {

TEST(AllanDeviation, WhiteNoiseFallsAsOneOverRootTau) {
  // Given white noise of σ 0.1 per sample at 100 Hz (N = 0.1 √0.01 = 0.01 /√Hz),
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.1);
  std::vector<double> r(200000);
  for (double& v : r) v = g(rng);
  const auto curve = overlapping_allan_deviation(r, 0.01);
  // then σ(τ) = N / √τ at every τ, within the estimate's own σ (1/√(2 clusters))
  // three times over.
  ASSERT_GT(curve.size(), 30u);
  EXPECT_DOUBLE_EQ(curve.front().tau_s, 0.01);
  EXPECT_LE(curve.back().tau_s, 200000 * 0.01 / 9);
  for (const AllanPoint& p : curve) {
    const double expected = 0.01 / std::sqrt(p.tau_s);
    EXPECT_NEAR(p.deviation / expected, 1.0, 3.0 / std::sqrt(2.0 * p.clusters)) << "τ " << p.tau_s;
  }
}

TEST(AllanDeviation, ARampGivesItsSlopeOverRootTwo) {
  // A rate ramp R t has σ(τ) = R τ / √2 exactly, whatever τ.
  std::vector<double> r(10000);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = 1e-3 * static_cast<double>(i) * 0.01;
  for (const AllanPoint& p : overlapping_allan_deviation(r, 0.01))
    EXPECT_NEAR(p.deviation, 1e-3 * p.tau_s / std::sqrt(2.0), 1e-9 * p.tau_s) << "τ " << p.tau_s;
}

// Three hours at rest at 100 Hz, as the issue asks for: the GX2-class defaults
// of the simulator (gyro 1e-3 rad/s/√Hz and 1e-5 rad/s²/√Hz, accelerometer
// 4e-3 m/s²/√Hz and 1e-4 m/s³/√Hz).
//
// The white term rests on the short τ, about a million clusters at τ = dt: it
// comes back to 0.1 % (1 % asserted). The random walk rests on the τ beyond
// the crossover τ_c = √3 N / K (173 s for this gyro, 69 s for the
// accelerometer), of which 3 hours hold T / τ_c ≈ 60 and 160 independent
// pieces. Over twelve seeds the fit's K scattered by 17 % (gyro) and 9 %
// (accelerometer) about 0.95 of the truth (docs/imu-calibration.md); one
// recording is held to three times that scatter. The 10 % on K needs
// about (17/10)² × 3 h ≈ 9 h for this gyro: 3 hours cannot give it.
TEST(NoiseFit, AThreeHourStaticRecordingGivesBackTheSimulatorsTerms) {
  sim::ImuErrorConfig config;
  sim::ImuErrors imu(config, 20261223);
  const double dt = 0.01;
  const std::size_t n = 3 * 3600 * 100;
  std::vector<double> gyro(n), accel(n);
  const Eigen::Vector3d omega(5e-5, 0.0, -5e-5), f(0.0, 0.0, -9.806);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d w, a;
    imu.measure(omega, f, dt, w, a);
    gyro[i] = w.x();
    accel[i] = a.x();
  }
  const NoiseTerms g = fit_noise_terms(overlapping_allan_deviation(gyro, dt));
  const NoiseTerms a = fit_noise_terms(overlapping_allan_deviation(accel, dt));
  std::printf("gyro: N %.4g (true %.4g), K %.4g (true %.4g), B %.3g\n", g.white, config.gyro_noise_rps_rthz,
              g.random_walk, config.gyro_bias_walk_rps2_rthz, g.bias_instability);
  std::printf("accel: N %.4g (true %.4g), K %.4g (true %.4g), B %.3g\n", a.white, config.accel_noise_mps2_rthz,
              a.random_walk, config.accel_bias_walk_mps3_rthz, a.bias_instability);
  EXPECT_NEAR(g.white / config.gyro_noise_rps_rthz, 1.0, 0.01);
  EXPECT_NEAR(a.white / config.accel_noise_mps2_rthz, 1.0, 0.01);
  EXPECT_NEAR(g.random_walk / config.gyro_bias_walk_rps2_rthz, 1.0, 3 * 0.17);
  EXPECT_NEAR(a.random_walk / config.accel_bias_walk_mps3_rthz, 1.0, 3 * 0.09);
  // No flicker noise is simulated: the bias instability must come out nil
  // beside the white and random-walk terms' Allan floor (0.664 B under a tenth of it).
  const double gyro_floor = g.deviation(std::sqrt(3.0) * g.white / g.random_walk);
  EXPECT_LT(0.664 * g.bias_instability, 0.1 * gyro_floor);
}

// The simulator's flicker (sim/flicker_noise.hpp) alone: its Allan deviation
// is flat at √(2 ln 2 / π) B. Over 3 hours a point at τ has about T/τ
// independent clusters and a relative σ of about 1/√(T/τ) (1.7 % at 10 s,
// 5.5 % at 100 s): held to the deviation the sum of processes gives there
// (0.5 % off) plus three of those.
TEST(NoiseFit, TheSimulatedFlickerIsFlatAtTheBiasInstability) {
  sim::ImuErrorConfig config;
  config.gyro_noise_rps_rthz = config.gyro_bias_walk_rps2_rthz = 1e-12;  // flicker only
  config.gyro_bias_instability_rps = 2e-4;
  sim::ImuErrors imu(config, 7);
  const double dt = 0.01;
  const std::size_t n = 3 * 3600 * 100;
  std::vector<double> gyro(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d w, a;
    imu.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.806), dt, w, a);
    gyro[i] = w.x();
  }
  const double flat = std::sqrt(2 * std::log(2.0) / 3.141592653589793) * config.gyro_bias_instability_rps;
  for (const AllanPoint& p : overlapping_allan_deviation(gyro, dt)) {
    if (p.tau_s < 1 || p.tau_s > 100) continue;
    const double sigma = 1.0 / std::sqrt(3 * 3600 / p.tau_s);
    EXPECT_NEAR(p.deviation / flat, 1.0, 0.005 + 3 * sigma) << "τ = " << p.tau_s << " s";
  }
}

// A 3-hour static recording with every term the fit knows, flicker included
// at two to three times the white and random-walk terms' floor: N and B come
// back within the 10 % (over seeds 1–8: gyro B 0.93–0.99 of the truth,
// accelerometer 0.97–1.03). K is not held: once flicker lifts the floor, the
// random walk dominates only beyond τ_K = 3 (0.664 B)² / K² (2100 s for this
// gyro, 530 s for the accelerometer), of which 3 hours hold 5 and 20 pieces:
// over the same seeds K came back anywhere from 0 to 2.1 times the truth. The
// test above holds K where no flicker hides it.
TEST(NoiseFit, TheBiasInstabilityComesBackBesideTheOtherTerms) {
  sim::ImuErrorConfig config;
  config.gyro_bias_instability_rps = 4e-4;    // 83 °/h (the floor of N and K alone: 1.1e-4 rad/s)
  config.accel_bias_instability_mps2 = 2e-3;  // 0.2 mg (the floor: 6.8e-4 m/s²)
  sim::ImuErrors imu(config, 20261224);
  const double dt = 0.01;
  const std::size_t n = 3 * 3600 * 100;
  std::vector<double> gyro(n), accel(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d w, a;
    imu.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.806), dt, w, a);
    gyro[i] = w.x();
    accel[i] = a.x();
  }
  const NoiseTerms g = fit_noise_terms(overlapping_allan_deviation(gyro, dt));
  const NoiseTerms a = fit_noise_terms(overlapping_allan_deviation(accel, dt));
  std::printf("gyro: N %.4g (true %.4g), B %.4g (true %.4g), K %.4g (true %.4g)\n", g.white, config.gyro_noise_rps_rthz,
              g.bias_instability, config.gyro_bias_instability_rps, g.random_walk, config.gyro_bias_walk_rps2_rthz);
  std::printf("accel: N %.4g (true %.4g), B %.4g (true %.4g), K %.4g (true %.4g)\n", a.white,
              config.accel_noise_mps2_rthz, a.bias_instability, config.accel_bias_instability_mps2, a.random_walk,
              config.accel_bias_walk_mps3_rthz);
  EXPECT_NEAR(g.white / config.gyro_noise_rps_rthz, 1.0, 0.1);
  EXPECT_NEAR(a.white / config.accel_noise_mps2_rthz, 1.0, 0.1);
  EXPECT_NEAR(g.bias_instability / config.gyro_bias_instability_rps, 1.0, 0.1);
  EXPECT_NEAR(a.bias_instability / config.accel_bias_instability_mps2, 1.0, 0.1);
}

// An imu.csv of `rows` at 100 Hz, white noise of σ 0.01 on every axis, with
// the rows from `gap_at` on shifted by `gap_s`.
std::filesystem::path write_imu_csv(const std::string& name, int rows, int gap_at, double gap_s) {
  const auto file = std::filesystem::temp_directory_path() / name;
  std::ofstream out(file);
  out << "# a static recording\nt_s,ax,ay,az,gx,gy,gz\n";
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.01);
  for (int i = 0; i < rows; ++i) {
    const double t = 1.7e9 + 0.01 * i + (i >= gap_at ? gap_s : 0.0);
    out << std::to_string(t) << ',' << g(rng) << ',' << g(rng) << ',' << -9.8 + g(rng) << ',' << 2 * g(rng) << ','
        << g(rng) << ',' << g(rng) << '\n';
  }
  return file;
}

TEST(ImuCalibration, ARecordingWithAGapIsRefusedAtTheLineAfterIt) {
  const auto file = write_imu_csv("seafuse_allan_gap.csv", 5000, 3000, 0.5);
  try {
    calibrate_imu_csv(file);
    FAIL() << "a gap of 0.5 s was accepted";
  } catch (const std::runtime_error& e) {
    // Data row 3000 (0-based) is line 3003: a comment and the header come first.
    EXPECT_NE(std::string(e.what()).find("seafuse_allan_gap.csv:3003: "), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(ImuCalibration, TheBlockGivesTheLargestAxisForTheFilter) {
  // Given white noise of σ 0.01 per sample at 100 Hz (N = 1e-3 /√Hz), the gyro's
  // x axis twice that,
  const auto file = write_imu_csv("seafuse_allan_block.csv", 60000, 60000, 0.0);
  const ImuCalibration c = calibrate_imu_csv(file);
  std::filesystem::remove(file);
  EXPECT_NEAR(c.rate_hz, 100.0, 1e-6);
  EXPECT_NEAR(c.gyro[0].terms.white, 2e-3, 2e-3 * 0.02);
  EXPECT_NEAR(c.gyro[1].terms.white, 1e-3, 1e-3 * 0.02);
  // then the block carries the x axis's figure, the largest.
  const std::string block = imu_noise_yaml(c);
  const auto at = block.find("gyro_noise_rps_rthz: ");
  ASSERT_NE(at, std::string::npos) << block;
  EXPECT_NEAR(std::stod(block.substr(at + 21)), c.gyro[0].terms.white, 1e-3 * c.gyro[0].terms.white);
}

}  // namespace
}  // namespace sf::calibrate
