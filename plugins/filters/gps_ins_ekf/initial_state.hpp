#pragma once
// The state and covariance the filter starts from once aligned: attitude from
// the levelling and the heading source, position (less the lever arm) and
// velocity from the GPS, every uncertainty from the configuration's initial σ.

#include "error_state_kf.hpp"
#include "gps_ins_config.hpp"
#include "recent_gps.hpp"

namespace sf::ins {

struct InitialAttitude {
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  double sigma_yaw_rad = 0;
  /// The mean specific force the levelling made horizontal-free (body frame),
  /// and how long it was averaged.
  Vector3 levelled_f_b_mps2 = Vector3::Zero();
  double levelling_s = 0;
  double speed_sigma_mps = 0;          ///< 1σ of the initial velocity's horizontal speed
  double horizontal_scatter_mps2 = 0;  ///< per-axis σ of the horizontal specific force while levelling
};

struct InitialState {
  NavState x;
  ErrorMatrix P;
};

/// `fix` may be up to a GPS period older than `now_ns`: it is carried forward
/// by `v_ned_mps`.
InitialState initial_state(const GpsInsConfig& config, const InitialAttitude& attitude, const RecentGps::Fix& fix,
                           const Vector3& lever_b_m, const Vector3& v_ned_mps, TimeNs now_ns);

}  // namespace sf::ins
