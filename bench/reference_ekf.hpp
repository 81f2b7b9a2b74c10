#pragma once
// A straightforward reference for the GPS/INS EKF's propagation and update
// (docs/gps_ins_ekf.md), with dynamic-size matrices and no use of structure:
// Φ = I + F dt + ½(F dt)² formed in full, P ← Φ P Φᵀ + G Q Gᵀ dt, and the update
// K = P Hᵀ S⁻¹, P ← (I − K H) P (I − K H)ᵀ + K R Kᵀ as written. It shares the
// model with the filter (error_dynamics, state_rates, apply_error: the Jacobian
// tests check those), so it checks only the fast filter's algebra: the Φ P Φᵀ of
// four blocks and the Joseph form expanded through P Hᵀ (bench/reference_ekf_test.cpp),
// and times it (bench/reference_ekf_bench.cpp: the speed-up).

#include <Eigen/Core>

#include "ins_types.hpp"

namespace sf::ins {

class ReferenceEkf {
 public:
  void initialise(const NavState& x, const Eigen::MatrixXd& P) {
    x_ = x;
    P_ = P;
  }

  /// The strapdown mean by RK2 (midpoint), the covariance by the full Φ and Q_d.
  void propagate(const ImuInput& u, double dt_s, const ImuNoise& noise);

  /// Applies innovation ν (m) with Jacobian H (m×21) and noise R (m×m), no gate;
  /// returns the NIS νᵀ S⁻¹ ν.
  double update(const Eigen::VectorXd& nu, const Eigen::MatrixXd& H, const Eigen::MatrixXd& R);

  const NavState& x() const { return x_; }
  const Eigen::MatrixXd& P() const { return P_; }

 private:
  NavState x_;
  Eigen::MatrixXd P_ = Eigen::MatrixXd::Identity(kErrorStates, kErrorStates);
};

}  // namespace sf::ins
