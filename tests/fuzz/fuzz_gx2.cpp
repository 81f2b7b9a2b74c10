// libFuzzer target: MicroStrain 3DM-GX2 binary replies through Gx2Parser
// (microstrain_gx2): a unit mounted as the body with latency from the reply
// length, and one mounted turned and tilted, with a declination and a fixed
// latency (the general attitude path).

#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_harness.hpp"
#include "gx2_parser.hpp"

namespace {

// 115200 baud, 8N1.
constexpr sf::TimeNs kNsPerByte = 86'806;

void run(std::span<const std::uint8_t> data, const sf::Gx2Config& config) {
  sf::fuzz::feed_both_ways(
      data, kNsPerByte, [&](sf::SensorContext&) { return sf::Gx2Parser(config); },
      [](sf::Gx2Parser& p, std::span<const std::uint8_t> bytes, sf::TimeNs t, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.feed(bytes, t, sink);
      },
      // A reconnect at the end: drops (and counts) a partial reply.
      [](sf::Gx2Parser& p, sf::SensorContext& context) {
        sf::SensorContextSink sink(context);
        p.reset(sink);
      });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  static const sf::Gx2Config kDefault{};
  static const sf::Gx2Config kMounted = [] {
    sf::Gx2Config c;
    c.declination_deg = 14.2;
    c.latency_ms = 3.0;
    c.mounting.rpy_deg = {180.0, 0.0, 90.0};
    c.mounting.lever_arm_b_m = {0.5, 0.0, -1.2};
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kDefault);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kMounted);
  return 0;
}
