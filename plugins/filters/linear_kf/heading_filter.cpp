#include "heading_filter.hpp"

#include <cmath>

#include "sf/chi_square.hpp"
#include "sf/geodesy.hpp"

namespace sf {

namespace {

// Φ and Q of ψ̇ = ω − b (b a random walk) over dt, exactly: Φ = [1 −dt; 0 1], and
// Q from white gyro noise q_g on ψ and bias walk q_b: [q_g dt + q_b dt³/3, −q_b dt²/2; …, q_b dt].
void model(double dt, double qg, double qb, Eigen::Matrix2d& Phi, Eigen::Matrix2d& Q) {
  Phi << 1.0, -dt, 0.0, 1.0;
  Q << qg * dt + qb * dt * dt * dt / 3.0, -qb * dt * dt / 2.0, -qb * dt * dt / 2.0, qb * dt;
}

}  // namespace

HeadingFilter::HeadingFilter(HeadingFilterConfig config) : config_(config) {
  if (config_.gate_heading > 0) gate_ = chi_square_quantile(config_.gate_heading, 1);
}

void HeadingFilter::predict_to(TimeNs t_ns) {
  if (!started_ || t_ns <= t_ns_) return;
  const double dt = ns_to_seconds(t_ns - t_ns_);
  Eigen::Matrix2d Phi, Q;
  if (have_gyro_) {
    model(dt, config_.gyro_noise_rps_rthz * config_.gyro_noise_rps_rthz,
          config_.gyro_bias_walk_rps2_rthz * config_.gyro_bias_walk_rps2_rthz, Phi, Q);
    Eigen::Vector2d x = kf_.x();
    x(0) += last_rate_ * dt;  // the known input; Φ carries the bias's effect
    kf_.reset(x, kf_.P());
  } else {
    Phi.setIdentity();
    Q.setZero();
    Q(0, 0) = config_.yaw_rate_noise_rps_rthz * config_.yaw_rate_noise_rps_rthz * dt;
  }
  kf_.predict(Phi, Q);
  Eigen::Vector2d x = kf_.x();
  x(0) = std::remainder(x(0), 2 * kPi);
  kf_.reset(x, kf_.P());
  t_ns_ = t_ns;
}

void HeadingFilter::gyro(TimeNs t_ns, double omega_z) {
  if (!have_gyro_ && started_) {
    // The first gyro sample: from now on the bias is estimated.
    Eigen::Matrix2d P = kf_.P();
    P(1, 1) = config_.initial_gyro_bias_sigma_rps * config_.initial_gyro_bias_sigma_rps;
    kf_.reset(kf_.x(), P);
  }
  predict_to(t_ns);  // over the interval ending now, with the previous rate
  last_rate_ = omega_z;
  have_gyro_ = true;
}

bool HeadingFilter::compass(TimeNs t_ns, double heading, double sigma) {
  if (!started_) {
    Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
    P(0, 0) = sigma * sigma;
    P(1, 1) = have_gyro_ ? config_.initial_gyro_bias_sigma_rps * config_.initial_gyro_bias_sigma_rps : 1e-12;
    kf_.reset(Eigen::Vector2d(heading, 0.0), P);
    t_ns_ = t_ns;
    started_ = true;
    return true;
  }
  predict_to(t_ns);
  const Eigen::Matrix<double, 1, 2> H(1.0, 0.0);
  Eigen::Matrix<double, 1, 1> z, R;
  // Unwrap the measurement next to the estimate, so the innovation is the short way round.
  z(0) = kf_.x()(0) + std::remainder(heading - kf_.x()(0), 2 * kPi);
  R(0) = sigma * sigma;
  const auto in = kf_.innovation<1>(z, H, R);
  if (!in.ok) return false;
  const bool pass = !(gate_ > 0 && in.nis > gate_);
  health_.record("heading", in.nis, gate_, pass, t_ns, 1);
  if (!pass) {
    ++rejected_;
    return false;
  }
  kf_.update<1>(in, H, R);
  return true;
}

std::pair<double, double> HeadingFilter::at(TimeNs t_ns) const {
  const double dt = t_ns > t_ns_ ? ns_to_seconds(t_ns - t_ns_) : 0.0;
  double psi = kf_.x()(0), var = kf_.P()(0, 0);
  if (have_gyro_) {
    psi += (last_rate_ - kf_.x()(1)) * dt;
    const double qg = config_.gyro_noise_rps_rthz * config_.gyro_noise_rps_rthz;
    var += -2 * dt * kf_.P()(0, 1) + dt * dt * kf_.P()(1, 1) + qg * dt;
  } else {
    var += config_.yaw_rate_noise_rps_rthz * config_.yaw_rate_noise_rps_rthz * dt;
  }
  return {std::remainder(psi, 2 * kPi), var};
}

}  // namespace sf
