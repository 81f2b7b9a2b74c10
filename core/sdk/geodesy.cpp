#include "sf/geodesy.hpp"

#include <cmath>

namespace sf::wgs84 {

double meridian_radius_m(double lat_rad) {
  const double s = std::sin(lat_rad);
  const double w = 1.0 - kEccentricitySq * s * s;
  return kSemiMajorAxis_m * (1.0 - kEccentricitySq) / (w * std::sqrt(w));
}

double prime_vertical_radius_m(double lat_rad) {
  const double s = std::sin(lat_rad);
  return kSemiMajorAxis_m / std::sqrt(1.0 - kEccentricitySq * s * s);
}

double normal_gravity_mps2(double lat_rad, double height_m) {
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  const double s2_2 = std::sin(2.0 * lat_rad) * std::sin(2.0 * lat_rad);
  return 9.780327 * (1.0 + 5.3024e-3 * s2 - 5.8e-6 * s2_2) - (3.0877e-6 - 4.4e-9 * s2) * height_m +
         7.2e-14 * height_m * height_m;
}

Eigen::Vector3d ecef_from_lla(const Eigen::Vector3d& lla) {
  const double lat = lla.x(), lon = lla.y(), h = lla.z();
  const double rn = prime_vertical_radius_m(lat);
  return {(rn + h) * std::cos(lat) * std::cos(lon), (rn + h) * std::cos(lat) * std::sin(lon),
          (rn * (1.0 - kEccentricitySq) + h) * std::sin(lat)};
}

Eigen::Vector3d lla_from_ecef(const Eigen::Vector3d& ecef_m) {
  const double x = ecef_m.x(), y = ecef_m.y(), z = ecef_m.z();
  const double b = kSemiMajorAxis_m * (1.0 - kFlattening);
  const double ep2 = (kSemiMajorAxis_m * kSemiMajorAxis_m - b * b) / (b * b);
  const double p = std::hypot(x, y);
  const double lon = std::atan2(y, x);
  // Bowring's parametric-latitude start, then refine lat with the exact relation
  // tan φ = (z + e² R_N sin φ) / p; two iterations reach < 1e-12 rad near the surface.
  const double theta = std::atan2(z * kSemiMajorAxis_m, p * b);
  double lat = std::atan2(z + ep2 * b * std::pow(std::sin(theta), 3),
                          p - kEccentricitySq * kSemiMajorAxis_m * std::pow(std::cos(theta), 3));
  for (int i = 0; i < 2; ++i) {
    const double rn = prime_vertical_radius_m(lat);
    lat = std::atan2(z + kEccentricitySq * rn * std::sin(lat), p);
  }
  const double rn = prime_vertical_radius_m(lat);
  // Height from whichever of p and z is better conditioned at this latitude.
  const double h =
      std::abs(std::cos(lat)) > 1e-3 ? p / std::cos(lat) - rn : z / std::sin(lat) - rn * (1.0 - kEccentricitySq);
  return {lat, lon, h};
}

Eigen::Matrix3d C_ne(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d C;
  C << -sl * co, -sl * so, cl,  //
      -so, co, 0.0,             //
      -cl * co, -cl * so, -sl;
  return C;
}

}  // namespace sf::wgs84

namespace sf {

LocalTangentPlane::LocalTangentPlane(double lat0_deg, double lon0_deg, double h0_m)
    : lat0_deg_(lat0_deg),
      lon0_deg_(lon0_deg),
      h0_m_(h0_m),
      origin_ecef_m_(wgs84::ecef_from_lla({deg_to_rad(lat0_deg), deg_to_rad(lon0_deg), h0_m})),
      C_ne_(wgs84::C_ne(deg_to_rad(lat0_deg), deg_to_rad(lon0_deg))) {}

Eigen::Vector3d LocalTangentPlane::ned_from_lla_deg(double lat_deg, double lon_deg, double h_m) const {
  const Eigen::Vector3d ecef = wgs84::ecef_from_lla({deg_to_rad(lat_deg), deg_to_rad(lon_deg), h_m});
  return C_ne_ * (ecef - origin_ecef_m_);
}

Eigen::Vector3d LocalTangentPlane::lla_deg_from_ned(const Eigen::Vector3d& ned_m) const {
  const Eigen::Vector3d lla = wgs84::lla_from_ecef(origin_ecef_m_ + C_ne_.transpose() * ned_m);
  return {rad_to_deg(lla.x()), rad_to_deg(lla.y()), lla.z()};
}

}  // namespace sf
