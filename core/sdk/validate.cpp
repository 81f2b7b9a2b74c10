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
bool covariance(const Eigen::Matrix3d& cov) { return cov.allFinite() && (cov.diagonal().array() >= 0.0).all(); }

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

std::optional<std::string> check(const DepthSounding& d) {
  if (!finite(d.depth_m) || d.depth_m < 0.0) return "DepthSounding depth not finite or negative";
  if (!sigma(d.sigma_m)) return "DepthSounding sigma not finite and positive";
  if (d.draft_m && !finite(*d.draft_m)) return "DepthSounding draft not finite";
  return std::nullopt;
}

std::optional<std::string> check(const WaterSpeed& w) {
  if (!finite(w.forward_mps) || (w.starboard_mps && !finite(*w.starboard_mps))) return "WaterSpeed not finite";
  if (!sigma(w.sigma_mps)) return "WaterSpeed sigma not finite and positive";
  if (w.heading_true_deg && !heading(*w.heading_true_deg)) return "WaterSpeed heading not in [0, 360)";
  return std::nullopt;
}

std::optional<std::string> check(const WaterCurrent& c) {
  if (!finite(c.v_ned_mps)) return "WaterCurrent velocity not finite";
  if (!covariance(c.cov_ned_m2ps2)) return "WaterCurrent covariance not finite or with a negative variance";
  if (c.depth_m && (!finite(*c.depth_m) || *c.depth_m < 0.0)) return "WaterCurrent depth not finite or negative";
  return std::nullopt;
}

bool quantity_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] < 'a' || name[0] > 'z') return false;
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

std::optional<std::string> check(const Quantity& q) {
  if (!quantity_name(q.name))
    return "Quantity name '" + q.name.substr(0, 64) + "' is not 1-64 of [a-z0-9_] starting with a letter";
  if (q.unit.size() > 32) return "Quantity " + q.name + " unit longer than 32 characters";
  if (q.values.empty() || q.values.size() > kMaxQuantityValues)
    return "Quantity " + q.name + " has " + std::to_string(q.values.size()) + " values, not 1 to " +
           std::to_string(kMaxQuantityValues);
  for (const double v : q.values)
    if (!finite(v)) return "Quantity " + q.name + " value not finite";
  if (!q.sigmas.empty() && q.sigmas.size() != q.values.size())
    return "Quantity " + q.name + " has " + std::to_string(q.sigmas.size()) + " sigmas for " +
           std::to_string(q.values.size()) + " values";
  for (const double s : q.sigmas)
    if (!sigma(s)) return "Quantity " + q.name + " sigma not finite and positive";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> contract_violation(const Measurement& m) {
  return std::visit([](const auto& data) { return check(data); }, m.data);
}

}  // namespace sf
