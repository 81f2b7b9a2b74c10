#pragma once
// Writes GGA and RMC sentences as a GPS receiver would.

#include <string>

#include <Eigen/Core>

#include "sf/measurement.hpp"

namespace sf::sim {

struct GpsEpoch {
  TimeNs t_ns = 0;
  double lat_deg = 0, lon_deg = 0;
  double height_msl_m = 0;
  double geoid_separation_m = 0;
  FixType fix = FixType::gps;
  int satellites = 10;
  double hdop = 1.0;
  double speed_mps = 0;
  double course_deg = 0;
};

std::string gga_sentence(const GpsEpoch& e, const std::string& talker = "GP");
std::string rmc_sentence(const GpsEpoch& e, const std::string& talker = "GP");
/// GST with the per-axis σ (north, east, down, m); the ellipse fields are left empty.
std::string gst_sentence(TimeNs t_ns, const Eigen::Vector3d& sigma_ned_m, const std::string& talker = "GP");
/// A GGA with fix quality 0 and no position, as receivers send without a fix.
std::string no_fix_gga(TimeNs t_ns, const std::string& talker = "GP");

}  // namespace sf::sim
