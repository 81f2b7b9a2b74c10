#pragma once
/// @file
/// WGS-84 geodesy: radii of curvature, normal gravity, and conversions between
/// geodetic coordinates, ECEF and a local tangent plane. Angles in radians unless
/// a name says `_deg`; heights above the ellipsoid.

#include <Eigen/Core>

namespace sf::wgs84 {

inline constexpr double kSemiMajorAxis_m = 6378137.0;
inline constexpr double kFlattening = 1.0 / 298.257223563;
inline constexpr double kEccentricitySq = kFlattening * (2.0 - kFlattening);
inline constexpr double kEarthRate_rps = 7.292115e-5;

/// Meridian radius of curvature R_φ (docs/gps_ins_ekf.md, "Earth model").
double meridian_radius_m(double lat_rad);
/// Prime-vertical radius of curvature R_N (docs/gps_ins_ekf.md, "Earth model").
double prime_vertical_radius_m(double lat_rad);
/// Normal gravity magnitude at latitude and ellipsoidal height (docs/gps_ins_ekf.md,
/// "Earth model").
double normal_gravity_mps2(double lat_rad, double height_m);

/// Geodetic (lat, lon, h) → Earth-centred Earth-fixed, metres.
Eigen::Vector3d ecef_from_lla(const Eigen::Vector3d& lla);
/// ECEF → geodetic (lat, lon, h), exact to well under a millimetre (Bowring's
/// formula with two fixed-point refinements).
Eigen::Vector3d lla_from_ecef(const Eigen::Vector3d& ecef_m);
/// C_ne: takes a vector from ECEF into the NED frame at (lat, lon).
Eigen::Matrix3d C_ne(double lat_rad, double lon_rad);

}  // namespace sf::wgs84

namespace sf {

inline constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

/// A local north-east-down tangent plane at a fixed origin, exact on the ellipsoid
/// (through ECEF), so that it stays correct kilometres from the origin.
class LocalTangentPlane {
 public:
  LocalTangentPlane(double lat0_deg, double lon0_deg, double h0_m);

  Eigen::Vector3d ned_from_lla_deg(double lat_deg, double lon_deg, double h_m) const;
  /// Returns (lat_deg, lon_deg, h_m).
  Eigen::Vector3d lla_deg_from_ned(const Eigen::Vector3d& ned_m) const;

  double lat0_deg() const { return lat0_deg_; }
  double lon0_deg() const { return lon0_deg_; }
  double h0_m() const { return h0_m_; }

 private:
  double lat0_deg_, lon0_deg_, h0_m_;
  Eigen::Vector3d origin_ecef_m_;
  Eigen::Matrix3d C_ne_;  ///< ECEF → NED
};

}  // namespace sf
