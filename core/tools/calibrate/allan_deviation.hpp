#pragma once
// The overlapping Allan deviation of a rate signal (a gyro's rad/s, an
// accelerometer's m/s²) sampled at a fixed interval: how much the mean over τ
// differs from the next mean over τ, for τ from one sample to a ninth of the
// record (IEEE Std 952, annex C; docs/imu-calibration.md).

#include <cstddef>
#include <vector>

namespace sf::calibrate {

struct AllanPoint {
  double tau_s = 0;
  double deviation = 0;  ///< σ(τ), the rate's unit
  /// Independent cluster pairs the estimate rests on (N / m − 1 for m samples
  /// per cluster): the relative σ of σ(τ) is about 1 / √(2 clusters).
  double clusters = 0;
};

/// `rate`: samples at `dt_s` apart. Cluster sizes are spaced `per_decade` to a
/// decade (distinct integers only), from 1 sample to N / 9 (beyond that the
/// estimate rests on fewer than about 8 independent pairs).
std::vector<AllanPoint> overlapping_allan_deviation(const std::vector<double>& rate, double dt_s, int per_decade = 10);

}  // namespace sf::calibrate
