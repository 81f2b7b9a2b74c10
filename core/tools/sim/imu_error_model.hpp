#pragma once
// The errors of a MicroStrain 3DM-GX2-class MEMS IMU, applied to ideal readings
// with the sensor model of docs/gps_ins_ekf.md, "IMU error model":
//   ω̃ = (I + K_g) ω + β_g + η_gv,  ã = (I + K_a) a + β_a + η_av,  β̇ = η_u,
// and optionally a bias instability (flicker) added to each.
// Defaults (documented here, from the GX2 data sheet's orders of magnitude):
// gyro angle random walk 3.5 °/√h (1.0e-3 rad/s/√Hz), turn-on bias σ 0.2 °/s,
// bias random walk 1e-5 rad/s²/√Hz, scale factor σ 0.5 %; accelerometer velocity
// random walk 0.4 mg/√Hz (4e-3 m/s²/√Hz), turn-on bias σ 0.05 m/s² (5 mg),
// bias random walk 1e-4 m/s³/√Hz, scale factor σ 0.2 %; magnetometer noise
// 2 mGauss per sample.

#include <optional>
#include <random>

#include "sim/flicker_noise.hpp"

#include <Eigen/Core>

namespace sf::sim {

struct ImuErrorConfig {
  double gyro_noise_rps_rthz = 1.0e-3;
  double gyro_bias_sigma_rps = 3.5e-3;
  double gyro_bias_walk_rps2_rthz = 1.0e-5;
  double gyro_scale_sigma = 0.005;
  double accel_noise_mps2_rthz = 4.0e-3;
  double accel_bias_sigma_mps2 = 0.05;
  double accel_bias_walk_mps3_rthz = 1.0e-4;
  double accel_scale_sigma = 0.002;
  double mag_noise_gauss = 0.002;
  /// Bias instability B (flicker noise, sim/flicker_noise.hpp); 0: none, and
  /// the readings are those of the model without it, bit for bit.
  double gyro_bias_instability_rps = 0;
  double accel_bias_instability_mps2 = 0;
};

class ImuErrors {
 public:
  ImuErrors(const ImuErrorConfig& config, std::uint64_t seed);

  /// Measured rate and specific force for ideal ones, over a sample interval dt.
  void measure(const Eigen::Vector3d& omega_true, const Eigen::Vector3d& f_true, double dt,
               Eigen::Vector3d& omega_measured, Eigen::Vector3d& f_measured);
  Eigen::Vector3d measure_field(const Eigen::Vector3d& field_true);

  /// Adds to the gyro bias (a fault injected by a scenario).
  void add_gyro_bias(const Eigen::Vector3d& delta) { bias_gyro_ += delta; }
  const Eigen::Vector3d& gyro_bias() const { return bias_gyro_; }
  const Eigen::Vector3d& accel_bias() const { return bias_accel_; }

 private:
  Eigen::Vector3d gauss3() { return {g_(rng_), g_(rng_), g_(rng_)}; }

  ImuErrorConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> g_{0.0, 1.0};
  Eigen::Vector3d bias_gyro_, bias_accel_, scale_gyro_, scale_accel_;
  std::optional<FlickerNoise> flicker_gyro_, flicker_accel_;
};

}  // namespace sf::sim
