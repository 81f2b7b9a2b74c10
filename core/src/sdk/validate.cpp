#include "sf/validate.hpp"

#include <cmath>

namespace sf {

namespace {

constexpr double kUnitQuaternionTolerance = 1e-6;

bool finite(double v) { return std::isfinite(v); }
template <class Derived>
bool finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}
bool in_range(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
bool heading(double deg) { return std::isfinite(deg) && deg >= 0.0 && deg < 360.0; }
bool sigma(double s) { return std::isfinite(s) && s > 0.0; }
// Variances on the diagonal: finite and not negative.
bool covariance(const Eigen::Matrix3d& cov) {
  return cov.allFinite() && (cov.diagonal().array() >= 0.0).all();
}

std::optional<std::string> check(const GnssFix& f) {
  if (!in_range(f.lat_deg, -90.0, 90.0)) return "GnssFix latitude not finite or outside [-90, 90]";
  if (!in_range(f.lon_deg, -180.0, 180.0)) return "GnssFix longitude not finite or outside [-180, 180]";
  if (!finite(f.height_m) || !finite(f.height_msl_m)) return "GnssFix height not finite";
  if (!finite(f.hdop) || f.hdop < 0.0) return "GnssFix HDOP not finite or negative";
  if (!covariance(f.cov_ned_m2)) return "GnssFix covariance not finite or with a negative variance";
  return std::nullopt;
}

std::optional<std::string> check(const GnssVelocity& v) {
  if (!finite(v.v_ned_mps) || !finite(v.speed_mps)) return "GnssVelocity not finite";
  if (!heading(v.course_deg)) return "GnssVelocity course not in [0, 360)";
  if (!covariance(v.cov_ned_m2ps2)) return "GnssVelocity covariance not finite or with a negative variance";
  return std::nullopt;
}

std::optional<std::string> check(const ImuSample& s) {
  if (!finite(s.f_b_mps2) || !finite(s.omega_b_rps)) return "ImuSample not finite";
  if (s.mag_b_gauss && !finite(*s.mag_b_gauss)) return "ImuSample magnetic field not finite";
  if (s.q_nb && (!finite(s.q_nb->coeffs()) || std::abs(s.q_nb->norm() - 1.0) > kUnitQuaternionTolerance))
    return "ImuSample orientation not a unit quaternion";
  return std::nullopt;
}

std::optional<std::string> check(const Attitude& a) {
  if (!heading(a.heading_true_deg)) return "Attitude heading not in [0, 360)";
  if (!sigma(a.sigma_heading_deg)) return "Attitude heading sigma not finite and positive";
  if ((a.roll_deg && !finite(*a.roll_deg)) || (a.pitch_deg && !finite(*a.pitch_deg)))
    return "Attitude roll or pitch not finite";
  if ((a.roll_deg || a.pitch_deg) && !sigma(a.sigma_roll_pitch_deg))
    return "Attitude roll/pitch sigma not finite and positive";
  return std::nullopt;
}

std::optional<std::string> check(const WaterQualitySample& w) {
  if (w.parameters.empty()) return "WaterQualitySample without parameters";
  for (const auto& p : w.parameters) {
    if (p.name.empty()) return "water-quality parameter without a name";
    if (!finite(p.value)) return "water-quality value of " + p.name + " not finite";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> contract_violation(const Measurement& m) {
  return std::visit([](const auto& data) { return check(data); }, m.data);
}

}  // namespace sf
