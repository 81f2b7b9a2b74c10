// libFuzzer target: echo-sounder sentences (DPT, DBT, DBS, MTW) through
// NmeaDepthParser (nmea_depth): source "auto" with the checksum required, and a
// fixed DBS source with a draft, without checksums.

#include <cstddef>
#include <cstdint>
#include <span>

#include "depth_config.hpp"
#include "fuzz_harness.hpp"
#include "nmea_depth_parser.hpp"

namespace {

// 4800 baud (NMEA 0183's standard rate), 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 2'083'333;

void run(std::span<const std::uint8_t> data, const sf::DepthConfig& config) {
  sf::fuzz::feed_both_ways(
      data, kNsPerByte, [&](sf::SensorContext&) { return sf::NmeaDepthParser(config); },
      [](sf::NmeaDepthParser& p, std::span<const std::uint8_t> bytes, sf::TimeNs t, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.feed(bytes, t, sink);
      },
      [](sf::NmeaDepthParser&, sf::SensorContext&) {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  static const sf::DepthConfig kDefault{};
  static const sf::DepthConfig kDbs = [] {
    sf::DepthConfig c;
    c.source = sf::DepthSource::dbs;
    c.draft_m = 0.6;
    c.latency_ns = 30'000'000;
    c.require_checksum = false;
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kDefault);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kDbs);
  return 0;
}
