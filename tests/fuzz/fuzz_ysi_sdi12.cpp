// libFuzzer target: YSI SDI-12 responses (aM! replies, service requests, aDk!
// sign-delimited values, echoed commands, other addresses) through YsiSondePlugin
// in format sdi12: a 6-series at address 1 and an EXO at address 0 with lags.

#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzz_harness.hpp"
#include "ysi_sonde_plugin.hpp"

namespace {

// 1200 baud, 7E1: 10 bits a byte.
constexpr sf::TimeNs kNsPerByte = 8'333'333;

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
      // A reconnect at the end: the exchange in progress is dropped, aM! resent.
      [](sf::YsiSondePlugin& p, sf::SensorContext& context) { p.on_reconnect(context); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once; each input goes to one of the two (fuzz_harness.hpp: runs_configuration).
  // docs/ysi-sonde.md §3: Temp, SpCond, DO%, DO mg/L, pH, ORP, Depth.
  static const sf::YsiConfig kSixSeries = [] {
    sf::YsiConfig c;
    c.format = sf::YsiFormat::sdi12;
    c.address = '1';
    c.columns = {{"Temp", "C"}, {"SpCond", "mS/cm"}, {"DOsat", "%"},     {"DO", "mg/L"},
                 {"pH", ""},    {"Orp", "mV"},       {"Depth", "meters"}};
    return c;
  }();
  // docs/ysi-sonde.md §3: the EXO's 0D0!…0D2! order.
  static const sf::YsiConfig kExo = [] {
    sf::YsiConfig c;
    c.format = sf::YsiFormat::sdi12;
    c.address = '0';
    c.columns = {{"Temp", "C"},   {"SpCond", "uS/cm"},  {"pH", ""},     {"pH", "mV"},  {"ODO", "%"},
                 {"ODO", "mg/L"}, {"Turbidity", "FNU"}, {"Wiper", "V"}, {"Depth", "m"}};
    c.latency_ns = 250'000'000;
    c.lag_ns = {{"do_concentration", 8 * sf::kNsPerSecond}};
    return c;
  }();
  const std::span<const std::uint8_t> input(data, size);
  if (sf::fuzz::runs_configuration(input, 0, 2)) run(input, kSixSeries);
  if (sf::fuzz::runs_configuration(input, 1, 2)) run(input, kExo);
  return 0;
}
