#include "nmea_sentences.hpp"

#include <algorithm>

#include "sf/nmea.hpp"

namespace sf::nmea_gps {

namespace {

std::string_view field(const Fields& f, std::size_t i) { return i < f.size() ? f[i] : std::string_view(); }

// The fix types from most to least trusted, for a GNS's several mode letters.
int rank(FixType t) {
  switch (t) {
    case FixType::rtk_fixed: return 0;
    case FixType::rtk_float: return 1;
    case FixType::dgps: return 2;
    case FixType::pps: return 3;
    case FixType::gps: return 4;
    case FixType::dead_reckoning: return 5;
    case FixType::manual: return 6;
    case FixType::simulation: return 7;
    case FixType::none: break;
  }
  return 8;
}

// Time, latitude and longitude at the given fields (a sentence that claims a
// fix must have all three).
bool position_at(const Fields& f, std::size_t time, std::size_t lat, PositionReport& r) {
  const auto tod = nmea::parse_time_of_day(field(f, time));
  const auto la = nmea::parse_latitude(field(f, lat), field(f, lat + 1));
  const auto lo = nmea::parse_longitude(field(f, lat + 2), field(f, lat + 3));
  if (!tod || !la || !lo) return false;
  r.time_of_day_ns = *tod;
  r.lat_deg = *la;
  r.lon_deg = *lo;
  return true;
}

}  // namespace

FixType fix_from_mode(char mode) {
  switch (mode) {
    case 'A': return FixType::gps;
    case 'D': return FixType::dgps;
    case 'P': return FixType::pps;
    case 'R': return FixType::rtk_fixed;
    case 'F': return FixType::rtk_float;
    case 'E': return FixType::dead_reckoning;
    case 'M': return FixType::manual;
    case 'S': return FixType::simulation;
    default: return FixType::none;
  }
}

Decoded<PositionReport> decode_gga(const Fields& f) {
  // GGA,time,lat,N,lon,E,quality,satellites,hdop,altitude,M,separation,M,age,station:
  // receivers leave out what they do not have, trailing fields included.
  if (f.size() < 7) return Decoded<PositionReport>::failed("GGA with too few fields");
  if (field(f, 6).empty()) return {};  // no quality: no data
  const auto quality = nmea::parse_int(field(f, 6));
  if (!quality || *quality < 0 || *quality > 8) return Decoded<PositionReport>::failed("GGA with a bad fix quality");
  if (*quality == 0) return {};
  PositionReport r;
  r.sentence = PositionSentence::gga;
  r.fix = static_cast<FixType>(*quality);
  if (!position_at(f, 1, 2, r))
    return Decoded<PositionReport>::failed("GGA with a missing or malformed time or position");
  r.satellites = nmea::parse_int(field(f, 7));
  if (r.satellites && *r.satellites < kMinSatellites) return {};
  r.hdop = nmea::parse_double(field(f, 8));
  // A dilution of precision is a ratio ≥ 0 (0: not computed); a negative one is no
  // HDOP (found by fuzzing: it reached the SDK's contract check).
  if (r.hdop && !(*r.hdop >= 0.0)) return Decoded<PositionReport>::failed("GGA with a negative HDOP");
  r.altitude_msl_m = nmea::parse_double(field(f, 9));
  r.geoid_separation_m = nmea::parse_double(field(f, 11));
  return {r};
}

Decoded<PositionReport> decode_gns(const Fields& f) {
  // GNS,time,lat,N,lon,E,modes (one letter per constellation),satellites,hdop,
  // altitude (MSL),separation,age,station[,navigation status]
  if (f.size() < 7) return Decoded<PositionReport>::failed("GNS with too few fields");
  FixType best = FixType::none;
  for (char m : field(f, 6)) {
    const FixType t = fix_from_mode(m);
    if (rank(t) < rank(best)) best = t;
  }
  if (best == FixType::none) return {};  // every constellation N (or no modes): no fix
  PositionReport r;
  r.sentence = PositionSentence::gns;
  r.fix = best;
  if (!position_at(f, 1, 2, r))
    return Decoded<PositionReport>::failed("GNS with a missing or malformed time or position");
  r.satellites = nmea::parse_int(field(f, 7));
  if (r.satellites && *r.satellites < kMinSatellites) return {};
  r.hdop = nmea::parse_double(field(f, 8));
  // A dilution of precision is a ratio ≥ 0 (0: not computed); a negative one is no
  // HDOP (found by fuzzing: it reached the SDK's contract check).
  if (r.hdop && !(*r.hdop >= 0.0)) return Decoded<PositionReport>::failed("GNS with a negative HDOP");
  r.altitude_msl_m = nmea::parse_double(field(f, 9));
  r.geoid_separation_m = nmea::parse_double(field(f, 10));
  return {r};
}

Decoded<PositionReport> decode_gll(const Fields& f) {
  // GLL,lat,N,lon,E,time,status[,mode]; NMEA 1.x stops after the position:
  // without a time it cannot be placed in an epoch, so it is no data.
  if (f.size() < 5) return Decoded<PositionReport>::failed("GLL with too few fields");
  if (f.size() < 7 || field(f, 6) != "A") return {};  // no time, or V: not valid
  const FixType fix = f.size() > 7 && !field(f, 7).empty() ? fix_from_mode(field(f, 7).front()) : FixType::gps;
  if (fix == FixType::none) return {};
  PositionReport r;
  r.sentence = PositionSentence::gll;
  r.fix = fix;
  const auto tod = nmea::parse_time_of_day(field(f, 5));
  const auto la = nmea::parse_latitude(field(f, 1), field(f, 2));
  const auto lo = nmea::parse_longitude(field(f, 3), field(f, 4));
  if (!tod || !la || !lo) return Decoded<PositionReport>::failed("GLL with a missing or malformed time or position");
  r.time_of_day_ns = *tod;
  r.lat_deg = *la;
  r.lon_deg = *lo;
  return {r};
}

Decoded<RmcReport> decode_rmc(const Fields& f) {
  // RMC,time,status,lat,N,lon,E,speed (kn),course,date,variation,E[,mode[,navigation status]]
  if (f.size() < 10) return Decoded<RmcReport>::failed("RMC with too few fields");
  RmcReport r;
  r.time_of_day_ns = nmea::parse_time_of_day(field(f, 1));
  const FixType mode = f.size() > 12 && !field(f, 12).empty() ? fix_from_mode(field(f, 12).front()) : FixType::gps;
  r.valid = field(f, 2) == "A" && mode != FixType::none;
  if (!r.valid) return {r};  // V: nothing in it is to be used, its date included
  if (!r.time_of_day_ns) return Decoded<RmcReport>::failed("RMC with a missing or malformed time");
  r.day = nmea::parse_date_ddmmyy(field(f, 9));
  if (!r.day) return Decoded<RmcReport>::failed("RMC with a missing or malformed date");
  r.speed_kn = nmea::parse_double(field(f, 7));
  if (!r.speed_kn || *r.speed_kn < 0) return Decoded<RmcReport>::failed("RMC with a missing or malformed speed");
  r.course_deg = nmea::parse_double(field(f, 8));
  r.mode = mode;
  return {r};
}

Decoded<PositionReport> rmc_position(const Fields& f, const RmcReport& rmc) {
  PositionReport p;
  p.sentence = PositionSentence::rmc;
  p.fix = rmc.mode;
  if (!position_at(f, 1, 3, p)) return Decoded<PositionReport>::failed("RMC with a missing or malformed position");
  return {p};
}

}  // namespace sf::nmea_gps
