#include "reference_ekf.hpp"

#include <Eigen/Cholesky>

#include "navigation_equations.hpp"

namespace sf::ins {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// x advanced by dt at constant rates: attitude by the body-rate rotation vector,
// position and velocity by Euler (docs/gps_ins_ekf.md, "Discretisation").
NavState advance(const NavState& x, const StateRates& r, double dt) {
  NavState out = x;
  out.q_nb = (x.q_nb * quaternion_from_rotation_vector(r.omega_nb_b * dt)).normalized();
  out.p_llh += r.p_dot * dt;
  out.v_ned_mps += r.v_dot * dt;
  return out;
}

}  // namespace

void ReferenceEkf::propagate(const ImuInput& u, double dt, const ImuNoise& noise) {
  if (dt <= 0) return;
  ErrorMatrix F_fixed;
  Eigen::Matrix<double, kErrorStates, kNoiseStates> G_fixed;
  error_dynamics(x_, u, F_fixed, G_fixed);
  const MatrixXd F = F_fixed, G = G_fixed;

  const MatrixXd I = MatrixXd::Identity(kErrorStates, kErrorStates);
  const MatrixXd Fdt = F * dt;
  const MatrixXd Phi = I + Fdt + 0.5 * Fdt * Fdt;
  // w = [η_gv, η_gu, η_av, η_au], three axes each.
  VectorXd q(kNoiseStates);
  q << VectorXd::Constant(3, noise.gyro_noise_rps_rthz * noise.gyro_noise_rps_rthz),
      VectorXd::Constant(3, noise.gyro_bias_walk_rps2_rthz * noise.gyro_bias_walk_rps2_rthz),
      VectorXd::Constant(3, noise.accel_noise_mps2_rthz * noise.accel_noise_mps2_rthz),
      VectorXd::Constant(3, noise.accel_bias_walk_mps3_rthz * noise.accel_bias_walk_mps3_rthz);
  const MatrixXd Qd = G * q.asDiagonal() * G.transpose() * dt;

  P_ = Phi * P_ * Phi.transpose() + Qd;
  P_ = 0.5 * (P_ + P_.transpose()).eval();

  const StateRates k1 = state_rates(x_, u);
  const NavState mid = advance(x_, k1, 0.5 * dt);
  const StateRates k2 = state_rates(mid, u);
  x_ = advance(x_, k2, dt);
}

double ReferenceEkf::update(const VectorXd& nu, const MatrixXd& H, const MatrixXd& R) {
  const MatrixXd S = H * P_ * H.transpose() + R;
  const Eigen::LLT<MatrixXd> llt(S);
  // K = P Hᵀ S⁻¹, computed as (S⁻¹ H P)ᵀ since S and P are symmetric.
  const MatrixXd K = llt.solve(H * P_).transpose();
  const MatrixXd A = MatrixXd::Identity(kErrorStates, kErrorStates) - K * H;
  P_ = A * P_ * A.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  x_ = apply_error(x_, K * nu);
  return nu.dot(llt.solve(nu));
}

}  // namespace sf::ins
