// libFuzzer target: NmeaGpsParser's epoch assembly (fix_epoch.hpp, nmea_gps_parser.hpp),
// reached with well-formed sentences. Text fuzzing spends nearly all of its inputs on
// checksums and number formats; here each 3 input bytes choose one sentence (type,
// talker, time step, content variant) that is written out with a valid checksum, so
// every input is a stream of real sentences whose interleaving, times (repeated,
// going back, across midnight), talkers, empty fields and fix qualities the fuzzer
// controls (the first 48 sentences of an input: ten epochs or more). The stream goes
// through the harness's whole and chunked feeds, and then: a fix per epoch at most,
// so never more fixes than position sentences, and never more velocities than RMC
// and VTG sentences.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "fuzz_harness.hpp"
#include "nmea_gps_parser.hpp"

namespace {

using sf::fuzz::require;

// 38400 baud, 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 260'417;

enum class Kind { gga, gns, gll, rmc, gst, vtg, gsa, zda, hdt, ths, count };
constexpr std::array<const char*, 6> kTalkers{"GP", "GL", "GA", "GB", "GN", "GQ"};

struct Stream {
  std::string bytes;
  int positions = 0;   ///< GGA, GNS, GLL and RMC sentences with a fix
  int velocities = 0;  ///< RMC and VTG sentences
};

/// Time of day in hundredths of a second, starting 10 s before midnight so that
/// short streams cross into the next day.
struct Clock {
  long centis = 86'390 * 100;
  int day = 31, month = 12, year = 2026;

