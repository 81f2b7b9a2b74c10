#include "measurement_models.hpp"

#include <cmath>

#include "navigation_equations.hpp"

namespace sf::ins {

Matrix3 metres_to_llh(const Vector3& p) {
  const EarthTerms e(p, Vector3::Zero());
  return Vector3(1.0 / e.M, 1.0 / (e.N * e.cos_lat), -1.0).asDiagonal();
}

Linearised<3> gps_position(const NavState& x, const Vector3& lever_b_m) {
  const EarthTerms e(x.p_llh, Vector3::Zero());
  const Matrix3 C_nb = x.C_nb();
  const Vector3 l_n = C_nb * lever_b_m;  // NED offset of the antenna
  const Matrix3 T = Vector3(1.0 / e.M, 1.0 / (e.N * e.cos_lat), -1.0).asDiagonal();
  Linearised<3> out;
  out.predicted = x.p_llh + T * l_n;
  out.H.setZero();
  // C_nb = Ĉ_nb (I + [δα×]) moves the antenna by −Ĉ_nb [l×] δα.
  out.H.block<3, 3>(0, kAtt) = -T * C_nb * skew(lever_b_m);
  // T depends on φ and h too (a second-order effect, kept so that H is exact).
  Matrix3 Hp = Matrix3::Identity();
  Hp(0, 0) += -l_n.x() * e.dM_dlat / (e.M * e.M);
  Hp(0, 2) += -l_n.x() / (e.M * e.M);
  Hp(1, 0) += l_n.y() * (e.N * e.sin_lat - e.dN_dlat * e.cos_lat) / (e.N * e.N * e.cos_lat * e.cos_lat);
  Hp(1, 2) += -l_n.y() / (e.N * e.N * e.cos_lat);
  out.H.block<3, 3>(0, kPos) = Hp;
  return out;
}

Linearised<3> gps_velocity(const NavState& x, const Vector3& omega_measured, const Vector3& lever_b_m) {
  const EarthTerms e(x.p_llh, x.v_ned_mps);
  const Matrix3 C_nb = x.C_nb();
  const Vector3 gain = Vector3::Ones() - x.scale_gyro;
  const Vector3 omega_ib = gain.cwiseProduct(omega_measured - x.bias_gyro_rps);
  const Vector3 omega_nb = omega_ib - C_nb.transpose() * e.omega_in_n;
  const Vector3 arm_rate_b = omega_nb.cross(lever_b_m);
  Linearised<3> out;
  out.predicted = x.v_ned_mps + C_nb * arm_rate_b;
  out.H.setZero();
  // Through C_nb: −Ĉ[(ω×l)×]δα; through ω_B/N = ω_B/I − C_bn ω_in: the C_bn factor
  // turns with δα too, adding Ĉ[l×][(C_bn ω_in)×]δα (tiny: Earth and transport rate).
  const Vector3 w_in_b = C_nb.transpose() * e.omega_in_n;
  out.H.block<3, 3>(0, kAtt) = -C_nb * skew(arm_rate_b) + C_nb * skew(lever_b_m) * skew(w_in_b);
  out.H.block<3, 3>(0, kVel).setIdentity();
  // δ(ω×l) = −[l×] δω with δω_B/I = −(I−K_g) δβ_g − diag(ω̃−β_g) δk_g.
  out.H.block<3, 3>(0, kBg) = C_nb * skew(lever_b_m) * gain.asDiagonal();
  out.H.block<3, 3>(0, kKg) = C_nb * skew(lever_b_m) * (omega_measured - x.bias_gyro_rps).asDiagonal();
  // ω_in depends on p and v (≈ 1e-7 of the velocity itself); kept for exactness.
  Matrix3 dwin_dp, dwin_dv;
  navigation_rate_partials(e, x.v_ned_mps, dwin_dp, dwin_dv);
  const Matrix3 arm = C_nb * skew(lever_b_m) * C_nb.transpose();
  out.H.block<3, 3>(0, kVel) += arm * dwin_dv;
  out.H.block<3, 3>(0, kPos) = arm * dwin_dp;
  return out;
}

Linearised<1> heading(const NavState& x, const Matrix3& C_bs) {
  const Matrix3 C_nb = x.C_nb();
  const Matrix3 D = C_nb * C_bs;  // sensor → NED
  Linearised<1> out;
  out.predicted(0) = std::atan2(D(1, 0), D(0, 0));
  // ψ = atan2(D10, D00); D = Ĉ(I+[δα×])C_bs changes D's first column by −Ĉ[c0×]δα,
  // c0 = C_bs's first column.
  const double n2 = D(0, 0) * D(0, 0) + D(1, 0) * D(1, 0);
  const Eigen::RowVector3d dpsi_dcol(-D(1, 0) / n2, D(0, 0) / n2, 0.0);
  out.H.setZero();
  out.H.block<1, 3>(0, kAtt) = -dpsi_dcol * C_nb * skew(C_bs.col(0));
  return out;
}

Linearised<3> magnetic_field(const NavState& x, const Vector3& m_n) {
  const Matrix3 C_bn = x.C_nb().transpose();
  Linearised<3> out;
  out.predicted = C_bn * m_n;
  out.H.setZero();
  // C_bn = (I − [δα×]) Ĉ_bn: h = Ĉm − δα × Ĉm = Ĉm + [(Ĉm)×] δα.
  out.H.block<3, 3>(0, kAtt) = skew(out.predicted);
  return out;
}

Linearised<2> water_velocity(const NavState& x, const Vector3& current_ned) {
  const Matrix3 C_bn = x.C_nb().transpose();
  const Vector3 u = C_bn * (x.v_ned_mps - current_ned);
  Linearised<2> out;
  out.predicted = u.head<2>();
  out.H.setZero();
  // As for the field: C_bn = (I − [δα×]) Ĉ_bn, so h = û + [û×] δα; and ∂h/∂v = Ĉ_bn.
  out.H.block<2, 3>(0, kAtt) = skew(u).topRows<2>();
  out.H.block<2, 3>(0, kVel) = C_bn.topRows<2>();
  return out;
}

Linearised<3> surface_motion(const NavState& x, const Vector3& current_ned) {
  const Linearised<2> through_water = water_velocity(x, current_ned);
  Linearised<3> out;
  out.predicted << x.p_llh.z(), x.v_ned_mps.z(), through_water.predicted.y();
  out.H.setZero();
  out.H(0, kPos + 2) = 1.0;  // the position error is in (φ, λ, h)
  out.H(1, kVel + 2) = 1.0;
  out.H.row(2) = through_water.H.row(1);
  return out;
}

Vector3 earth_field_ned(double declination, double inclination, double strength) {
  return strength * Vector3(std::cos(inclination) * std::cos(declination),
                            std::cos(inclination) * std::sin(declination), std::sin(inclination));
}

}  // namespace sf::ins
