#pragma once
// Writes digital-compass output as the devices would (docs/compass.md §3, §4,
// §5): complete lines with checksum and CRLF. Angles are printed with one
// decimal, as the HMR3000 and OS5000 examples are.

#include <optional>
#include <string>

namespace sf::sim {

/// `$--HDG,sensor,dev,E/W,var,E/W`; deviation and variation east positive, empty
/// fields when nullopt.
std::string hdg_sentence(double sensor_heading_deg, std::optional<double> deviation_deg = {},
                         std::optional<double> variation_deg = {}, const std::string& talker = "HC");
/// `$--HDT,x.x,T`.
std::string hdt_sentence(double true_heading_deg, const std::string& talker = "HC");
/// `$--HDM,x.x,M`.
std::string hdm_sentence(double magnetic_heading_deg, const std::string& talker = "HC");
/// `$--XDR,A,pitch,D,PITCH,A,roll,D,ROLL`.
std::string xdr_pitch_roll_sentence(double pitch_deg, double roll_deg, const std::string& talker = "HC");
/// Honeywell `$PTNTHPR,heading,status,pitch,status,roll,status`. As the HMR3000
/// does, an alarm status (L or P) nulls the heading and the field it belongs to.
std::string ptnthpr_sentence(double heading_deg, double pitch_deg, double roll_deg, char heading_status = 'N',
                             char pitch_status = 'N', char roll_status = 'N');
/// OceanServer OS5000 `$C<hdg>P<pitch>R<roll>T<temp>*cc` (NMEA XOR checksum).
std::string os5000_line(double heading_deg, double pitch_deg, double roll_deg, double temperature_c);

}  // namespace sf::sim
