#pragma once
// Measurement models of the GPS/INS EKF: the predicted measurement h(x̂) and its
// Jacobian H = ∂h/∂Δx for each aiding source. Each is checked against a
// central-difference Jacobian in the tests.

#include "ins_types.hpp"

namespace sf::ins {

template <int M>
struct Linearised {
  Eigen::Matrix<double, M, 1> predicted;
  Eigen::Matrix<double, M, kErrorStates> H;
};

/// Converts NED metres into (φ, λ, h) increments at a position:
/// T = diag(1/(R_φ+h), 1/((R_N+h) cos φ), −1) (docs/gps_ins_ekf.md, "GPS update").
Matrix3 metres_to_llh(const Vector3& p_llh);

/// The antenna position (φ, λ, h) of a GPS whose antenna sits at lever_b_m in the body
/// frame: p + T(p) C_nb l_b.
Linearised<3> gps_position(const NavState& x, const Vector3& lever_b_m);

/// The antenna velocity (NED) v + C_nb (ω_B/N × l_b), with ω_B/N from the last
/// gyro sample (bias- and scale-corrected, minus the navigation frame's rate).
Linearised<3> gps_velocity(const NavState& x, const Vector3& omega_ib_measured_b, const Vector3& lever_b_m);

/// Heading (rad, true) of the sensor's x axis: yaw of C_nb C_bs.
Linearised<1> heading(const NavState& x, const Matrix3& C_bs);

/// The Earth's field in the body frame, C_bn m_n (any unit, as m_n).
Linearised<3> magnetic_field(const NavState& x, const Vector3& m_n);

/// A speed log's reading: the velocity through the water in the body frame, its
/// forward and starboard components, C_bn (v − c) for a current c (NED).
Linearised<2> water_velocity(const NavState& x, const Vector3& current_ned);

/// A surface vessel's constrained quantities (vessel_constraints.hpp): the
/// height h, the vertical velocity v_D, and the velocity across the bow through
/// a current c (NED), (C_bn (v − c))_y.
Linearised<3> surface_motion(const NavState& x, const Vector3& current_ned);

/// The Earth's field in NED from declination (E positive), inclination (down
/// positive) and total intensity.
Vector3 earth_field_ned(double declination_rad, double inclination_rad, double strength);

}  // namespace sf::ins
