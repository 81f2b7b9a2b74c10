// libFuzzer target: compass sentences (HDG, HDT, HDM, XDR, $PTNTHPR, OS5000 "$C")
// through NmeaCompassParser (nmea_compass): heading source "auto" with the
// checksum required, and a fixed HDG source without checksums, with a
// declination, a latency and a deviation table.

#include <cstddef>
#include <cstdint>
#include <span>

#include "compass_config.hpp"
#include "fuzz_harness.hpp"
#include "nmea_compass_parser.hpp"

namespace {

// 19200 baud (the OS5000's default), 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 520'833;

void run(std::span<const std::uint8_t> data, const sf::CompassConfig& config) {
  sf::fuzz::feed_both_ways(
      data, kNsPerByte, [&](sf::SensorContext&) { return sf::NmeaCompassParser(config); },
      [](sf::NmeaCompassParser& p, std::span<const std::uint8_t> bytes, sf::TimeNs t, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.feed(bytes, t, sink);
      },
      [](sf::NmeaCompassParser&, sf::SensorContext&) {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  static const sf::CompassConfig kDefault{};
  static const sf::CompassConfig kSwung = [] {
    sf::CompassConfig c;
    c.heading_from = sf::HeadingSource::hdg;
    c.declination_deg = -12.5;
    c.deviation_table = sf::DeviationTable({{0.0, 1.5}, {90.0, -2.0}, {200.0, 0.5}, {359.5, 1.0}});
    c.latency_ns = 40'000'000;
    c.require_checksum = false;
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kDefault);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kSwung);
  return 0;
}
