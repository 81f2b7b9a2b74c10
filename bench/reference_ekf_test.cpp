// The fast GPS/INS EKF (error_state_kf: Φ P Φᵀ in four blocks, the Joseph form
// expanded through P Hᵀ) against the dense reference (reference_ekf.hpp): after N
// propagations and updates, state and covariance agree to within what double
// rounding can make of the difference between two evaluations of the same maths.
//
// The tolerance is a running first-order bound, not a guessed constant. A computed
// product of length k differs from the exact one by at most γ_k |A||B| elementwise,
// γ_k = k u / (1 − k u), u = 2⁻⁵³ (Higham, Accuracy and Stability of Numerical
// Algorithms, §3.5). Each step of each filter makes such errors (and the two
// linearise at slightly different states: the test takes the actual ΔF, ΔH); the
// difference they leave is carried forward by the step's own linear map (Φ, or
// I − KH: the Joseph form does not see a gain error to first order), which is a
// contraction in the metric of the covariance itself. So the bound, kept in that
// metric, only adds each step's rounding (DifferenceBound below). It is a worst
// case: the observed difference is printed beside it.

#include "reference_ekf.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "error_state_kf.hpp"
#include "measurement_models.hpp"
#include "sf/geodesy.hpp"
#include "sf/mounting.hpp"

