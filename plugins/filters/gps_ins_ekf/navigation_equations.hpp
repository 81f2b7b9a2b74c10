#pragma once
// The continuous-time navigation equations of docs/gps_ins_ekf.md ("Propagation",
// "Error dynamics") and their exact linearisation: ẋ = f(x, u) for the full state and
// Δẋ = F Δx + G w for the error.

#include "ins_types.hpp"

namespace sf::ins {

/// Geometry at a position, reused by every term that needs it.
struct EarthTerms {
  double sin_lat, cos_lat, tan_lat;
  double M, N;  ///< R_φ + h, R_N + h
  double dM_dlat, dN_dlat;
  double gravity_mps2, dg_dlat, dg_dh;
  Vector3 omega_ie_n;  ///< Earth rate in NED
  Vector3 omega_en_n;  ///< transport rate in NED
  Vector3 omega_in_n;  ///< ω_N/I = ω_ie + ω_en (docs/gps_ins_ekf.md, "Propagation")

  EarthTerms(const Vector3& p_llh, const Vector3& v_ned_mps);
};

/// ∂ω_N/I/∂p and ∂ω_N/I/∂v at a position and velocity (ω_N/I = [ω_e cosφ + v_E/N,
/// −v_N/M, −ω_e sinφ − v_E tanφ/N]).
void navigation_rate_partials(const EarthTerms& e, const Vector3& v_ned_mps, Matrix3& dwin_dp, Matrix3& dwin_dv);

/// Corrected IMU quantities: ω̂_B/I = (I − K_g)(ω̃ − β_g), â_B = (I − K_a)(ã − β_a).
struct CorrectedImu {
  Vector3 omega_ib_b;
  Vector3 f_b;
};
CorrectedImu correct(const NavState& x, const ImuInput& u);

/// Rates of the full state (the quaternion's as the body rate ω_B/N it implies).
struct StateRates {
  Vector3 omega_nb_b;  ///< ω̂_B/N = ω̂_B/I − A(q) ω_N/I
  Vector3 p_dot;       ///< (φ̇, λ̇, ḣ)
  Vector3 v_dot;       ///< NED acceleration
};
StateRates state_rates(const NavState& x, const ImuInput& u);

/// The 21×21 F and 21×12 G of Δẋ = F Δx + G w, w = [η_gv, η_gu, η_av, η_au].
/// F11 is −[ω̂_B/I ×]: the seed's −[ω̂_B/N ×] omits the −[(A ω_N/I)×] term that the
/// rotation of the navigation frame adds (derived in gps_ins_ekf.md; the numerical
/// Jacobian test checks every block, this one included).
void error_dynamics(const NavState& x, const ImuInput& u, ErrorMatrix& F,
                    Eigen::Matrix<double, kErrorStates, kNoiseStates>& G);

/// The covariance of [position error NED (m), velocity NED, attitude error ψ in NED]
/// from the error covariance P: J P₉ Jᵀ with J = T⁻¹ on δp (T: metres → (φ, λ, h),
/// diagonal), I on δv and C_nb on δα (ψ = C_nb δα), computed block by block.
Eigen::Matrix<double, 9, 9> navigation_covariance(const NavState& x, const ErrorMatrix& P);
/// Applies an error estimate to a state (x ⊕ Δx): the seed's update of table 3.4,
/// with the quaternion rotated exactly by δα (then it is unit by construction).
NavState apply_error(const NavState& x, const ErrorVector& dx);

/// The error between two states (x ⊖ x̂), the inverse of apply_error.
ErrorVector state_difference(const NavState& x, const NavState& x_hat);

}  // namespace sf::ins
