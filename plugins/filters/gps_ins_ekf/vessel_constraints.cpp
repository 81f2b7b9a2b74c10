#include "vessel_constraints.hpp"

#include <cmath>

#include "measurement_models.hpp"

namespace sf::ins {

namespace {

TimeNs period_ns(const VesselConstraintsConfig& c) { return static_cast<TimeNs>(1e9 / c.rate_hz); }

// The body's starboard axis in NED, horizontal part: what the velocity across
// the bow sees of a horizontal current.
Eigen::Vector2d starboard_ne(const NavState& x) { return x.C_nb().col(1).head<2>(); }

// The variance the n-th pseudo-measurement since the level was learnt is
// fused with, when each carries white noise w and all share the
// learnt value's error b: n of them know the state to w/n + b, never better
// than b however many come, and fusing the n-th with this variance takes the
// information from n − 1 such measurements, (n − 1)/(w + (n − 1) b), to
// n/(w + n b). Fused as independent samples of w + b, an outage's sixty
// updates would claim the height to √((w + b)/60), a fifth of what the level
// is known to.
double shared_error_variance(double white, double shared, int n) {
  return (white + n * shared) * (white + (n - 1) * shared) / white;
}

}  // namespace

void VesselConstraints::learn(TimeNs t_ns, const NavState& x, double height_var_m2) {
  if (!config_.enabled) return;
  if (last_learnt_ns_ != 0 && t_ns - last_learnt_ns_ < period_ns(config_)) return;
  const double dt = last_learnt_ns_ != 0 ? ns_to_seconds(t_ns - last_learnt_ns_) : 1.0 / config_.rate_hz;
  last_learnt_ns_ = t_ns;
  applied_since_learnt_ = 0;
  const double h = x.p_llh.z();
  if (!level_m_) {
    level_m_ = h;
    level_var_m2_ = height_var_m2;
  } else {
    const double a = 1.0 - std::exp(-dt / config_.water_level_time_constant_s);
    *level_m_ += a * (h - *level_m_);
    // The filter's height errors are correlated over many seconds, so their
    // mean is taken to be as uncertain as they are, not √n less.
    level_var_m2_ = (1.0 - a) * level_var_m2_ + a * height_var_m2;
  }
  learn_current(dt, x);
}

void VesselConstraints::learn_current(double dt_s, const NavState& x) {
  if (!current_started_) {
    current_cov_ = Eigen::Matrix2d::Identity() * config_.sigma_current_mps * config_.sigma_current_mps;
    current_started_ = true;
  } else {
    current_cov_.diagonal().array() +=
        config_.current_drift_mps_per_sqrt_s * config_.current_drift_mps_per_sqrt_s * dt_s;
  }
  // The velocity across the bow, (C_bn v)_y, is the current's share of it plus
  // leeway: z = sᵀ c + w, s the starboard axis.
  const Eigen::Vector2d s = starboard_ne(x);
  const double z = x.C_nb().col(1).dot(x.v_ned_mps);
  const Eigen::Vector2d Ps = current_cov_ * s;
  const double S = s.dot(Ps) + config_.sigma_leeway_mps * config_.sigma_leeway_mps;
  const Eigen::Vector2d K = Ps / S;
  current_ += K * (z - s.dot(current_));
  current_cov_ -= K * Ps.transpose();
  current_cov_ = 0.5 * (current_cov_ + current_cov_.transpose()).eval();
}

bool VesselConstraints::due(TimeNs t_ns, bool dead_reckoning) const {
  if (!config_.enabled || !(config_.always || dead_reckoning)) return false;
  return last_applied_ns_ == 0 || t_ns - last_applied_ns_ >= period_ns(config_);
}

VesselConstraints::PseudoMeasurement VesselConstraints::measure(TimeNs t_ns, const NavState& x) {
  last_applied_ns_ = t_ns;
  const Vector3 current(current_.x(), current_.y(), 0.0);
  const Linearised<3> m = surface_motion(x, current);
  const double since_learnt_s = last_learnt_ns_ != 0 ? ns_to_seconds(t_ns - last_learnt_ns_) : 0.0;
  const Eigen::Vector2d s = starboard_ne(x);
  const double current_var = current_started_
                                 ? s.dot(current_cov_ * s) + config_.current_drift_mps_per_sqrt_s *
                                                                 config_.current_drift_mps_per_sqrt_s * since_learnt_s
                                 : config_.sigma_current_mps * config_.sigma_current_mps;
  const Vector3 target(level_m_.value_or(0.0), 0.0, 0.0);
  // The level's error is shared by the outage's height updates (docs/gps_ins_ekf.md,
  // "Vessel constraints"). The current's is too, but its learnt variance is
  // conservative enough that treating it so only lengthened the drift (4.4 m
  // against 2.7 m on the independent 90 s outage) with nothing gained in
  // consistency: its row keeps w + b.
  const int n = ++applied_since_learnt_;
  const Vector3 variance(shared_error_variance(config_.sigma_heave_m * config_.sigma_heave_m, level_var_m2_, n),
                         config_.sigma_heave_rate_mps * config_.sigma_heave_rate_mps,
                         config_.sigma_leeway_mps * config_.sigma_leeway_mps + current_var);
  // Without a level yet (no fix since the alignment), the height row is left out.
  const int first = level_m_ ? 0 : 1;
  PseudoMeasurement p;
  p.dof = 3 - first;
  for (int row = first; row < 3; ++row) {
    p.innovation(row - first) = target(row) - m.predicted(row);
    p.H.row(row - first) = m.H.row(row);
    p.R(row - first, row - first) = variance(row);
  }
  return p;
}

}  // namespace sf::ins
