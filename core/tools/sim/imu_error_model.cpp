#include "sim/imu_error_model.hpp"

#include <cmath>

namespace sf::sim {

ImuErrors::ImuErrors(const ImuErrorConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {
  bias_gyro_ = config_.gyro_bias_sigma_rps * gauss3();
  bias_accel_ = config_.accel_bias_sigma_mps2 * gauss3();
  scale_gyro_ = config_.gyro_scale_sigma * gauss3();
  scale_accel_ = config_.accel_scale_sigma * gauss3();
  if (config_.gyro_bias_instability_rps > 0) flicker_gyro_.emplace(config_.gyro_bias_instability_rps, rng_);
  if (config_.accel_bias_instability_mps2 > 0) flicker_accel_.emplace(config_.accel_bias_instability_mps2, rng_);
}

void ImuErrors::measure(const Eigen::Vector3d& omega, const Eigen::Vector3d& f, double dt,
                        Eigen::Vector3d& omega_measured, Eigen::Vector3d& f_measured) {
  // White noise of density σ sampled at 1/dt has per-sample σ/√dt; bias random
  // walks of density σ_u move by σ_u √dt per sample.
  omega_measured = (Eigen::Vector3d::Ones() + scale_gyro_).cwiseProduct(omega) + bias_gyro_ +
                   config_.gyro_noise_rps_rthz / std::sqrt(dt) * gauss3();
  f_measured = (Eigen::Vector3d::Ones() + scale_accel_).cwiseProduct(f) + bias_accel_ +
               config_.accel_noise_mps2_rthz / std::sqrt(dt) * gauss3();
  if (flicker_gyro_) omega_measured += flicker_gyro_->step(dt, rng_);
  if (flicker_accel_) f_measured += flicker_accel_->step(dt, rng_);
  bias_gyro_ += config_.gyro_bias_walk_rps2_rthz * std::sqrt(dt) * gauss3();
  bias_accel_ += config_.accel_bias_walk_mps3_rthz * std::sqrt(dt) * gauss3();
}

Eigen::Vector3d ImuErrors::measure_field(const Eigen::Vector3d& field) {
  return field + config_.mag_noise_gauss * gauss3();
}

}  // namespace sf::sim
