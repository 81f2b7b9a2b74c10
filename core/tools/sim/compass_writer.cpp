#include "sim/compass_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sf/nmea.hpp"

namespace sf::sim {

namespace {

// One decimal in [0, 360): 359.96 would print as "360.0", which no compass sends.
std::string heading_text(double deg) {
  double tenths = std::round(deg * 10.0);
  tenths = std::fmod(tenths, 3600.0);
  if (tenths < 0) tenths += 3600.0;
  tenths += 0.0;  // -0.0 → +0.0, so that a tiny negative heading prints as "0.0"
  return fmt::format("{:.1f}", tenths / 10.0);
}

// A magnitude and its side, east positive; two empty fields when unknown.
std::string east_west(std::optional<double> deg) {
  if (!deg) return ",";
  return fmt::format("{:.1f},{}", std::abs(*deg), *deg < 0 ? 'W' : 'E');
}

bool is_alarm(char status) { return status == 'L' || status == 'P'; }

}  // namespace

std::string hdg_sentence(double sensor_heading_deg, std::optional<double> deviation_deg,
                         std::optional<double> variation_deg, const std::string& talker) {
  return nmea::with_checksum(fmt::format("{}HDG,{},{},{}", talker, heading_text(sensor_heading_deg),
                                         east_west(deviation_deg), east_west(variation_deg)));
}

std::string hdt_sentence(double true_heading_deg, const std::string& talker) {
  return nmea::with_checksum(fmt::format("{}HDT,{},T", talker, heading_text(true_heading_deg)));
}

std::string hdm_sentence(double magnetic_heading_deg, const std::string& talker) {
  return nmea::with_checksum(fmt::format("{}HDM,{},M", talker, heading_text(magnetic_heading_deg)));
}

std::string xdr_pitch_roll_sentence(double pitch_deg, double roll_deg, const std::string& talker) {
  return nmea::with_checksum(fmt::format("{}XDR,A,{:.1f},D,PITCH,A,{:.1f},D,ROLL", talker, pitch_deg, roll_deg));
}

std::string ptnthpr_sentence(double heading_deg, double pitch_deg, double roll_deg, char heading_status,
                             char pitch_status, char roll_status) {
  // "If any of the three status fields indicates alarm, then the heading field will be
  // null as well as the corresponding measurement field" (HMR3000 manual; docs/compass.md §4.2).
  const bool any_alarm = is_alarm(heading_status) || is_alarm(pitch_status) || is_alarm(roll_status);
  const std::string heading = any_alarm ? "" : heading_text(heading_deg);
  const std::string pitch = is_alarm(pitch_status) ? "" : fmt::format("{:.1f}", pitch_deg);
  const std::string roll = is_alarm(roll_status) ? "" : fmt::format("{:.1f}", roll_deg);
  return nmea::with_checksum(
      fmt::format("PTNTHPR,{},{},{},{},{},{}", heading, heading_status, pitch, pitch_status, roll, roll_status));
}

std::string os5000_line(double heading_deg, double pitch_deg, double roll_deg, double temperature_c) {
  // The "$C" body has the same `$…*cc` framing and XOR checksum as NMEA (docs/compass.md §5).
  return nmea::with_checksum(
      fmt::format("C{}P{:.1f}R{:.1f}T{:.1f}", heading_text(heading_deg), pitch_deg, roll_deg, temperature_c));
}

}  // namespace sf::sim
