// libFuzzer target: speed-log sentences (VBW, VHW) through NmeaSpeedLogParser
// (nmea_speed_log): source "auto" with the checksum required, and a fixed VHW
// source with a calibration factor, without checksums.

#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_harness.hpp"
#include "nmea_speed_log_parser.hpp"
#include "speed_log_config.hpp"

namespace {

// 4800 baud (NMEA 0183's standard rate), 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 2'083'333;

void run(std::span<const std::uint8_t> data, const sf::SpeedLogConfig& config) {
  sf::fuzz::feed_both_ways(
      data, kNsPerByte, [&](sf::SensorContext&) { return sf::NmeaSpeedLogParser(config); },
      [](sf::NmeaSpeedLogParser& p, std::span<const std::uint8_t> bytes, sf::TimeNs t, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.feed(bytes, t, sink);
      },
      [](sf::NmeaSpeedLogParser&, sf::SensorContext&) {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  static const sf::SpeedLogConfig kDefault{};
  static const sf::SpeedLogConfig kVhw = [] {
    sf::SpeedLogConfig c;
    c.source = sf::WaterSpeedSource::vhw;
    c.calibration_factor = 1.03;
    c.require_checksum = false;
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kDefault);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kVhw);
  return 0;
}
