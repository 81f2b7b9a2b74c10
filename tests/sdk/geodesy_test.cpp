// Our WGS-84 code against GeographicLib, an independent implementation.

#include <gtest/gtest.h>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/NormalGravity.hpp>

#include <random>

#include "sf/geodesy.hpp"

namespace sf {
namespace {

TEST(Geodesy, RadiiAtTheEquatorAndPole) {
  const double a = wgs84::kSemiMajorAxis_m, e2 = wgs84::kEccentricitySq;
  EXPECT_NEAR(wgs84::prime_vertical_radius_m(0), a, 1e-6);
  EXPECT_NEAR(wgs84::meridian_radius_m(0), a * (1 - e2), 1e-6);
  // At the pole both radii equal a / sqrt(1 − e²).
  EXPECT_NEAR(wgs84::prime_vertical_radius_m(kPi / 2), a / std::sqrt(1 - e2), 1e-6);
  EXPECT_NEAR(wgs84::meridian_radius_m(kPi / 2), a / std::sqrt(1 - e2), 1e-6);
}

TEST(Geodesy, EcefRoundTripAgreesWithGeographicLib) {
  const GeographicLib::Geocentric& reference = GeographicLib::Geocentric::WGS84();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lat(-89.9, 89.9), lon(-180, 180), h(-500, 10000);
  for (int i = 0; i < 1000; ++i) {
    const double la = lat(rng), lo = lon(rng), hh = h(rng);
    double X, Y, Z;
    reference.Forward(la, lo, hh, X, Y, Z);
    const Eigen::Vector3d ecef = wgs84::ecef_from_lla({deg_to_rad(la), deg_to_rad(lo), hh});
    EXPECT_NEAR((ecef - Eigen::Vector3d(X, Y, Z)).norm(), 0.0, 1e-6);
    const Eigen::Vector3d back = wgs84::lla_from_ecef(ecef);
    // 1e-11 rad ≈ 0.06 mm on the ground.
    EXPECT_NEAR(back.x(), deg_to_rad(la), 1e-11);
    EXPECT_NEAR(std::remainder(back.y() - deg_to_rad(lo), 2 * kPi), 0.0, 1e-11);
    EXPECT_NEAR(back.z(), hh, 1e-4);
  }
}

TEST(Geodesy, TangentPlaneAgreesWithGeographicLibLocalCartesian) {
  const double lat0 = 46.49, lon0 = 6.62, h0 = 421.5;
  const LocalTangentPlane plane(lat0, lon0, h0);
  const GeographicLib::LocalCartesian reference(lat0, lon0, h0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.05, 0.05), dh(-50, 50);  // ±5 km
  for (int i = 0; i < 500; ++i) {
    const double lat = lat0 + d(rng), lon = lon0 + d(rng), h = h0 + dh(rng);
    double e, n, u;
    reference.Forward(lat, lon, h, e, n, u);
    const Eigen::Vector3d ned = plane.ned_from_lla_deg(lat, lon, h);
    EXPECT_NEAR(ned.x(), n, 1e-6);
    EXPECT_NEAR(ned.y(), e, 1e-6);
    EXPECT_NEAR(ned.z(), -u, 1e-6);
    const Eigen::Vector3d lla = plane.lla_deg_from_ned(ned);
    EXPECT_NEAR(lla.x(), lat, 1e-10);
    EXPECT_NEAR(lla.y(), lon, 1e-10);
    EXPECT_NEAR(lla.z(), h, 1e-5);
  }
}

TEST(Geodesy, NormalGravityMatchesSomiglianaToItsSeriesAccuracy) {
  // The seed's series truncates Somigliana's closed form; its 5-significant-digit
  // coefficients leave errors near 1e-6 m/s² at the surface.
  const GeographicLib::NormalGravity& reference = GeographicLib::NormalGravity::WGS84();
  for (double lat = -90; lat <= 90; lat += 5) {
    EXPECT_NEAR(wgs84::normal_gravity_mps2(deg_to_rad(lat), 0.0), reference.SurfaceGravity(lat), 2e-5)
        << "latitude " << lat;
  }
  // Free-air gradient ≈ −3.086e-6 s⁻² near the surface.
  const double g0 = wgs84::normal_gravity_mps2(deg_to_rad(45), 0);
  const double g1000 = wgs84::normal_gravity_mps2(deg_to_rad(45), 1000);
  double gamma_y, gamma_z;  // northward and upward components; Gravity() returns the potential
  reference.Gravity(45, 1000, gamma_y, gamma_z);
  EXPECT_NEAR(g1000, std::hypot(gamma_y, gamma_z), 2e-5);
  EXPECT_LT(g1000, g0);
}

}  // namespace
}  // namespace sf
