#pragma once
// The three noise terms of an inertial sensor, fitted to its Allan variance
// (docs/imu-calibration.md): white noise N (angle or velocity random walk),
// bias instability B (flicker) and rate random walk K, whose Allan variances add:
//   σ²(τ) = N² / τ + (2 ln 2 / π) B² + K² τ / 3.
// The fit is linear in (N², B², K²): weighted least squares over every τ, each
// point weighted by how many independent clusters it rests on, the terms kept
// non-negative.

#include <vector>

#include "calibrate/allan_deviation.hpp"

namespace sf::calibrate {

struct NoiseTerms {
  double white = 0;             ///< N: the rate's unit × √s (rad/s/√Hz, m/s²/√Hz)
  double bias_instability = 0;  ///< B: the rate's unit (rad/s, m/s²)
  double random_walk = 0;       ///< K: the rate's unit / √s (rad/s²/√Hz, m/s³/√Hz)

  /// The model's Allan deviation at τ.
  double deviation(double tau_s) const;
};

NoiseTerms fit_noise_terms(const std::vector<AllanPoint>& curve);

}  // namespace sf::calibrate
