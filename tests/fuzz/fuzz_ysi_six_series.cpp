// libFuzzer target: YSI 6-series RS-232 output (header block, fixed-width or
// comma/quoted data lines, prompts, menus) through YsiSondePlugin: columns from
// the sonde's header and receive times; and configured columns, sonde time with a
// UTC offset and per-parameter lags.

#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_harness.hpp"
#include "ysi_sonde_plugin.hpp"

namespace {

// 9600 baud, 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 1'041'667;

void run(std::span<const std::uint8_t> data, const sf::YsiConfig& config) {
  sf::fuzz::feed_both_ways(
      data, kNsPerByte,
      [&](sf::SensorContext& context) {
        sf::YsiSondePlugin plugin(config);
        plugin.start(context);
        return plugin;
      },
      [](sf::YsiSondePlugin& p, std::span<const std::uint8_t> bytes, sf::TimeNs t, sf::SensorContext& context) {
        p.on_bytes(bytes, t, context);
      },
      [](sf::YsiSondePlugin& p, sf::SensorContext& context) { p.stop(context); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  static const sf::YsiConfig kDefault{};
  static const sf::YsiConfig kConfigured = [] {
    sf::YsiConfig c;
    c.columns = {{"Date", "m/d/y"}, {"Time", "hh:mm:ss"}, {"Temp", "C"},       {"SpCond", "mS/cm"},
                 {"Sal", "ppt"},    {"DO", "mg/L"},       {"Depth", "meters"}, {"Battery", "volts"}};
    c.time_source = sf::TimeSource::sonde;
    c.utc_offset_ns = -5 * 3600 * sf::kNsPerSecond;
    c.lag_ns = {{"do_concentration", 8 * sf::kNsPerSecond}, {"specific_conductance", sf::kNsPerSecond / 2}};
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kDefault);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kConfigured);
  return 0;
}