namespace sf::ins {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int n = kErrorStates;
constexpr double u = std::numeric_limits<double>::epsilon() / 2;  // unit roundoff
// Operations counted generously for one evaluation of the mean (state_rates twice,
// advance twice, apply_error): each rounds a component by at most u of its size.
constexpr double kMeanOps = 16;

double gamma_k(int k) { return k * u / (1.0 - k * u); }

// The bounds, in the metric of the reference's own covariance P = L Lᵀ (the
// Mahalanobis metric): β_P ≥ ‖L⁻¹ (P_fast − P_ref) L⁻ᵀ‖₂ and β_x ≥ ‖L⁻¹ (x_fast ⊖ x_ref)‖₂.
// In it every step is a contraction (P' = Φ P Φᵀ + Q_d ⪰ Φ P Φᵀ, so ‖L'⁻¹ Φ L‖₂ ≤ 1;
// P⁺ = A P Aᵀ + K R Kᵀ ⪰ A P Aᵀ likewise), so a difference already made does not grow
// and each step only adds its own rounding. (Elementwise bounds carried by |Φ|, |A|
// lose the cancellations that make the updates contract, and grow without bound.)
// β_P also bounds each element: |ΔP_ij| ≤ β_P σ_i σ_j.
struct DifferenceBound {
  double P = 0;
  double x = 0;
};

MatrixXd inverse_factor(const MatrixXd& P) {  // L⁻¹, P = L Lᵀ
  return Eigen::LLT<MatrixXd>(P).matrixL().solve(MatrixXd::Identity(n, n));
}

// ‖L⁻¹ E L⁻ᵀ‖₂ for any E with |E| ≤ E_abs elementwise.
double metric_norm(const MatrixXd& L_inv, const MatrixXd& E_abs) {
  const MatrixXd La = L_inv.cwiseAbs();
  return (La * E_abs * La.transpose()).operatorNorm();
}
double metric_norm(const MatrixXd& L_inv, const VectorXd& e_abs) { return (L_inv.cwiseAbs() * e_abs).norm(); }

// The size of each error-state component of x, for the rounding of the mean.
VectorXd state_scale(const NavState& x, const Vector3& omega_dt, const Vector3& v_dot_dt) {
  VectorXd s = VectorXd::Zero(n);
  s.segment<3>(kAtt).setConstant(1.0 + omega_dt.norm());  // a unit quaternion
  s.segment<3>(kPos) = x.p_llh.cwiseAbs();
  s.segment<3>(kVel) = x.v_ned_mps.cwiseAbs() + v_dot_dt.cwiseAbs();
  s.segment<3>(kBg) = x.bias_gyro_rps.cwiseAbs();
  s.segment<3>(kBa) = x.bias_accel_mps2.cwiseAbs();
  s.segment<3>(kKg) = x.scale_gyro.cwiseAbs();
  s.segment<3>(kKa) = x.scale_accel.cwiseAbs();
  return s;
}

// What one propagation adds, elementwise: each filter's rounding of Φ P Φᵀ + Q_d,
// and the difference of the two filters' Φ and Q_d (they linearise at their own
// states: dFdt = |ΔF| dt, dQd = |ΔQ_d|, to first order).
MatrixXd propagation_error(const MatrixXd& Fdt, const MatrixXd& dFdt, const MatrixXd& Qd, const MatrixXd& dQd,
                           const MatrixXd& P) {
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd Fa = Fdt.cwiseAbs();
  const MatrixXd Phi_a = I + Fa + 0.5 * Fa * Fa;
  const MatrixXd dPhi = dFdt + 0.5 * (dFdt * Fa + Fa * dFdt);
  const MatrixXd Pa = P.cwiseAbs();
  return 2 * gamma_k(3 * n + 4) * (Phi_a * Pa * Phi_a.transpose() + Qd.cwiseAbs()) + dPhi * Pa * Phi_a.transpose() +
         Phi_a * Pa * dPhi.transpose() + dQd;
}

void bound_propagation(DifferenceBound& b, const MatrixXd& Fdt, const MatrixXd& dFdt, const MatrixXd& Qd,
                       const MatrixXd& dQd, const MatrixXd& P_before, const MatrixXd& P_after,
                       const VectorXd& x_scale) {
  const MatrixXd L_inv = inverse_factor(P_after);
  b.P += metric_norm(L_inv, propagation_error(Fdt, dFdt, Qd, dQd, P_before));
  b.x += metric_norm(L_inv, VectorXd(2 * kMeanOps * u * x_scale));
}

// H of one filter, dH = |ΔH| to the other's; ν the innovation.
void bound_update(DifferenceBound& b, const MatrixXd& P_before, const MatrixXd& P_after, const MatrixXd& H,
                  const MatrixXd& dH, const MatrixXd& R, const VectorXd& nu, const VectorXd& z_scale,
                  const VectorXd& x_scale) {
  const int m = static_cast<int>(H.rows());
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd& P = P_before;
  const MatrixXd S = H * P * H.transpose() + R;
  const MatrixXd K = P * H.transpose() * S.inverse();
  const MatrixXd Pa = P.cwiseAbs(), Ha = H.cwiseAbs(), Ra = R.cwiseAbs(), Ka = K.cwiseAbs();
  const MatrixXd Sia = S.inverse().cwiseAbs();
  const MatrixXd PHa = Pa * Ha.transpose();
  const MatrixXd Sa = Ha * Pa * Ha.transpose() + Ra;
  // |L||Lᵀ| of S's Cholesky factor is at most √(S_ii S_jj) elementwise (Cauchy–Schwarz).
  const VectorXd s_root = S.diagonal().cwiseSqrt();
  const MatrixXd S_hat = s_root * s_root.transpose();
  const MatrixXd Aa = I + Ka * Ha;  // |I − K H| and more: for the rounding of either form
  const VectorXd sigma = P.diagonal().cwiseSqrt();
  const MatrixXd dP = b.P * sigma * sigma.transpose();  // |ΔP| so far, elementwise

  // The gain: through the covariance and H differences, and each filter's rounding
  // of P Hᵀ, S and the Cholesky solve (backward error γ_{3m+1} |L||Lᵀ|).
  const MatrixXd dK = (dP * Ha.transpose() + Ka * Ha * dP * Ha.transpose()) * Sia +
                      (Pa * dH.transpose() + Ka * (dH * PHa + PHa.transpose() * dH.transpose())) * Sia +
                      2 * gamma_k(n + 3 * m + 2) * (PHa + Ka * (Sa + S_hat)) * Sia;
  // Every term of either form (A P Aᵀ + K R Kᵀ; P − K (PHᵀ)ᵀ − (PHᵀ − K(S − R))Kᵀ + K R Kᵀ).
  const MatrixXd terms = Pa + Ka * PHa.transpose() + PHa * Ka.transpose() +
                         Ka * (Sa + S.cwiseAbs() + Ra) * Ka.transpose() + Aa * Pa * Aa.transpose() +
                         Ka * Ra * Ka.transpose();
  // P − P Hᵀ S⁻¹ H P moves by −A P δHᵀ Kᵀ − K δH P Aᵀ for a change δH (first order);
  // a gain error alone moves the Joseph form only to second order.
  const MatrixXd through_H = Aa * Pa * dH.transpose() * Ka.transpose();
  const MatrixXd E =
      2 * gamma_k(2 * n + 2 * m + 4) * terms + through_H + through_H.transpose() + dK * S.cwiseAbs() * dK.transpose();
  const MatrixXd L_inv = inverse_factor(P_after);
  b.P += metric_norm(L_inv, E);

  // x ⊕ K ν with ν = z − h(x) evaluated by each filter at its own state (the −H δx
  // part of ν's difference is in the contraction A δx).
  const VectorXd nu_a = nu.cwiseAbs();
  const VectorXd e =
      dK * nu_a + Ka * (2 * kMeanOps * u * z_scale) + 2 * gamma_k(m + 1) * Ka * nu_a + 2 * kMeanOps * u * x_scale;
  b.x += metric_norm(L_inv, e);
}

NavState start_state() {
  NavState x;
  x.p_llh = {deg_to_rad(46.49), deg_to_rad(6.62), 421.5};
  x.v_ned_mps = {1.2, 1.6, 0.05};
  x.q_nb = Eigen::Quaterniond(dcm_from_rpy(0.02, -0.01, 0.9));
  x.bias_gyro_rps = {2e-4, -1e-4, 3e-4};
  x.bias_accel_mps2 = {0.02, -0.01, 0.03};
  x.scale_gyro = {1e-3, -2e-3, 5e-4};
  x.scale_accel = {-1e-3, 2e-3, 1e-3};
  return x;
}

ErrorMatrix start_covariance(const NavState& x) {
  const Matrix3 T = metres_to_llh(x.p_llh);
  ErrorVector sigma;
  sigma << Vector3::Constant(0.01), (T * Vector3(3, 3, 3)).cwiseAbs(), Vector3::Constant(0.2), Vector3::Constant(1e-3),
      Vector3::Constant(0.05), Vector3::Constant(1e-3), Vector3::Constant(1e-3);
  ErrorMatrix P = sigma.cwiseAbs2().asDiagonal();
  // Some correlation, as a running filter has: position with velocity, attitude with gyro bias.
  for (int i = 0; i < 3; ++i) {
    P(kPos + i, kVel + i) = P(kVel + i, kPos + i) = 0.3 * sigma(kPos + i) * sigma(kVel + i);
    P(kAtt + i, kBg + i) = P(kBg + i, kAtt + i) = -0.2 * sigma(kAtt + i) * sigma(kBg + i);
  }
  return P;
}

// A turning, heaving boat's IMU: rates up to ~0.3 rad/s, about −g on z.
ImuInput imu_at(double t) {
  return {{0.05 * std::sin(0.7 * t), -0.03 * std::cos(0.5 * t), 0.3 * std::sin(0.05 * t)},
          {0.3 * std::sin(0.2 * t), 0.2 * std::cos(0.4 * t), -9.80 + 0.4 * std::sin(1.1 * t)}};
}

struct FilterPair {
  ErrorStateKf fast;
  ReferenceEkf reference;
  DifferenceBound bound;
  int updates = 0;
};

// One update of both filters from the same measurement z, each linearising at its own state.
template <int M, class Model>
void update_both(FilterPair& r, const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, M>& R,
                 Model model) {
  const Linearised<M> hf = model(r.fast.x());
  const Linearised<M> hr = model(r.reference.x());
  const Eigen::Matrix<double, M, 1> nu_f = z - hf.predicted, nu_r = z - hr.predicted;
  const MatrixXd dH = (MatrixXd(hf.H) - MatrixXd(hr.H)).cwiseAbs();
  const MatrixXd P_before = r.reference.P();
  const VectorXd x_scale = state_scale(r.reference.x(), Vector3::Zero(), Vector3::Zero());
  ASSERT_TRUE(r.fast.update<M>(nu_f, hf.H, R, 0.0).accepted);
  r.reference.update(nu_r, hr.H, R);
  bound_update(r.bound, P_before, r.reference.P(), hr.H, dH, R, nu_r, z.cwiseAbs(), x_scale);
  ++r.updates;
}

// N IMU steps at 100 Hz; a GPS fix and velocity at 5 Hz, a compass heading at 10 Hz.
void run(FilterPair& r, int steps) {
  const double dt = 0.01;
  const ImuNoise noise;
  const Vector3 lever(0.3, -0.2, -1.2);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const ImuInput u = imu_at(t);

    ErrorMatrix Ff, Fr;
    Eigen::Matrix<double, n, kNoiseStates> Gf, Gr;
    error_dynamics(r.fast.x(), u, Ff, Gf);
    error_dynamics(r.reference.x(), u, Fr, Gr);
    Eigen::VectorXd q(kNoiseStates);
    q << Vector3::Constant(noise.gyro_noise_rps_rthz * noise.gyro_noise_rps_rthz),
        Vector3::Constant(noise.gyro_bias_walk_rps2_rthz * noise.gyro_bias_walk_rps2_rthz),
        Vector3::Constant(noise.accel_noise_mps2_rthz * noise.accel_noise_mps2_rthz),
        Vector3::Constant(noise.accel_bias_walk_mps3_rthz * noise.accel_bias_walk_mps3_rthz);
    const MatrixXd Gf_ = Gf, Gr_ = Gr;
    const MatrixXd Qd = Gr_ * q.asDiagonal() * Gr_.transpose() * dt;
    const MatrixXd dQd = (Gf_ * q.asDiagonal() * Gf_.transpose() * dt - Qd).cwiseAbs();
    const StateRates rates = state_rates(r.reference.x(), u);
    const VectorXd x_scale = state_scale(r.reference.x(), rates.omega_nb_b * dt, rates.v_dot * dt);
    const MatrixXd P_before = r.reference.P();
    r.fast.propagate(u, dt, noise);
    r.reference.propagate(u, dt, noise);
    bound_propagation(r.bound, MatrixXd(Fr) * dt, (MatrixXd(Ff) - MatrixXd(Fr)).cwiseAbs() * dt, Qd, dQd, P_before,
                      r.reference.P(), x_scale);

    if (k % 10 == 9) {  // compass, 0.5° 1σ
      const Matrix3 C_bs = Matrix3::Identity();
      auto model = [&](const NavState& x) { return heading(x, C_bs); };
      const double sigma = deg_to_rad(0.5);
      Eigen::Matrix<double, 1, 1> z, R;
      z(0) = model(r.fast.x()).predicted(0) + sigma * gauss(rng);
      R(0) = sigma * sigma;
      update_both<1>(r, z, R, model);
    }
    if (k % 20 == 19) {  // GPS position (1.5 m, 1.5 m, 3 m) and velocity (0.05 m/s)
      auto position = [&](const NavState& x) { return gps_position(x, lever); };
      const Matrix3 T = metres_to_llh(r.fast.x().p_llh);
      const Vector3 sigma_m(1.5, 1.5, 3.0);
      const Matrix3 R = T * sigma_m.cwiseAbs2().asDiagonal() * T;
      const Vector3 z =
          position(r.fast.x()).predicted + T * Vector3(gauss(rng), gauss(rng), gauss(rng)).cwiseProduct(sigma_m);
      update_both<3>(r, z, R, position);

      auto velocity = [&](const NavState& x) { return gps_velocity(x, u.omega_b_rps, lever); };
      const Matrix3 Rv = Matrix3::Identity() * 0.05 * 0.05;
      const Vector3 zv = velocity(r.fast.x()).predicted + 0.05 * Vector3(gauss(rng), gauss(rng), gauss(rng));
      update_both<3>(r, zv, Rv, velocity);
    }
  }
}

