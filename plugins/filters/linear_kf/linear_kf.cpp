#include "linear_kf.hpp"

#include <cmath>

#include "sf/chi_square.hpp"

namespace sf {

LinearKf::LinearKf(LinearKfConfig config) : config_(config) {
  if (config_.gate_gps_position > 0) gate_position_ = chi_square_quantile(config_.gate_gps_position, 3);
  if (config_.gate_gps_velocity > 0) {
    gate_velocity_ = chi_square_quantile(config_.gate_gps_velocity, 2);
    gate_velocity_3d_ = chi_square_quantile(config_.gate_gps_velocity, 3);
  }
  if (config_.origin_lla_deg) {
    const auto& o = *config_.origin_lla_deg;
    plane_.emplace(o.x(), o.y(), o.z());
  }
}

void LinearKf::predict_to(TimeNs t_ns) {
  if (t_ns <= t_ns_) return;  // equal times: nothing to do; earlier: the queue forbids it
  const double dt = ns_to_seconds(t_ns - t_ns_);
  kf_.predict(cv::transition(dt), cv::process_noise(dt, q_h(), q_v()));
  t_ns_ = t_ns;
}

LinearKf::Outcome LinearKf::update_position(TimeNs t_ns, const Eigen::Vector3d& lla_deg,
                                            const Eigen::Matrix3d& cov_ned_m2, const Eigen::Vector3d& lever_arm_b_m) {
  if (!plane_) plane_.emplace(lla_deg.x(), lla_deg.y(), lla_deg.z());
  Eigen::Vector3d z = plane_->ned_from_lla_deg(lla_deg.x(), lla_deg.y(), lla_deg.z());
  z.z() -= lever_arm_b_m.z();  // level boat: the antenna's down offset is the lever arm's

  if (!started_) {
    cv::Vector6 x = cv::Vector6::Zero();
    x.head<3>() = z;
    cv::Matrix6 P = cv::Matrix6::Zero();
    P.topLeftCorner<3, 3>() = cov_ned_m2;
    const double sv = config_.initial_velocity_sigma_mps;
    P.bottomRightCorner<3, 3>().diagonal() << sv * sv, sv * sv, 0.1 * sv * sv;
    kf_.reset(x, P);
    t_ns_ = last_position_ns_ = t_ns;
    started_ = true;
    return Outcome::initialised;
  }
  predict_to(t_ns);
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>().setIdentity();
  const auto in = kf_.innovation<3>(z, H, cov_ned_m2);
  last_nis_ = in.nis;
  if (!in.ok) return Outcome::ignored;
  const bool pass = !(gate_position_ > 0 && in.nis > gate_position_);
  health_.record("gps_position", in.nis, gate_position_, pass, t_ns, 3);
  if (!pass) {
    ++rejected_;
    if (!rejecting_since_ns_) rejecting_since_ns_ = t_ns;
    if (ns_to_seconds(t_ns - *rejecting_since_ns_) < config_.gps_reset_after_s) return Outcome::rejected;
    // The filter, not the GPS, is probably wrong: restart the position from the fix.
    cv::Vector6 x = kf_.x();
    cv::Matrix6 P = kf_.P();
    x.head<3>() = z;
    P.topRows<3>().setZero();
    P.leftCols<3>().setZero();
    P.topLeftCorner<3, 3>() = cov_ned_m2;
    kf_.reset(x, P);
    rejecting_since_ns_.reset();
    last_position_ns_ = t_ns;
    ++resets_;
    return Outcome::reset;
  }
  kf_.update<3>(in, H, cov_ned_m2);
  rejecting_since_ns_.reset();
  last_position_ns_ = t_ns;
  return Outcome::accepted;
}

LinearKf::Outcome LinearKf::update_velocity(TimeNs t_ns, const Eigen::Vector3d& v_ned_mps,
                                            const Eigen::Matrix3d& cov_ned_m2ps2, bool has_vertical) {
  if (!config_.use_velocity || !started_) return Outcome::ignored;
  predict_to(t_ns);
  if (has_vertical) {
    Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
    H.rightCols<3>().setIdentity();
    const auto in = kf_.innovation<3>(v_ned_mps, H, cov_ned_m2ps2);
    last_nis_ = in.nis;
    if (!in.ok) return Outcome::ignored;
    const bool pass = !(gate_velocity_3d_ > 0 && in.nis > gate_velocity_3d_);
    health_.record("gps_velocity", in.nis, gate_velocity_3d_, pass, t_ns, 3);
    if (!pass) return ++rejected_, Outcome::rejected;
    kf_.update<3>(in, H, cov_ned_m2ps2);
    return Outcome::accepted;
  }
  Eigen::Matrix<double, 2, 6> H = Eigen::Matrix<double, 2, 6>::Zero();
  H(0, 3) = H(1, 4) = 1.0;
  const Eigen::Matrix2d R = cov_ned_m2ps2.topLeftCorner<2, 2>();
  const auto in = kf_.innovation<2>(Eigen::Vector2d(v_ned_mps.head<2>()), H, R);
  last_nis_ = in.nis;
  if (!in.ok) return Outcome::ignored;
  const bool pass = !(gate_velocity_ > 0 && in.nis > gate_velocity_);
  health_.record("gps_velocity", in.nis, gate_velocity_, pass, t_ns, 2);
  if (!pass) return ++rejected_, Outcome::rejected;
  kf_.update<2>(in, H, R);
  return Outcome::accepted;
}

std::optional<FusedState> LinearKf::state_at(TimeNs t_ns) const {
  if (!started_) return std::nullopt;
  const double dt = t_ns > t_ns_ ? ns_to_seconds(t_ns - t_ns_) : 0.0;
  const cv::Matrix6 Phi = cv::transition(dt);
  const cv::Vector6 x = Phi * kf_.x();
  const cv::Matrix6 P = Phi * kf_.P() * Phi.transpose() + cv::process_noise(dt, q_h(), q_v());
  return to_state(std::max(t_ns, t_ns_), x, P);
}

FusedState LinearKf::to_state(TimeNs t_ns, const cv::Vector6& x, const cv::Matrix6& P) const {
  FusedState s;
  s.t_ns = t_ns;
  const Eigen::Vector3d lla = plane_->lla_deg_from_ned(x.head<3>());
  s.lat_deg = lla.x();
  s.lon_deg = lla.y();
  s.height_m = lla.z();
  s.v_ned_mps = x.tail<3>();
  s.cov.topLeftCorner<6, 6>() = P;
  s.status = kPositionValid;
  // Velocity is worth using once it is known to better than 1 m/s per axis.
  if (P.bottomRightCorner<2, 2>().diagonal().maxCoeff() < 1.0) s.status |= kVelocityValid;
  if (ns_to_seconds(t_ns - last_position_ns_) > config_.dead_reckoning_after_s) s.status |= kDeadReckoning;
  // Heading and attitude are unobserved by this model: their flags stay clear.
  return s;
}

}  // namespace sf
