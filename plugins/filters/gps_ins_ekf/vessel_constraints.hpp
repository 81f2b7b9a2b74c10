#pragma once
// What a surface vessel is, as pseudo-measurements for the dead reckoning
// (docs/gps_ins_ekf.md, "Vessel constraints"): its height is the water's, less
// the heave; its vertical velocity averages zero over a wave period; and over
// ground it moves along its bow but for the water's current across the bow and
// its leeway.
//
// Two things are learnt while fixes hold the filter: the water's level (an
// exponential mean of the filter's height) and the current (north, east) from
// the velocity across the bow at each heading (a two-state Kalman filter: one
// heading sees one component, a turn the other). During an outage each
// pseudo-measurement then says: height = level, v_down = 0, and velocity across
// the bow = the current's share of it.

#include <optional>

#include "gps_ins_config.hpp"
#include "ins_types.hpp"
#include "sf/time.hpp"

namespace sf::ins {

class VesselConstraints {
 public:
  explicit VesselConstraints(const VesselConstraintsConfig& config) : config_(config) {}

  /// While fixes hold the state: learn the water's level and the current
  /// (at most at the constraints' rate). `height_var_m2`: the filter's own.
  void learn(TimeNs t_ns, const NavState& x, double height_var_m2);

  /// Whether the constraints are due at t: enabled, the rate's interval since
  /// the last, and (unless `always`) dead reckoning.
  bool due(TimeNs t_ns, bool dead_reckoning) const;

  /// The pseudo-measurements at x: height (once the level is known), vertical
  /// velocity, velocity across the bow. `dof` rows are used, from the top.
  struct PseudoMeasurement {
    Vector3 innovation = Vector3::Zero();
    Eigen::Matrix<double, 3, kErrorStates> H = Eigen::Matrix<double, 3, kErrorStates>::Zero();
    Matrix3 R = Matrix3::Identity();
    int dof = 0;
  };
  PseudoMeasurement measure(TimeNs t_ns, const NavState& x);

  std::optional<double> water_level_m() const { return level_m_; }
  Eigen::Vector2d current_ne_mps() const { return current_; }
  /// The current's covariance (north, east), m²/s².
  const Eigen::Matrix2d& current_covariance() const { return current_cov_; }

 private:
  void learn_current(double dt_s, const NavState& x);

  VesselConstraintsConfig config_;
  std::optional<double> level_m_;
  double level_var_m2_ = 0;
  TimeNs last_learnt_ns_ = 0;
  TimeNs last_applied_ns_ = 0;
  int applied_since_learnt_ = 0;  ///< updates since the level and current were last learnt
  Eigen::Vector2d current_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d current_cov_ = Eigen::Matrix2d::Zero();
  bool current_started_ = false;
};

}  // namespace sf::ins
