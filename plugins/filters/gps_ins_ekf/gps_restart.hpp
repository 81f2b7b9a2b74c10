#pragma once
// Restarting the position and velocity from GPS after the filter lost track
// (track_monitor.hpp says when): the state takes the GPS values, their
// covariance the measurement's with every correlation to the rest dropped, and
// the attitude and bias covariance grow so that what made the filter lose
// track can be estimated again.

#include <optional>

#include "error_state_kf.hpp"

namespace sf::ins {

struct GpsRestart {
  Vector3 antenna_llh = Vector3::Zero();  ///< the fix: φ, λ (rad), h (m)
  Matrix3 fix_cov_ned_m2 = Matrix3::Identity();
  Vector3 lever_b_m = Vector3::Zero();  ///< the antenna in the body frame
  double fix_age_s = 0;                 ///< carried forward by the velocity
  /// The GPS velocity of the same moment; without one the velocity keeps its
  /// value and takes `fallback_velocity_var` per axis.
  std::optional<Vector3> v_ned_mps;
  Matrix3 velocity_cov = Matrix3::Identity();
  double fallback_velocity_var = 1.0;
};

/// What the restart adds to the attitude and bias covariance: the alignment's
/// own uncertainty (about NED axes for the attitude).
struct RestartInflation {
  Matrix3 attitude_ned_rad2 = Matrix3::Zero();
  double gyro_bias_var = 0, accel_bias_var = 0;
};

void restart_from_gps(ErrorStateKf& kf, const GpsRestart& gps, const RestartInflation& inflation);

}  // namespace sf::ins
