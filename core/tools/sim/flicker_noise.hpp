#pragma once
// Bias instability (flicker, 1/f noise) for the simulated IMU: the sum of
// first-order Gauss–Markov processes whose correlation times are spaced three
// to a decade from 0.01 s to 1e5 s. Each has the variance B² ln 10 / (π m), m
// = 3 a decade: a Gauss–Markov process of variance q and correlation time τ
// has the Allan variance q g(T/τ), with g(x) = (4e^−x − e^−2x + 2x − 3)/x², and
// ∫ g d(ln x) = 2 ln 2, so the sum's Allan variance is q m (2 ln 2)/ln 10 =
// (2 ln 2/π) B²: flicker's, flat at 0.664 B (within 0.5 % from 1 s to 1000 s,
// 3 % at 0.3 s and 3000 s; tests/core/allan_test.cpp).

#include <array>
#include <random>

#include <Eigen/Core>

namespace sf::sim {

class FlickerNoise {
 public:
  static constexpr int kProcesses = 6 * 3 + 1;  ///< 1e-2 s … 1e5 s, three a decade

  /// B: the bias instability (the rate's unit); the processes start stationary.
  FlickerNoise(double bias_instability, std::mt19937_64& rng);

  /// The noise after dt more seconds, per axis.
  Eigen::Vector3d step(double dt_s, std::mt19937_64& rng);

 private:
  std::array<double, kProcesses> tau_s_{};
  double sigma_ = 0;  ///< of each process
  Eigen::Matrix<double, kProcesses, 3> state_;
  double cached_dt_s_ = -1;
  std::array<double, kProcesses> phi_{}, drive_{};  ///< e^(−dt/τ) and σ √(1 − φ²), for cached_dt_s_
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace sf::sim
