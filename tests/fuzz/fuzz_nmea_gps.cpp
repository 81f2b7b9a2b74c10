// libFuzzer target: NMEA 0183 GPS sentences through NmeaGpsParser (topcon_gps),
// with the default configuration and with a permissive one (no checksum needed,
// VTG velocities, few fixes kept waiting for a date).

#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_harness.hpp"
#include "nmea_gps_parser.hpp"

namespace {

// 4800 baud, 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 2'083'333;

void run(std::span<const std::uint8_t> data, const sf::NmeaGpsConfig& config) {
  sf::fuzz::feed_both_ways(
      data, kNsPerByte, [&](sf::SensorContext&) { return sf::NmeaGpsParser(config); },
      [](sf::NmeaGpsParser& p, std::span<const std::uint8_t> bytes, sf::TimeNs t, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.feed(bytes, t, sink);
      },
      [](sf::NmeaGpsParser& p, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.flush(sink);
      });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  static const sf::NmeaGpsConfig kDefault{};
  static const sf::NmeaGpsConfig kPermissive = [] {
    sf::NmeaGpsConfig c;
    c.require_checksum = false;
    c.velocity_from = "VTG";
    c.max_undated_fixes = 2;
    c.geoid_separation_m = -21.3;
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kDefault);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kPermissive);
  return 0;
}
