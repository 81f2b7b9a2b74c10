#pragma once
// The water's velocity over ground, learnt while GPS holds the filter's velocity:
// each speed-log reading then gives a sample c = v − C_nb w_b (the velocity over
// ground minus the velocity through the water). During an outage the estimate is
// frozen and the speed log, corrected by it, aids the dead reckoning
// (docs/gps_ins_ekf.md, "Speed through the water").

#include "ins_types.hpp"
#include "sf/time.hpp"

namespace sf::ins {

class WaterCurrentTracker {
 public:
  /// `time_constant_s`: how long the mean remembers (a current changes over minutes);
  /// `drift_mps_per_sqrt_s`: how fast it may change once no sample comes (random walk).
  WaterCurrentTracker(double time_constant_s, double drift_mps_per_sqrt_s)
      : time_constant_s_(time_constant_s), drift_var_per_s_(drift_mps_per_sqrt_s * drift_mps_per_sqrt_s) {}

  /// A sample of the current (NED, m/s; only north and east are used).
  void add(TimeNs t_ns, const Vector3& sample_ned);
  /// Enough samples for a mean worth using.
  bool known() const { return samples_ >= kMinSamples; }
  /// The horizontal current, NED (down 0).
  Vector3 mean() const { return {mean_.x(), mean_.y(), 0.0}; }
  /// The variance of each horizontal component of the mean at t: the samples'
  /// scatter through the exponential mean's weight, plus the drift since the last.
  double variance(TimeNs t_ns) const;

  static constexpr int kMinSamples = 10;

 private:
  double time_constant_s_, drift_var_per_s_;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  double scatter_ = 0;  ///< exponentially weighted variance of one sample (per component)
  double weight_ = 1;   ///< the last sample's weight in the mean
  int samples_ = 0;
  TimeNs last_ns_ = 0;
};

}  // namespace sf::ins
