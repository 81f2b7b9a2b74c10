#pragma once
// A generic linear Kalman filter over a fixed-size state (docs/gps_ins_ekf.md,
// "The linear Kalman filter"):
// predict with a transition matrix and process noise, update with any
// measurement model, covariance in Joseph form so it stays symmetric and
// positive semi-definite whatever rounding does.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace sf {

template <int N>
class KalmanFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  template <int M>
  struct Innovation {
    Eigen::Matrix<double, M, 1> nu;  ///< z − H x⁻
    Eigen::Matrix<double, M, M> S;   ///< H P⁻ Hᵀ + R
    double nis = 0;                  ///< νᵀ S⁻¹ ν, χ²(M) when the filter is consistent
    bool ok = false;                 ///< false when S is not positive definite
  };

  KalmanFilter() = default;
  KalmanFilter(const Vector& x, const Matrix& P) : x_(x), P_(P) {}

  /// x⁻ = Φ x⁺, P⁻ = Φ P⁺ Φᵀ + Q.
  void predict(const Matrix& Phi, const Matrix& Q) {
    x_ = Phi * x_;
    P_ = Phi * P_ * Phi.transpose() + Q;
    symmetrise();
  }

  /// The innovation of z = H x + v, v ~ N(0, R), without changing the state.
  template <int M>
  Innovation<M> innovation(const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, N>& H,
                           const Eigen::Matrix<double, M, M>& R) const {
    Innovation<M> in;
    in.nu = z - H * x_;
    in.S = H * P_ * H.transpose() + R;
    Eigen::LLT<Eigen::Matrix<double, M, M>> llt(in.S);
    in.ok = llt.info() == Eigen::Success;
    if (in.ok) in.nis = in.nu.dot(llt.solve(in.nu));
    return in;
  }

  /// K = P⁻ Hᵀ S⁻¹; x⁺ = x⁻ + K ν; P⁺ = (I − K H) P⁻ (I − K H)ᵀ + K R Kᵀ.
  template <int M>
  void update(const Innovation<M>& in, const Eigen::Matrix<double, M, N>& H, const Eigen::Matrix<double, M, M>& R) {
    const Eigen::Matrix<double, N, M> PHt = P_ * H.transpose();
    const Eigen::Matrix<double, N, M> K = in.S.llt().solve(PHt.transpose()).transpose();
    x_ += K * in.nu;
    const Matrix I_KH = Matrix::Identity() - K * H;
    P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
    symmetrise();
  }

  const Vector& x() const { return x_; }
  const Matrix& P() const { return P_; }
  void reset(const Vector& x, const Matrix& P) {
    x_ = x;
    P_ = P;
  }

 private:
  void symmetrise() { P_ = 0.5 * (P_ + P_.transpose()).eval(); }

  Vector x_ = Vector::Zero();
  Matrix P_ = Matrix::Identity();
};

}  // namespace sf