TEST(ReferenceEkf, FastFilterMatchesTheDenseReferenceToRoundingAfter3000StepsAnd600Updates) {
  // Given both filters started from the same moving, biased state and correlated
  // covariance,
  FilterPair r;
  const NavState x0 = start_state();
  const ErrorMatrix P0 = start_covariance(x0);
  r.fast.initialise(x0, P0);
  r.reference.initialise(x0, MatrixXd(P0));
  // when 30 s of IMU at 100 Hz, with GPS and compass updates, go through both,
  run(r, 3000);
  ASSERT_EQ(r.updates, 600);

  // then the covariances differ by no more than the rounding bound, in the filter's
  // own metric and so elementwise (|ΔP_ij| ≤ β σ_i σ_j),
  const MatrixXd L_inv = inverse_factor(r.reference.P());
  const MatrixXd dP = MatrixXd(r.fast.P()) - r.reference.P();
  const double metric_P = (L_inv * dP * L_inv.transpose()).operatorNorm();
  EXPECT_LE(metric_P, r.bound.P);
  const VectorXd sigma = r.reference.P().diagonal().cwiseSqrt();
  const MatrixXd allowed = r.bound.P * sigma * sigma.transpose();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) EXPECT_LE(std::abs(dP(i, j)), allowed(i, j)) << "P(" << i << "," << j << ")";
  // and so do the states (in error coordinates, Mahalanobis),
  const VectorXd dx = state_difference(r.fast.x(), r.reference.x());
  const double metric_x = (L_inv * dx).norm();
  EXPECT_LE(metric_x, r.bound.x);
  // and the bound is tight enough to mean something: an algebra slip shows at 1e-7
  // of P and more (next test).
  EXPECT_LT(r.bound.P, 1e-7);
  EXPECT_LT(r.bound.x, 1e-3);
  std::printf("covariance: difference %.2g, bound %.2g; state: difference %.2g σ, bound %.2g σ\n", metric_P, r.bound.P,
              metric_x, r.bound.x);
}

