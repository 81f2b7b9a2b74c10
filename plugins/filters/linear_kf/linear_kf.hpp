#pragma once
// The linear Kalman filter of docs/gps_ins_ekf.md, "The linear Kalman filter", applied
// to GPS: a constant-velocity model in a local NED tangent plane (origin from the
// vessel file or the first fix), position updates from fixes, optional horizontal
// velocity updates from RMC/VTG, and a chi-square innovation gate. No I/O.

#include <cstdint>
#include <optional>

#include "constant_velocity_model.hpp"
#include "kalman_filter.hpp"
#include "sf/filter_health.hpp"
#include "sf/fused_state.hpp"
#include "sf/geodesy.hpp"

namespace sf {

struct LinearKfConfig {
  /// Spectral density of the white horizontal acceleration, m/s²/√Hz (q = value²).
  double accel_noise_mps2 = 0.1;
  /// The same for vertical motion: a boat stays at the water line.
  double vertical_accel_noise_mps2 = 0.02;
  double initial_velocity_sigma_mps = 2.0;
  /// Tangent-plane origin (lat °, lon °, h m); the first fix when absent.
  std::optional<Eigen::Vector3d> origin_lla_deg;
  /// Innovation gate probabilities (vessel file `gates:`, as the GPS/INS EKF's); 0
  /// turns a gate off.
  double gate_gps_position = 0.9999;
  double gate_gps_velocity = 0.9999;
  /// After this long with every fix rejected the filter restarts from a fix, so a
  /// wrong gate can never lock it out for good (the GPS/INS EKF's rule and key too).
  double gps_reset_after_s = 10.0;
  bool use_velocity = true;
  /// With no position update for this long, states carry kDeadReckoning.
  double dead_reckoning_after_s = 5.0;
};

class LinearKf {
 public:
  enum class Outcome { initialised, accepted, rejected, reset, ignored };

  explicit LinearKf(LinearKfConfig config);

  /// A fix of the antenna at `lla_deg` (lat °, lon °, h m) with NED covariance; the
  /// lever arm's vertical part is removed (its horizontal part needs a heading this
  /// filter does not estimate).
  Outcome update_position(TimeNs t_ns, const Eigen::Vector3d& lla_deg, const Eigen::Matrix3d& cov_ned_m2,
                          const Eigen::Vector3d& lever_arm_b_m);
  /// A horizontal (or full, with `has_vertical`) NED velocity.
  Outcome update_velocity(TimeNs t_ns, const Eigen::Vector3d& v_ned_mps, const Eigen::Matrix3d& cov_ned_m2ps2,
                          bool has_vertical);

  bool initialised() const { return plane_.has_value() && started_; }
  /// The state at the last update; nullopt before the first fix.
  std::optional<FusedState> state() const { return state_at(t_ns_); }
  /// The state predicted to t_ns (≥ the last update) without changing the filter.
  std::optional<FusedState> state_at(TimeNs t_ns) const;

  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t resets() const { return resets_; }
  /// The last normalised innovation squared, for diagnostics and tests.
  double last_nis() const { return last_nis_; }
  const FilterHealthReport& health() const { return health_.report(); }

 private:
  void predict_to(TimeNs t_ns);
  FusedState to_state(TimeNs t_ns, const cv::Vector6& x, const cv::Matrix6& P) const;
  double q_h() const { return config_.accel_noise_mps2 * config_.accel_noise_mps2; }
  double q_v() const { return config_.vertical_accel_noise_mps2 * config_.vertical_accel_noise_mps2; }

  LinearKfConfig config_;
  double gate_position_ = 0, gate_velocity_ = 0, gate_velocity_3d_ = 0;
  std::optional<LocalTangentPlane> plane_;
  KalmanFilter<6> kf_;
  bool started_ = false;
  TimeNs t_ns_ = 0;
  TimeNs last_position_ns_ = 0;
  std::optional<TimeNs> rejecting_since_ns_;
  std::uint64_t rejected_ = 0, resets_ = 0;
  AidingHealthTracker health_;
  double last_nis_ = 0;
};

}  // namespace sf
