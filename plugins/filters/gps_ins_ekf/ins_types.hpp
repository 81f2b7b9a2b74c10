#pragma once
// The GPS/INS EKF's state, inputs and noise model (docs/gps_ins_ekf.md, "The source
// model").
//
// Conventions (one place, used by every file of this filter):
// - q_nb: attitude quaternion, body FRD → NED (Hamilton, Eigen). The seed's A(q)
//   is C_bn = C_nbᵀ (NED → body).
// - p = (φ, λ, h): geodetic latitude, longitude (rad) and ellipsoidal height (m).
// - Error state Δx (21): [δα, δp, δv, δβ_g, δβ_a, δk_g, δk_a], with the attitude
//   error multiplicative in the body frame as in the seed: C_bn = (I − [δα×]) Ĉ_bn
//   (equivalently C_nb = Ĉ_nb (I + [δα×])). δp is in (rad, rad, m).
// - Gyro model ω̃ = (I + K_g) ω_ib + β_g + η_gv; accelerometer ã = (I + K_a) a_b + β_a + η_av;
//   K diagonal, stored as vectors k_g, k_a.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace sf::ins {

inline constexpr int kErrorStates = 21;
inline constexpr int kNoiseStates = 12;

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using ErrorVector = Eigen::Matrix<double, kErrorStates, 1>;
using ErrorMatrix = Eigen::Matrix<double, kErrorStates, kErrorStates>;

/// Offsets of each block in the error state.
enum Block : int { kAtt = 0, kPos = 3, kVel = 6, kBg = 9, kBa = 12, kKg = 15, kKa = 18 };

/// The full (22-element) navigation state.
struct NavState {
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();
  Vector3 p_llh = Vector3::Zero();  ///< φ (rad), λ (rad), h (m)
  Vector3 v_ned_mps = Vector3::Zero();
  Vector3 bias_gyro_rps = Vector3::Zero();    ///< β_g
  Vector3 bias_accel_mps2 = Vector3::Zero();  ///< β_a
  Vector3 scale_gyro = Vector3::Zero();       ///< diagonal of K_g
  Vector3 scale_accel = Vector3::Zero();      ///< diagonal of K_a

  Matrix3 C_nb() const { return q_nb.toRotationMatrix(); }
};

/// One IMU sample: measured angular rate (rad/s) and specific force (m/s²), body frame.
struct ImuInput {
  Vector3 omega_b_rps = Vector3::Zero();
  Vector3 f_b_mps2 = Vector3::Zero();
};

/// Spectral densities of the sensor noises (σ_gv, σ_gu, σ_av, σ_au of docs/gps_ins_ekf.md,
/// "IMU error model").
struct ImuNoise {
  double gyro_noise_rps_rthz = 1.0e-3;        ///< σ_gv: angle random walk, rad/s/√Hz
  double gyro_bias_walk_rps2_rthz = 1.0e-5;   ///< σ_gu: rad/s²/√Hz
  double accel_noise_mps2_rthz = 4.0e-3;      ///< σ_av: velocity random walk, m/s²/√Hz
  double accel_bias_walk_mps3_rthz = 1.0e-4;  ///< σ_au: m/s³/√Hz
};

/// [v×]: the cross-product matrix, [v×] w = v × w.
inline Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// The body-frame rotation-vector exponential as a quaternion (exact for any angle).
/// Below 0.05 rad (an IMU sample's rotation, or an update's correction) the half
/// angle's cosine and sin(x)/x come from their series to x⁶: the first term left
/// out, x⁸/8!, is under 4e-18 there, below double rounding, and no sin or cos is
/// called.
inline Eigen::Quaterniond quaternion_from_rotation_vector(const Vector3& theta) {
  const double angle_sq = theta.squaredNorm();
  if (angle_sq < 0.05 * 0.05) {
    const double x2 = 0.25 * angle_sq;  // (angle / 2)²
    const double cos_half = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
    const double sinc_half = 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0));
    const Vector3 v = 0.5 * sinc_half * theta;
    return Eigen::Quaterniond(cos_half, v.x(), v.y(), v.z());
  }
  const double angle = std::sqrt(angle_sq);
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

}  // namespace sf::ins
