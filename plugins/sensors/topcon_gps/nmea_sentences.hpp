#pragma once
// NMEA 0183 position sentences, field by field (docs/nmea-gps.md#field-layouts): GGA, GNS,
// RMC and GLL decoded into one report type, with "no data" (a receiver without
// a fix fills its fields with nothing, by design) kept apart from an error (a
// field that is there and wrong). Pure functions on split fields.

#include <optional>
#include <string_view>
#include <vector>

#include "sf/measurement.hpp"

namespace sf::nmea_gps {

/// Which sentence a position came from, best first: the order an epoch's
/// position is chosen in (GNS and GGA give height, fix quality, satellites and
/// HDOP; RMC and GLL a 2-D position only).
enum class PositionSentence : int { gns = 0, gga = 1, rmc = 2, gll = 3 };

struct PositionReport {
  TimeNs time_of_day_ns = 0;
  double lat_deg = 0, lon_deg = 0;
  std::optional<double> altitude_msl_m, geoid_separation_m;
  FixType fix = FixType::none;
  std::optional<int> satellites;
  std::optional<double> hdop;
  PositionSentence sentence = PositionSentence::gga;
};

/// A decoded sentence: a value, no data (neither set), or an error.
template <class T>
struct Decoded {
  std::optional<T> value;
  const char* error = nullptr;
  static Decoded failed(const char* why) { return {std::nullopt, why}; }
};

/// Fewer satellites than a position needs: a receiver reporting a fix from
/// 0–2 is extrapolating (gpsd reports no fix either).
inline constexpr int kMinSatellites = 3;

using Fields = std::vector<std::string_view>;

Decoded<PositionReport> decode_gga(const Fields& f);
Decoded<PositionReport> decode_gns(const Fields& f);
Decoded<PositionReport> decode_gll(const Fields& f);

struct RmcReport {
  std::optional<TimeNs> time_of_day_ns;
  std::optional<std::int64_t> day;  ///< days since the epoch; only from a valid RMC
  bool valid = false;               ///< status A and a mode that is not N
  FixType mode = FixType::gps;
  std::optional<double> speed_kn, course_deg;
};
/// Time, status, date, speed and course; the position is decoded apart
/// (rmc_position), only when the epoch has no better one — in the usual stream
/// it has, and parsing it is a fifth of the parser's time.
Decoded<RmcReport> decode_rmc(const Fields& f);
Decoded<PositionReport> rmc_position(const Fields& f, const RmcReport& rmc);

/// The fix type an NMEA 2.3+ mode indicator (RMC, GLL, VTG; one per
/// constellation in GNS) means: A autonomous, D differential, P precise, R RTK
/// fixed, F RTK float, E estimated (dead reckoning), M manual, S simulator;
/// N and anything else: none.
FixType fix_from_mode(char mode);

}  // namespace sf::nmea_gps
