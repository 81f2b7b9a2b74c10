#include "error_state_kf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace sf::ins {

namespace {

// The navigation state advanced by dt under constant rates (for the RK2 midpoint).
NavState advance(const NavState& x, const StateRates& r, double dt) {
  NavState out = x;
  out.q_nb = (x.q_nb * quaternion_from_rotation_vector(r.omega_nb_b * dt)).normalized();
  out.p_llh += r.p_dot * dt;
  out.v_ned_mps += r.v_dot * dt;
  return out;
}

using Matrix9 = Eigen::Matrix<double, 9, 9>;

// B X and X Bᵀ for a 9×9 B shaped as F₉ dt's first nine columns: its position rows
// see neither the attitude (their block is zero) nor, through them, X's attitude
// rows (columns).
template <int C>
Eigen::Matrix<double, 9, C> times_dynamics(const Matrix9& B, const Eigen::Matrix<double, 9, C>& X) {
  Eigen::Matrix<double, 9, C> out;
  out.template middleRows<3>(kAtt).noalias() = B.middleRows<3>(kAtt).lazyProduct(X);
  out.template middleRows<3>(kPos).noalias() = B.block<3, 6>(kPos, kPos).lazyProduct(X.template middleRows<6>(kPos));
  out.template middleRows<3>(kVel).noalias() = B.middleRows<3>(kVel).lazyProduct(X);
  return out;
}

Matrix9 times_dynamics_transposed(const Matrix9& X, const Matrix9& B) {
  Matrix9 out;
  out.middleCols<3>(kAtt).noalias() = X.lazyProduct(B.middleRows<3>(kAtt).transpose());
  out.middleCols<3>(kPos).noalias() = X.middleCols<6>(kPos).lazyProduct(B.block<3, 6>(kPos, kPos).transpose());
  out.middleCols<3>(kVel).noalias() = X.lazyProduct(B.middleRows<3>(kVel).transpose());
  return out;
}

}  // namespace

void propagate_covariance(ErrorMatrix& P, const NavState& x, const ImuInput& u, double dt, const ImuNoise& noise,
                          TransitionRows* transition) {
  ErrorMatrix F;
  Eigen::Matrix<double, kErrorStates, kNoiseStates> G;
  error_dynamics(x, u, F, G);

  // Φ − I = F dt + ½ (F dt)²: only the attitude, position and velocity rows are
  // non-zero (bias and scale rows of F are zero), so Φ P Φᵀ = P + E P + (E P)ᵀ + E P Eᵀ
  // with E the top 9 rows of Φ − I, E = (I + ½ A) F₉ dt where A is the first nine
  // columns of F₉ dt. F₉'s other columns are mostly zero (error_dynamics): the
  // attitude rows see the gyro bias and scale factor through diagonals, the
  // position rows nothing past the velocity, the velocity rows the accelerometer's
  // through full 3×3 blocks. The products below skip those zeros, a quarter of
  // the arithmetic of the dense E P (bench/ekf_bench measures the step).
  const Eigen::Matrix<double, 9, kErrorStates> Fdt = F.topRows<9>() * dt;
  const Matrix9 A = Fdt.leftCols<9>();
  const Matrix9 half_A = 0.5 * A;
  Eigen::Matrix<double, 9, kErrorStates> FdtP;
  FdtP.middleRows<3>(kAtt).noalias() = A.middleRows<3>(kAtt).lazyProduct(P.topRows<9>());
  FdtP.middleRows<3>(kAtt).noalias() += Fdt.block<3, 3>(kAtt, kBg).diagonal().asDiagonal() * P.middleRows<3>(kBg);
  FdtP.middleRows<3>(kAtt).noalias() += Fdt.block<3, 3>(kAtt, kKg).diagonal().asDiagonal() * P.middleRows<3>(kKg);
  FdtP.middleRows<3>(kPos).noalias() = Fdt.block<3, 6>(kPos, kPos).lazyProduct(P.middleRows<6>(kPos));
  FdtP.middleRows<3>(kVel).noalias() = A.middleRows<3>(kVel).lazyProduct(P.topRows<9>());
  FdtP.middleRows<3>(kVel).noalias() += Fdt.block<3, 3>(kVel, kBa).lazyProduct(P.middleRows<3>(kBa));
  FdtP.middleRows<3>(kVel).noalias() += Fdt.block<3, 3>(kVel, kKa).lazyProduct(P.middleRows<3>(kKa));
  Eigen::Matrix<double, 9, kErrorStates> EP = FdtP;
  EP += times_dynamics(half_A, FdtP);
  // E P Eᵀ = (E P F₉ᵀ dt)(I + ½ A)ᵀ, F₉ᵀ's zeros skipped as above.
  Matrix9 EPFt = times_dynamics_transposed(EP.leftCols<9>(), A);
  EPFt.middleCols<3>(kAtt).noalias() += EP.middleCols<3>(kBg) * Fdt.block<3, 3>(kAtt, kBg).diagonal().asDiagonal();
  EPFt.middleCols<3>(kAtt).noalias() += EP.middleCols<3>(kKg) * Fdt.block<3, 3>(kAtt, kKg).diagonal().asDiagonal();
  EPFt.middleCols<3>(kVel).noalias() += EP.middleCols<3>(kBa).lazyProduct(Fdt.block<3, 3>(kVel, kBa).transpose());
  EPFt.middleCols<3>(kVel).noalias() += EP.middleCols<3>(kKa).lazyProduct(Fdt.block<3, 3>(kVel, kKa).transpose());
  const Matrix9 EPEt = EPFt + times_dynamics_transposed(EPFt, half_A);
  P.topRows<9>() += EP;
  P.leftCols<9>() += EP.transpose();
  P.topLeftCorner<9, 9>() += EPEt;

  // Q_d = G Q Gᵀ dt; G is block diagonal over (attitude, β_g, velocity, β_a).
  const double qgv = noise.gyro_noise_rps_rthz * noise.gyro_noise_rps_rthz;
  const double qgu = noise.gyro_bias_walk_rps2_rthz * noise.gyro_bias_walk_rps2_rthz;
  const double qav = noise.accel_noise_mps2_rthz * noise.accel_noise_mps2_rthz;
  const double qau = noise.accel_bias_walk_mps3_rthz * noise.accel_bias_walk_mps3_rthz;
  const Matrix3 Ga = G.block<3, 3>(kAtt, 0), Gv = G.block<3, 3>(kVel, 6);
  P.block<3, 3>(kAtt, kAtt) += qgv * dt * Ga * Ga.transpose();
  P.block<3, 3>(kVel, kVel) += qav * dt * Gv * Gv.transpose();
  P.block<3, 3>(kBg, kBg).diagonal().array() += qgu * dt;
  P.block<3, 3>(kBa, kBa).diagonal().array() += qau * dt;
  // Only the top-left block can have lost its symmetry (two sums added in
  // either order, and E P Eᵀ): the rest was changed by a block and its transpose.
  P.topLeftCorner<9, 9>() = 0.5 * (P.topLeftCorner<9, 9>() + P.topLeftCorner<9, 9>().transpose()).eval();

  if (transition != nullptr) {
    // Φ = I + E with E = F₉ dt + ½ A F₉ dt in its top rows. With the product so
    // far [T; 0 I], Φ [T; 0 I] has top rows T + E₉ T + [0, E₁₂]
    // (E₉, E₁₂: E's first nine and last twelve columns).
    TransitionRows E = Fdt;
    E.noalias() += half_A * Fdt;
    TransitionRows next = *transition;
    next.noalias() += E.leftCols<9>() * *transition;
    next.rightCols<12>() += E.rightCols<12>();
    *transition = next;
  }
}