TEST(ReferenceEkf, TheToleranceSeesASecondOrderSlip) {
  // Given one step's rounding bound at a running filter's covariance,
  const NavState x = start_state();
  const MatrixXd P = MatrixXd(start_covariance(x));
  const ImuInput u = imu_at(3.0);
  ErrorMatrix F;
  Eigen::Matrix<double, n, kNoiseStates> G;
  error_dynamics(x, u, F, G);
  const MatrixXd Fdt = MatrixXd(F) * 0.01;
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd Phi = I + Fdt + 0.5 * Fdt * Fdt, Phi1 = I + Fdt;
  const MatrixXd P_after = Phi * P * Phi.transpose();
  const MatrixXd zero = MatrixXd::Zero(n, n);
  const double bound = metric_norm(inverse_factor(P_after), propagation_error(Fdt, zero, zero, zero, P));
  // when Φ drops its ½(F dt)² term (a slip the structured Φ P Φᵀ could make),
  const MatrixXd slip = P_after - Phi1 * P * Phi1.transpose();
  const MatrixXd L_inv = inverse_factor(P_after);
  // then the difference exceeds the bound by orders of magnitude.
  EXPECT_GT((L_inv * slip * L_inv.transpose()).operatorNorm(), 1e3 * bound);
}

}  // namespace
}  // namespace sf::ins
