#include "sim/flicker_noise.hpp"

#include <cmath>

namespace sf::sim {

FlickerNoise::FlickerNoise(double bias_instability, std::mt19937_64& rng) {
  constexpr double kPerDecade = 3;
  sigma_ = bias_instability * std::sqrt(std::log(10.0) / (3.141592653589793 * kPerDecade));
  for (int i = 0; i < kProcesses; ++i) {
    tau_s_[static_cast<std::size_t>(i)] = 1e-2 * std::pow(10.0, i / kPerDecade);
    for (int axis = 0; axis < 3; ++axis) state_(i, axis) = sigma_ * gauss_(rng);
  }
}

Eigen::Vector3d FlickerNoise::step(double dt_s, std::mt19937_64& rng) {
  if (dt_s != cached_dt_s_) {
    for (std::size_t i = 0; i < tau_s_.size(); ++i) {
      phi_[i] = std::exp(-dt_s / tau_s_[i]);
      drive_[i] = sigma_ * std::sqrt(1.0 - phi_[i] * phi_[i]);
    }
    cached_dt_s_ = dt_s;
  }
  for (int i = 0; i < kProcesses; ++i)
    for (int axis = 0; axis < 3; ++axis)
      state_(i, axis) =
          phi_[static_cast<std::size_t>(i)] * state_(i, axis) + drive_[static_cast<std::size_t>(i)] * gauss_(rng);
  return state_.colwise().sum().transpose();
}

}  // namespace sf::sim