bool ErrorStateKf::propagate(const ImuInput& u, double dt, const ImuNoise& noise) {
  if (dt <= 0) return false;
  if (observer_ != nullptr) observer_->before_propagation(*this);
  // Covariance: linearised about the state at the start of the step (or of the
  // interval gathered), so it is noted before the mean moves on.
  if (pending_.dt_s == 0) {
    pending_.x_start = x_;
    pending_.omega_dt_rad.setZero();
    pending_.f_dt_mps.setZero();
  }
  pending_.omega_dt_rad += u.omega_b_rps * dt;
  pending_.f_dt_mps += u.f_b_mps2 * dt;
  pending_.dt_s += dt;
  pending_.noise = noise;

  // Mean: RK2 (midpoint) for position and velocity; attitude by the midpoint body rate.
  const StateRates k1 = state_rates(x_, u);
  const NavState mid = advance(x_, k1, 0.5 * dt);
  const StateRates k2 = state_rates(mid, u);
  x_ = advance(x_, k2, dt);

  // A sliver of tolerance, so that an interval of n samples of dt is not n + 1.
  if (pending_.dt_s < covariance_interval_s_ * (1 - 1e-6)) return false;
  bring_covariance_up_to_date();
  return true;
}

void ErrorStateKf::bring_covariance_up_to_date() const {
  if (pending_.dt_s == 0) return;
  const double dt = pending_.dt_s;
  const ImuInput mean{pending_.omega_dt_rad / dt, pending_.f_dt_mps / dt};
  propagate_covariance(P_, pending_.x_start, mean, dt, pending_.noise, observer_ != nullptr ? &transition_ : nullptr);
  pending_.dt_s = 0;
}

void ErrorStateKf::set_observer(UpdateObserver* observer) {
  observer_ = observer;
  transition_ = TransitionRows::Identity();
}

TransitionRows ErrorStateKf::take_transition() {
  bring_covariance_up_to_date();
  const TransitionRows phi = transition_;
  transition_ = TransitionRows::Identity();
  return phi;
}

