#include "sim/nmea_writer.hpp"

#include <cmath>

#include <fmt/format.h>

#include "sf/nmea.hpp"

namespace sf::sim {

namespace {

struct Clock {
  int hh, mm;
  double ss;
  int day, month, year;
};

Clock split(TimeNs t) {
  const std::string iso = format_iso8601(t);  // YYYY-MM-DDThh:mm:ss.nnnnnnnnnZ
  Clock c;
  c.year = std::stoi(iso.substr(0, 4));
  c.month = std::stoi(iso.substr(5, 2));
  c.day = std::stoi(iso.substr(8, 2));
  c.hh = std::stoi(iso.substr(11, 2));
  c.mm = std::stoi(iso.substr(14, 2));
  c.ss = std::stod(iso.substr(17, 12));
  return c;
}

// ddmm.mmmmmm with the hemisphere letter; 6 decimals of minutes ≈ 2 mm.
std::string angle(double deg, int degree_digits, char positive, char negative) {
  const double a = std::abs(deg);
  int d = static_cast<int>(a);
  double minutes = (a - d) * 60.0;
  if (minutes >= 59.9999995) {  // would print as 60.000000
    minutes = 0;
    ++d;
  }
  return fmt::format("{:0{}d}{:09.6f},{}", d, degree_digits, minutes, deg >= 0 ? positive : negative);
}

}  // namespace

std::string gga_sentence(const GpsEpoch& e, const std::string& talker) {
  const Clock c = split(e.t_ns);
  return nmea::with_checksum(fmt::format("{}GGA,{:02d}{:02d}{:05.2f},{},{},{},{:02d},{:.2f},{:.3f},M,{:.3f},M,,",
                                         talker, c.hh, c.mm, c.ss, angle(e.lat_deg, 2, 'N', 'S'),
                                         angle(e.lon_deg, 3, 'E', 'W'), static_cast<int>(e.fix), e.satellites, e.hdop,
                                         e.height_msl_m, e.geoid_separation_m));
}

std::string rmc_sentence(const GpsEpoch& e, const std::string& talker) {
  const Clock c = split(e.t_ns);
  const double knots = e.speed_mps * 3600.0 / 1852.0;
  return nmea::with_checksum(fmt::format(
      "{}RMC,{:02d}{:02d}{:05.2f},A,{},{},{:.3f},{:.2f},{:02d}{:02d}{:02d},,,A", talker, c.hh, c.mm, c.ss,
      angle(e.lat_deg, 2, 'N', 'S'), angle(e.lon_deg, 3, 'E', 'W'), knots, e.course_deg, c.day, c.month, c.year % 100));
}

std::string gst_sentence(TimeNs t_ns, const Eigen::Vector3d& sigma, const std::string& talker) {
  const Clock c = split(t_ns);
  return nmea::with_checksum(fmt::format("{}GST,{:02d}{:02d}{:05.2f},,,,,{:.3f},{:.3f},{:.3f}", talker, c.hh, c.mm,
                                         c.ss, sigma.x(), sigma.y(), sigma.z()));
}

std::string no_fix_gga(TimeNs t_ns, const std::string& talker) {
  const Clock c = split(t_ns);
  return nmea::with_checksum(fmt::format("{}GGA,{:02d}{:02d}{:05.2f},,,,,0,00,,,M,,M,,", talker, c.hh, c.mm, c.ss));
}

}  // namespace sf::sim
