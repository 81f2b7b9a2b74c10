#pragma once
// The linear KF's optional heading part, for a vessel without a full INS: a
// two-state Kalman filter of heading ψ and the gyro's z bias b, propagated by the
// gyro's z rate (ψ̇ = ω_z − b: for a nearly level boat the body z rate is the
// heading rate; a 3° roll changes it by 0.14 %) and corrected by compass headings.
// Without a gyro, ψ is a random walk (process noise from the boat's turning) and
// the filter smooths the compass alone.

#include <cmath>
#include <cstdint>
#include <optional>

#include "kalman_filter.hpp"
#include "sf/filter_health.hpp"
#include "sf/time.hpp"

namespace sf {

struct HeadingFilterConfig {
  double gyro_noise_rps_rthz = 1.0e-3;
  double gyro_bias_walk_rps2_rthz = 1.0e-5;
  double initial_gyro_bias_sigma_rps = 0.01;
  /// Heading random walk when no gyro feeds the filter (turning of the boat).
  double yaw_rate_noise_rps_rthz = 0.1;
  double gate_heading = 0.9999;  ///< vessel file `gates: {heading: …}`; 0: no gate
};

class HeadingFilter {
 public:
  explicit HeadingFilter(HeadingFilterConfig config);

  /// A gyro z-rate sample (rad/s, body frame): propagates to t with it.
  void gyro(TimeNs t_ns, double omega_z_rps);
  /// A true heading (rad) with its σ; returns false when the gate rejects it.
  bool compass(TimeNs t_ns, double heading_rad, double sigma_rad);

  bool initialised() const { return started_; }
  /// Heading (rad, in (−π, π]) and its variance, predicted to t.
  std::pair<double, double> at(TimeNs t_ns) const;
  double gyro_bias_rps() const { return kf_.x()(1); }
  double gyro_bias_sigma_rps() const { return std::sqrt(kf_.P()(1, 1)); }
  std::uint64_t rejected() const { return rejected_; }
  const FilterHealthReport& health() const { return health_.report(); }

 private:
  void predict_to(TimeNs t_ns);

  HeadingFilterConfig config_;
  double gate_ = 0;
  KalmanFilter<2> kf_;
  bool started_ = false, have_gyro_ = false;
  TimeNs t_ns_ = 0;
  double last_rate_ = 0;
  std::uint64_t rejected_ = 0;
  AidingHealthTracker health_;
};

}  // namespace sf