namespace {

// P Hᵀ over only the 3-wide blocks of the error state that H touches: an aiding
// measurement reads a few of them (a position fix: attitude and position), so most
// of the dense product would multiply zeros.
template <int M>
Eigen::Matrix<double, kErrorStates, M> covariance_times_jacobian(const ErrorMatrix& P,
                                                                 const Eigen::Matrix<double, M, kErrorStates>& H) {
  Eigen::Matrix<double, kErrorStates, M> PHt = Eigen::Matrix<double, kErrorStates, M>::Zero();
  for (int block = 0; block < kErrorStates; block += 3) {
    const auto H_block = H.template middleCols<3>(block);
    if ((H_block.array() == 0.0).all()) continue;
    PHt.noalias() += P.template middleCols<3>(block).lazyProduct(H_block.transpose());
  }
  return PHt;
}

}  // namespace

template <int M>
UpdateResult ErrorStateKf::update(const Eigen::Matrix<double, M, 1>& nu,
                                  const Eigen::Matrix<double, M, kErrorStates>& H,
                                  const Eigen::Matrix<double, M, M>& R_stated, double gate, double noise_scale) {
  UpdateResult result;
  result.dof = M;
  bring_covariance_up_to_date();
  const Eigen::Matrix<double, kErrorStates, M> PHt = covariance_times_jacobian(P_, H);
  const Eigen::Matrix<double, M, M> HPHt = H.lazyProduct(PHt);
  const Eigen::Matrix<double, M, M> R = noise_scale * R_stated;
  const Eigen::Matrix<double, M, M> S = HPHt + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return result;
  result.ok = true;
  result.nis = nu.dot(llt.solve(nu));
  result.nis_stated =
      noise_scale == 1.0 ? result.nis : nu.dot(Eigen::Matrix<double, M, M>(HPHt + R_stated).llt().solve(nu));
  if (gate > 0 && result.nis > gate) return result;
  if (observer_ != nullptr) observer_->before_update(*this);

  // S⁻¹ from its factor, then K = P Hᵀ S⁻¹ as a fixed-size product (solving for Kᵀ
  // directly takes Eigen's blocked solver, slower at these sizes).
  const Eigen::Matrix<double, M, M> S_inv = llt.solve(Eigen::Matrix<double, M, M>::Identity());
  Eigen::Matrix<double, kErrorStates, M> K;
  K.noalias() = PHt.lazyProduct(S_inv);
  // Joseph form, expanded without approximation and valid for any gain: with
  // A = I − KH and H P = (P Hᵀ)ᵀ, A P Aᵀ + K R Kᵀ = P − X − Xᵀ + K S Kᵀ, X = K (PHᵀ)ᵀ.
  // With Z = P Hᵀ − ½ K S that is P − (W + Wᵀ), W = Z Kᵀ: one 21×21 product of
  // inner size M, and W + Wᵀ keeps a symmetric P exactly symmetric.
  const Eigen::Matrix<double, kErrorStates, M> Z = PHt - 0.5 * K.lazyProduct(S);
  ErrorMatrix W;
  W.noalias() = Z.lazyProduct(K.transpose());
  for (int j = 0; j < kErrorStates; ++j) {
    for (int i = j; i < kErrorStates; ++i) {
      P_(i, j) -= W(i, j) + W(j, i);
      P_(j, i) = P_(i, j);
    }
  }

  const ErrorVector dx = K * nu;
  x_ = apply_error(x_, dx);
  if (observer_ != nullptr) observer_->after_update(dx);
  result.accepted = true;
  return result;
}

template UpdateResult ErrorStateKf::update<1>(const Eigen::Matrix<double, 1, 1>&,
                                              const Eigen::Matrix<double, 1, kErrorStates>&,
                                              const Eigen::Matrix<double, 1, 1>&, double, double);
template UpdateResult ErrorStateKf::update<2>(const Eigen::Matrix<double, 2, 1>&,
                                              const Eigen::Matrix<double, 2, kErrorStates>&,
                                              const Eigen::Matrix<double, 2, 2>&, double, double);
template UpdateResult ErrorStateKf::update<3>(const Eigen::Matrix<double, 3, 1>&,
                                              const Eigen::Matrix<double, 3, kErrorStates>&,
                                              const Eigen::Matrix<double, 3, 3>&, double, double);

bool ErrorStateKf::check_covariance() {
  bring_covariance_up_to_date();
  const Eigen::LLT<ErrorMatrix> llt(P_);
  if (llt.info() == Eigen::Success && P_.allFinite()) return true;
  // Repair: the nearest symmetric matrix with eigenvalues no smaller than a tiny
  // fraction of the largest, so the filter can go on while the fault is reported.
  Eigen::SelfAdjointEigenSolver<ErrorMatrix> eig(0.5 * (P_ + P_.transpose()));
  ErrorVector lambda = eig.eigenvalues();
  const double floor = std::max(1e-30, 1e-15 * lambda.cwiseAbs().maxCoeff());
  lambda = lambda.cwiseMax(floor);
  P_ = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
  return false;
}

}  // namespace sf::ins
