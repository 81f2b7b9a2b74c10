#include "water_current.hpp"

#include <algorithm>

namespace sf::ins {

void WaterCurrentTracker::add(TimeNs t_ns, const Vector3& sample_ned) {
  const Eigen::Vector2d s = sample_ned.head<2>();
  ++samples_;
  // A running mean over the first samples, then exponential over the time constant.
  const double dt = samples_ > 1 ? ns_to_seconds(t_ns - last_ns_) : 0.0;
  weight_ = std::max(1.0 / samples_, std::min(1.0, dt / time_constant_s_));
  const Eigen::Vector2d d = s - mean_;
  mean_ += weight_ * d;
  // The weighted variance of one sample, per component (half the vector's).
  scatter_ = (1.0 - weight_) * (scatter_ + weight_ * 0.5 * d.squaredNorm());
  last_ns_ = t_ns;
}

double WaterCurrentTracker::variance(TimeNs t_ns) const {
  // An exponential mean of weight w over samples of variance σ² has variance
  // σ² w / (2 − w) (for the running mean's 1/n this is a little below σ²/n).
  const double of_mean = scatter_ * weight_ / (2.0 - weight_);
  return of_mean + drift_var_per_s_ * std::max(0.0, ns_to_seconds(t_ns - last_ns_));
}

}  // namespace sf::ins
