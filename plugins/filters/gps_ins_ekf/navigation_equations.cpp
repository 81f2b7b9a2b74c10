#include "navigation_equations.hpp"

#include <cmath>

#include "sf/geodesy.hpp"

namespace sf::ins {

namespace {

// Normal gravity (docs/gps_ins_ekf.md, "Earth model") and its partial derivatives.
constexpr double kG0 = 9.780327, kG1 = 5.3024e-3, kG2 = 5.8e-6;
constexpr double kH1 = 3.0877e-6, kH2 = 4.4e-9, kH3 = 7.2e-14;

}  // namespace

EarthTerms::EarthTerms(const Vector3& p, const Vector3& v) {
  const double lat = p.x(), h = p.z();
  sin_lat = std::sin(lat);
  cos_lat = std::cos(lat);
  tan_lat = sin_lat / cos_lat;
  const double e2 = wgs84::kEccentricitySq;
  const double w = 1.0 - e2 * sin_lat * sin_lat;
  const double r_n = wgs84::kSemiMajorAxis_m / std::sqrt(w);
  const double r_m = wgs84::kSemiMajorAxis_m * (1.0 - e2) / (w * std::sqrt(w));
  M = r_m + h;
  N = r_n + h;
  // d/dφ of R_N = a w^{-1/2} and R_φ = a(1−e²) w^{-3/2}, with dw/dφ = −2e² sinφ cosφ.
  dN_dlat = r_n * e2 * sin_lat * cos_lat / w;
  dM_dlat = 3.0 * r_m * e2 * sin_lat * cos_lat / w;

  const double s2 = sin_lat * sin_lat;
  // Double angles from sinφ and cosφ: two calls to sin fewer, in a function the
  // mean's integration calls twice per IMU sample.
  const double sin_2lat = 2.0 * sin_lat * cos_lat;
  const double sin_4lat = 2.0 * sin_2lat * (cos_lat * cos_lat - s2);
  gravity_mps2 = kG0 * (1.0 + kG1 * s2 - kG2 * sin_2lat * sin_2lat) - (kH1 - kH2 * s2) * h + kH3 * h * h;
  dg_dlat = kG0 * (kG1 * sin_2lat - 2.0 * kG2 * sin_4lat) + kH2 * sin_2lat * h;
  dg_dh = -(kH1 - kH2 * s2) + 2.0 * kH3 * h;

  const double we = wgs84::kEarthRate_rps;
  omega_ie_n = {we * cos_lat, 0.0, -we * sin_lat};
  omega_en_n = {v.y() / N, -v.x() / M, -v.y() * tan_lat / N};
  omega_in_n = omega_ie_n + omega_en_n;
}

void navigation_rate_partials(const EarthTerms& e, const Vector3& v, Matrix3& dwin_dp, Matrix3& dwin_dv) {
  const double vn = v.x(), ve = v.y(), N = e.N, M = e.M, we = wgs84::kEarthRate_rps;
  dwin_dp.setZero();
  dwin_dv.setZero();
  dwin_dp(0, 0) = -we * e.sin_lat - ve * e.dN_dlat / (N * N);
  dwin_dp(0, 2) = -ve / (N * N);
  dwin_dp(1, 0) = vn * e.dM_dlat / (M * M);
  dwin_dp(1, 2) = vn / (M * M);
  dwin_dp(2, 0) = -we * e.cos_lat - ve * (1.0 / (e.cos_lat * e.cos_lat * N) - e.tan_lat * e.dN_dlat / (N * N));
  dwin_dp(2, 2) = ve * e.tan_lat / (N * N);
  dwin_dv(0, 1) = 1.0 / N;
  dwin_dv(1, 0) = -1.0 / M;
  dwin_dv(2, 1) = -e.tan_lat / N;
}

CorrectedImu correct(const NavState& x, const ImuInput& u) {
  // (I + K)⁻¹ ≈ I − K for the small scale factors (docs/gps_ins_ekf.md, "IMU error model").
  return {(Vector3::Ones() - x.scale_gyro).cwiseProduct(u.omega_b_rps - x.bias_gyro_rps),
          (Vector3::Ones() - x.scale_accel).cwiseProduct(u.f_b_mps2 - x.bias_accel_mps2)};
}

StateRates state_rates(const NavState& x, const ImuInput& u) {
  const EarthTerms e(x.p_llh, x.v_ned_mps);
  const CorrectedImu c = correct(x, u);
  const Matrix3 C_nb = x.C_nb();
  const Vector3& v = x.v_ned_mps;
  StateRates r;
  r.omega_nb_b = c.omega_ib_b - C_nb.transpose() * e.omega_in_n;
  r.p_dot = {v.x() / e.M, v.y() / (e.N * e.cos_lat), -v.z()};
  const Vector3 a_n = C_nb * c.f_b;
  const double we = wgs84::kEarthRate_rps;
  const double ve_over_ncos = v.y() / (e.N * e.cos_lat);
  r.v_dot.x() = -(ve_over_ncos + 2 * we) * v.y() * e.sin_lat + v.x() * v.z() / e.M + a_n.x();
  r.v_dot.y() =
      (ve_over_ncos + 2 * we) * v.x() * e.sin_lat + v.y() * v.z() / e.N + 2 * we * v.z() * e.cos_lat + a_n.y();
  r.v_dot.z() = -v.y() * v.y() / e.N - v.x() * v.x() / e.M - 2 * we * v.y() * e.cos_lat + e.gravity_mps2 + a_n.z();
  return r;
}

void error_dynamics(const NavState& x, const ImuInput& u, ErrorMatrix& F,
                    Eigen::Matrix<double, kErrorStates, kNoiseStates>& G) {
  const EarthTerms e(x.p_llh, x.v_ned_mps);
  const CorrectedImu c = correct(x, u);
  const Matrix3 C_nb = x.C_nb();
  const Matrix3 A = C_nb.transpose();  // the seed's A(q): NED → body
  const Vector3& v = x.v_ned_mps;
  const double vn = v.x(), ve = v.y(), vd = v.z();
  const double s = e.sin_lat, co = e.cos_lat, t = e.tan_lat, M = e.M, N = e.N;
  const double dM = e.dM_dlat, dN = e.dN_dlat;
  const double we = wgs84::kEarthRate_rps;
  const double sec2 = 1.0 / (co * co);  // d tanφ / dφ

  F.setZero();
  G.setZero();

  Matrix3 dwin_dp, dwin_dv;
  navigation_rate_partials(e, v, dwin_dp, dwin_dv);

  // Attitude row (derivation: δα̇ = −[ω̂_B/N×]δα − [(A ω_N/I)×]δα + δω_B/I − A δω_N/I).
  const Vector3 omega_nb = c.omega_ib_b - A * e.omega_in_n;
  F.block<3, 3>(kAtt, kAtt) = -skew(omega_nb) - skew(A * e.omega_in_n);
  F.block<3, 3>(kAtt, kPos) = -A * dwin_dp;
  F.block<3, 3>(kAtt, kVel) = -A * dwin_dv;
  F.block<3, 3>(kAtt, kBg) = -(Vector3::Ones() - x.scale_gyro).asDiagonal().toDenseMatrix();
  F.block<3, 3>(kAtt, kKg) = -(u.omega_b_rps - x.bias_gyro_rps).asDiagonal().toDenseMatrix();

  // Position row: ṗ = [v_N/M, v_E/(N cosφ), −v_D].
  F(kPos + 0, kPos + 0) = -vn * dM / (M * M);
  F(kPos + 0, kPos + 2) = -vn / (M * M);
  F(kPos + 1, kPos + 0) = ve * (N * s - dN * co) / (N * N * co * co);
  F(kPos + 1, kPos + 2) = -ve / (N * N * co);
  F(kPos + 0, kVel + 0) = 1.0 / M;
  F(kPos + 1, kVel + 1) = 1.0 / (N * co);
  F(kPos + 2, kVel + 2) = -1.0;

  // Velocity row: v̇ = Aᵀ â_B + (Coriolis, transport and gravity terms of the seed).
  F.block<3, 3>(kVel, kAtt) = -C_nb * skew(c.f_b);
  const double dtan_over_n = sec2 / N - t * dN / (N * N);  // d(tanφ/N)/dφ
  F(kVel + 0, kPos + 0) = -ve * ve * dtan_over_n - 2 * we * co * ve - vn * vd * dM / (M * M);
  F(kVel + 0, kPos + 2) = ve * ve * t / (N * N) - vn * vd / (M * M);
  F(kVel + 1, kPos + 0) = ve * vn * dtan_over_n + 2 * we * co * vn - ve * vd * dN / (N * N) - 2 * we * s * vd;
  F(kVel + 1, kPos + 2) = -ve * vn * t / (N * N) - ve * vd / (N * N);
  F(kVel + 2, kPos + 0) = ve * ve * dN / (N * N) + vn * vn * dM / (M * M) + 2 * we * s * ve + e.dg_dlat;
  F(kVel + 2, kPos + 2) = ve * ve / (N * N) + vn * vn / (M * M) + e.dg_dh;
  F(kVel + 0, kVel + 0) = vd / M;
  F(kVel + 0, kVel + 1) = -2 * ve * t / N - 2 * we * s;
  F(kVel + 0, kVel + 2) = vn / M;
  F(kVel + 1, kVel + 0) = ve * t / N + 2 * we * s;
  F(kVel + 1, kVel + 1) = vn * t / N + vd / N;
  F(kVel + 1, kVel + 2) = ve / N + 2 * we * co;
  F(kVel + 2, kVel + 0) = -2 * vn / M;
  F(kVel + 2, kVel + 1) = -2 * ve / N - 2 * we * co;
  F.block<3, 3>(kVel, kBa) = -C_nb * (Vector3::Ones() - x.scale_accel).asDiagonal();
  F.block<3, 3>(kVel, kKa) = -C_nb * (u.f_b_mps2 - x.bias_accel_mps2).asDiagonal();

  // Noise inputs (docs/gps_ins_ekf.md, "Error dynamics").
  G.block<3, 3>(kAtt, 0) = -(Vector3::Ones() - x.scale_gyro).asDiagonal().toDenseMatrix();
  G.block<3, 3>(kBg, 3).setIdentity();
  G.block<3, 3>(kVel, 6) = -C_nb * (Vector3::Ones() - x.scale_accel).asDiagonal();
  G.block<3, 3>(kBa, 9).setIdentity();
}

Eigen::Matrix<double, 9, 9> navigation_covariance(const NavState& x, const ErrorMatrix& P) {
  const EarthTerms e(x.p_llh, Vector3::Zero());
  const Vector3 metres_per_llh(e.M, e.N * e.cos_lat, -1.0);  // T⁻¹'s diagonal
  const auto D = metres_per_llh.asDiagonal();
  const Matrix3 C = x.C_nb();
  const Matrix3 P_pa_Ct = P.block<3, 3>(kPos, kAtt) * C.transpose();
  const Matrix3 P_va_Ct = P.block<3, 3>(kVel, kAtt) * C.transpose();
  Eigen::Matrix<double, 9, 9> cov;
  // The two products below are symmetric but for rounding; a published covariance
  // is exactly so.
  const Matrix3 pos = D * P.block<3, 3>(kPos, kPos) * D;
  cov.block<3, 3>(0, 0) = 0.5 * (pos + pos.transpose());
  cov.block<3, 3>(0, 3) = D * P.block<3, 3>(kPos, kVel);
  cov.block<3, 3>(0, 6) = D * P_pa_Ct;
  cov.block<3, 3>(3, 3) = P.block<3, 3>(kVel, kVel);
  cov.block<3, 3>(3, 6) = P_va_Ct;
  const Matrix3 att = C * P.block<3, 3>(kAtt, kAtt) * C.transpose();
  cov.block<3, 3>(6, 6) = 0.5 * (att + att.transpose());
  cov.block<3, 3>(3, 0) = cov.block<3, 3>(0, 3).transpose();
  cov.block<3, 3>(6, 0) = cov.block<3, 3>(0, 6).transpose();
  cov.block<3, 3>(6, 3) = cov.block<3, 3>(3, 6).transpose();
  return cov;
}

NavState apply_error(const NavState& x, const ErrorVector& dx) {
  NavState out = x;
  // C_nb⁺ = Ĉ_nb Exp([δα×]): the seed's q̂ + ½Ξ(q̂)δα, without its first-order error.
  out.q_nb = (x.q_nb * quaternion_from_rotation_vector(dx.segment<3>(kAtt))).normalized();
  out.p_llh += dx.segment<3>(kPos);
  out.v_ned_mps += dx.segment<3>(kVel);
  out.bias_gyro_rps += dx.segment<3>(kBg);
  out.bias_accel_mps2 += dx.segment<3>(kBa);
  out.scale_gyro += dx.segment<3>(kKg);
  out.scale_accel += dx.segment<3>(kKa);
  return out;
}

ErrorVector state_difference(const NavState& x, const NavState& x_hat) {
  ErrorVector dx;
  // δα: the rotation vector of Ĉ_nbᵀ C_nb.
  const Eigen::AngleAxisd aa(x_hat.q_nb.conjugate() * x.q_nb);
  dx.segment<3>(kAtt) = aa.angle() * aa.axis();
  dx.segment<3>(kPos) = x.p_llh - x_hat.p_llh;
  dx.segment<3>(kVel) = x.v_ned_mps - x_hat.v_ned_mps;
  dx.segment<3>(kBg) = x.bias_gyro_rps - x_hat.bias_gyro_rps;
  dx.segment<3>(kBa) = x.bias_accel_mps2 - x_hat.bias_accel_mps2;
  dx.segment<3>(kKg) = x.scale_gyro - x_hat.scale_gyro;
  dx.segment<3>(kKa) = x.scale_accel - x_hat.scale_accel;
  return dx;
}

}  // namespace sf::ins