  void step(std::uint8_t choice) {
    static constexpr std::array<long, 8> kSteps{0, 20, 100, 20, -20, 100, 500, -100};
    centis += kSteps[choice % kSteps.size()];
    if (centis >= 86'400 * 100) {
      centis -= 86'400 * 100;
      day = 1, month = 1, year = 2027;
    }
    if (centis < 0) centis += 86'400 * 100;
  }
  std::string time_of_day() const {
    char text[32];
    std::snprintf(text, sizeof text, "%02ld%02ld%02ld.%02ld", centis / 360'000, centis / 6'000 % 60, centis / 100 % 60,
                  centis % 100);
    return text;
  }
  std::string ddmmyy() const {
    char text[16];
    std::snprintf(text, sizeof text, "%02d%02d%02d", day, month, year % 100);
    return text;
  }
};

/// One sentence's body (between `$` and `*`). `variant`: bit 0 empty fields (a
/// receiver without a fix), bits 1–3 the fix quality or status, bits 4–7 an offset
/// of the position and the values.
std::string body_of(Kind kind, const std::string& talker, const Clock& clock, std::uint8_t variant, Stream& s) {
  const bool empty = (variant & 1) != 0;
  const int quality = (variant >> 1) & 7;  // GGA fix quality 0–7
  const int offset = variant >> 4;
  char lat[16], lon[16], speed[8];
  std::snprintf(lat, sizeof lat, "%04d.%04d", 4807 + offset, 38 * offset);
  std::snprintf(lon, sizeof lon, "%05d.%04d", 1131 + offset, 17 * offset);
  std::snprintf(speed, sizeof speed, "%.1f", 0.5 * offset);
  const std::string t = clock.time_of_day(), la = lat, lo = lon, kn = speed;
  switch (kind) {
    case Kind::gga:
      if (!empty && quality != 0) ++s.positions;
      return empty ? talker + "GGA," + t + ",,,,,0,00,99.99,,,,,,"
                   : talker + "GGA," + t + "," + la + ",N," + lo + ",E," + std::to_string(quality) +
                         ",08,0.9,545.4,M," + (offset % 3 == 0 ? "" : "46.9") + ",M,,";
    case Kind::gns:
      if (!empty) ++s.positions;
      return empty ? talker + "GNS," + t + ",,,,,NNN,00,,,,,"
                   : talker + "GNS," + t + "," + la + ",S," + lo + ",W," + (quality > 3 ? "RRN" : "AAN") + ",11,0.8," +
                         "12.3,-21.3,,";
    case Kind::gll:
      if (!empty) ++s.positions;
      return talker + "GLL," + (empty ? ",,,," : la + ",N," + lo + ",E,") + t + "," + (empty ? "V,N" : "A,A");
    case Kind::rmc:
      ++s.velocities;
      if (!empty && quality != 0) ++s.positions;
      return talker + "RMC," + t + "," + (empty || quality == 0 ? "V" : "A") + "," +
             (empty ? ",,,," : la + ",N," + lo + ",E,") + (empty ? "," : kn + "," + std::to_string(offset * 22)) + "," +
             clock.ddmmyy() + ",003.1,W," + (quality > 3 ? "D" : "A");
    case Kind::gst:
      return talker + "GST," + t +
             (empty ? ",,,,,,,"
                    : ",0.006,0.023,0.020," + std::to_string(offset * 20) + ",0.0" + std::to_string(quality) +
                          "3,0.020,0.031");
    case Kind::vtg:
      ++s.velocities;
      return talker + "VTG," + (empty ? ",T,,M,,N,,K,N" : std::to_string(offset * 22) + ",T,,M," + kn + ",N,,K,A");
    case Kind::gsa: return talker + "GSA,A," + std::to_string(1 + quality % 3) + ",04,05,,09,12,,,24,,,,,2.5,1.3,2.1";
    case Kind::zda:
      return talker + "ZDA," + t + "," + clock.ddmmyy().substr(0, 2) + "," + clock.ddmmyy().substr(2, 2) + "," +
             std::to_string(clock.year) + ",00,00";
    case Kind::hdt: return talker + "HDT," + (empty ? "" : std::to_string(offset * 23) + ".07") + ",T";
    case Kind::ths: return talker + "THS," + (empty ? "," : std::to_string(offset * 23) + ".07,") + "A";
    case Kind::count: break;
  }
  return {};
}

/// Enough for many epochs of any cycle; longer inputs only slow every execution down.
constexpr std::size_t kMaxSentences = 48;

Stream stream_of(std::span<const std::uint8_t> data) {
  Stream s;
  Clock clock;
  for (std::size_t i = 0; i + 3 <= std::min(data.size(), 3 * kMaxSentences); i += 3) {
    const auto kind = static_cast<Kind>(data[i] % static_cast<int>(Kind::count));
    const std::string talker = kTalkers[(data[i] / static_cast<int>(Kind::count)) % kTalkers.size()];
    clock.step(data[i + 1]);
    s.bytes += sf::nmea::with_checksum(body_of(kind, talker, clock, data[i + 2], s));
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sf::NmeaGpsConfig kConfig{};
  const Stream stream = stream_of({data, size});
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(stream.bytes.data()),
                                            stream.bytes.size());
  const sf::fuzz::Tally tally = sf::fuzz::feed_both_ways(
      bytes, kNsPerByte, [&](sf::SensorContext&) { return sf::NmeaGpsParser(kConfig); },
      [](sf::NmeaGpsParser& p, std::span<const std::uint8_t> chunk, sf::TimeNs t, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.feed(chunk, t, sink);
      },
      [](sf::NmeaGpsParser& p, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.flush(sink);
      });
  const int fixes = tally.emits[static_cast<std::size_t>(sf::MeasurementKind::gnss_fix)];
  const int velocities = tally.emits[static_cast<std::size_t>(sf::MeasurementKind::gnss_velocity)];
  require(fixes <= stream.positions,
          std::to_string(fixes) + " fixes from " + std::to_string(stream.positions) + " position sentences");
  require(velocities <= stream.velocities, std::to_string(velocities) + " velocities from " +
                                               std::to_string(stream.velocities) + " RMC and VTG sentences");
  return 0;
}
